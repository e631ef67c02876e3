// The deck in English (issue 28): the page carries every slide's Korean shell and the first
// chapter's Korean content (index.html's guard keeps it from being laid out); before the deck
// starts, this puts each section's English shell text on it, takes the Korean content out, puts
// in the first chapter's English when the window opens there (as the Korean page carries its
// first chapter: a phone's reading layout shows slides 1–4 before any touch), and gives the deck
// the English chunks.
import { chunkContent } from '../deck/chunks';
import type { ContentSource } from '../deck/deck';
import { parseHash } from '../url/hash';

/** Makes the page's sections English; resolves to the English content source. */
export async function englishContent(root: HTMLElement): Promise<ContentSource> {
  const { slides, parts } = await import('virtual:orientation-content-en');
  const sections = root.querySelectorAll<HTMLElement>('section[data-slide]');
  if (sections.length !== slides.length) throw new Error(`the English index has ${slides.length} slides, the page ${sections.length}`);
  sections.forEach((s, i) => {
    const [title, chapter] = slides[i];
    s.dataset.title = title;
    s.dataset.chapter = chapter;
    s.setAttribute('aria-roledescription', 'slide');
    s.setAttribute('aria-label', `${i + 1} / ${sections.length}: ${title}`);
    s.querySelectorAll(':scope > .slide-body, :scope > aside.notes').forEach((el) => el.remove());
  });
  // The first chapter, when the window opens on it (its chunk is then the first the deck would ask
  // for; a link further in is not held up by it).
  const { index } = parseHash(location.hash, sections.length);
  const opening = index < parts[0].to ? parts[0] : undefined;
  // Should it not load (offline before the worker has it), the deck asks again and says so in the slide.
  const html = opening
    ? await opening.load().then(
        (m) => m.default,
        () => null,
      )
    : null;
  if (opening && html) {
    for (let i = opening.from; i < opening.to; i++) {
      const t = document.createElement('template');
      t.innerHTML = html[i - opening.from];
      sections[i].prepend(t.content);
    }
  }
  const skip = document.querySelector('a.skip-link');
  if (skip) skip.textContent = 'Skip to content';
  const description = document.querySelector('meta[name="description"]');
  description?.setAttribute('content', 'Representing orientation in 3D — an interactive lecture');
  // index.html's guard lets the page be laid out from here on.
  document.documentElement.dataset.langIn = '';
  return chunkContent(parts);
}
