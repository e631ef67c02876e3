// A scene panel's static copy (src/scenes/kit/panel-copy.ts) as another window of the deck sends it
// for the presenter's preview: parsed in an inert document and kept only as plain elements, so
// a message on the deck's channel can neither run script nor make the page fetch anything.

/** Elements that run, embed, fetch or restyle: never kept. */
const DROPPED = new Set([
  'script',
  'style',
  'link',
  'meta',
  'base',
  'iframe',
  'frame',
  'frameset',
  'object',
  'embed',
  'template',
  'audio',
  'video',
  'source',
  'track',
  'form',
  'foreignobject',
]);
/** Attributes that name a URL: kept only as an inline picture (`data:image/…`). */
const URL_ATTRIBUTES = new Set(['src', 'href', 'xlink:href', 'srcset', 'action', 'formaction', 'poster', 'background', 'ping']);

/** Whether attribute `name` = `value` is safe to keep. */
function keeps(name: string, value: string): boolean {
  const v = value.trim().toLowerCase();
  if (name.startsWith('on')) return false;
  if (URL_ATTRIBUTES.has(name)) return name === 'src' && v.startsWith('data:image/');
  if (name === 'style') return !v.includes('url(') && !v.includes('expression(');
  return true;
}

/** The panel copy in `html` (one `.print-copy` element), cleaned, in this document; null for anything else. */
export function panelFromHtml(html: string): HTMLElement | null {
  const doc = new DOMParser().parseFromString(html, 'text/html');
  const root = doc.body.firstElementChild;
  if (!root || doc.body.childElementCount !== 1 || !root.classList.contains('print-copy')) return null;
  for (const el of [root, ...Array.from(root.querySelectorAll('*'))]) {
    if (DROPPED.has(el.localName.toLowerCase())) {
      el.remove();
      continue;
    }
    for (const a of Array.from(el.attributes)) if (!keeps(a.name.toLowerCase(), a.value)) el.removeAttribute(a.name);
  }
  return document.importNode(root, true) as HTMLElement;
}
