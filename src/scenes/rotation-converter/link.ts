// "이 회전을 장면에서 보기": a link to the first slide that shows scene `id`, with the rotation as
// that scene's URL state. Both pages, the deck and converter.html, carry the deck's table of scene
// slides in `data-scene-slides` on <html> (written by the build, src/build/scene-slides.ts), so the
// link names the same slide from either — also in the deck before that slide's chapter has loaded.

/** The first slide number showing scene `id` (the build's table; in a page without one, the deck's loaded slides), or null. */
function slideOf(id: string): number | null {
  try {
    const table = JSON.parse(document.documentElement.dataset.sceneSlides || '{}') as Record<string, unknown>;
    const n = table[id];
    if (typeof n === 'number' && Number.isInteger(n) && n > 0) return n;
  } catch {
    // no table: the slides in the page
  }
  const section = document
    .querySelector(`section[data-slide] [data-scene="${CSS.escape(id)}"]`)
    ?.closest<HTMLElement>('section[data-slide]');
  return section ? Number(section.dataset.slide) : null;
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
