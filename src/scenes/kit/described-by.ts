// A figure is described by more than one element (its state in words, its keys' hint): each adds
// its id to the viewport's aria-describedby list and takes it out again, so none overwrites another.

/** Adds `id` to `el`'s aria-describedby list, at its start when `first` (read first), once. */
export function addDescribedBy(el: Element, id: string, first = false): void {
  const ids = idsOf(el).filter((x) => x !== id);
  el.setAttribute('aria-describedby', (first ? [id, ...ids] : [...ids, id]).join(' '));
}

/** Takes `id` out of `el`'s aria-describedby list; the attribute goes with the last id. */
export function removeDescribedBy(el: Element, id: string): void {
  const ids = idsOf(el).filter((x) => x !== id);
  if (ids.length) el.setAttribute('aria-describedby', ids.join(' '));
  else el.removeAttribute('aria-describedby');
}

const idsOf = (el: Element): string[] => (el.getAttribute('aria-describedby') ?? '').split(/\s+/).filter(Boolean);
