// "이 회전을 장면에서 보기": a link to the first slide that shows scene `id`, with the rotation as
// that scene's URL state. In the deck the slide is found in the page; the standalone page
// (converter.html) carries the deck's table of scene slides in `data-scene-slides` on <html>.

/** The first slide number showing scene `id`, or null. */
function slideOf(id: string): number | null {
  const section = document
    .querySelector(`section[data-slide] [data-scene="${CSS.escape(id)}"]`)
    ?.closest<HTMLElement>('section[data-slide]');
  if (section) return Number(section.dataset.slide);
  try {
    const table = JSON.parse(document.documentElement.dataset.sceneSlides ?? '{}') as Record<string, unknown>;
    const n = table[id];
    return typeof n === 'number' && Number.isInteger(n) && n > 0 ? n : null;
  } catch {
    return null;
  }
}

/** `#/N?k=v…` in the deck, `./#/N?k=v…` from the standalone page; null when no slide shows `id`. */
export function sceneHref(id: string, query: Readonly<Record<string, string>>): string | null {
  const n = slideOf(id);
  if (n === null) return null;
  const q = Object.entries(query)
    .map(([k, v]) => `${k}=${encodeURIComponent(v)}`)
    .join('&');
  const inDeck = document.getElementById('deck') !== null;
  return `${inDeck ? '' : './'}#/${n}${q ? `?${q}` : ''}`;
}
