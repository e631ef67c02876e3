// "이 회전을 장면에서 보기": a link to the first slide that shows scene `id`, with the rotation as
// that scene's URL state. Both pages, the deck and converter.html, carry the deck's table of scene
// slides in `data-scene-slides` on <html> (written by the build, src/build/scene-slides.ts), so the
// link names the same slide from either — also in the deck before that slide's chapter has loaded.
// "모든 표현 보기" and "변환기 페이지": converter.html (beside the deck's index.html) with the converter's state.
import { resolveSceneParams, type SceneParams } from '../catalog';
import { queryFromParams } from '../url-state';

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

/** The query `k=v&…` of `query`, values encoded. */
const joined = (query: Readonly<Record<string, string>>): string =>
  Object.entries(query)
    .map(([k, v]) => `${k}=${encodeURIComponent(v)}`)
    .join('&');

/** converter.html with the rotation of `state` in its hash (what differs from the defaults; which forms a slide shows is not the page's). */
export function converterHref(state: SceneParams): string {
  const { focus: _focus, ...query } = queryFromParams('rotation-converter', state, resolveSceneParams('rotation-converter', {}));
  const q = joined(query);
  return `converter.html${q ? `#${q}` : ''}`;
}

/** `#/N?k=v…` in the deck, `./#/N?k=v…` from the standalone page; null when no slide shows `id`. */
export function sceneHref(id: string, query: Readonly<Record<string, string>>): string | null {
  const n = slideOf(id);
  if (n === null) return null;
  const q = joined(query);
  const inDeck = document.getElementById('deck') !== null;
  return `${inDeck ? '' : './'}#/${n}${q ? `?${q}` : ''}`;
}
