// The deck as a document: `document.title` follows the current slide ("12 / 112 · 제목 — 3차원
// 오리엔테이션", the presenter window's with its "발표자 보기 — " before it; the page's own title
// while printing, for the PDF's name and headers), and the page's skip link (index.html) lands on
// the current slide's content: its heading takes the focus (shown by :focus-visible), in place of
// the link's own jump to `#deck`, which the hash controller would read as a bad slide address.
import type { Deck } from './deck';
import { hasMode, onMode } from './shell';
import { tr } from '../i18n/text';

/** The deck's short name after each slide's title in `document.title`. */
export const DECK_NAME = tr('3차원 오리엔테이션', 'Representing orientation in 3D');

/** The window's title on slide `index` (0-based). */
export function slideDocumentTitle(deck: Deck, index: number, prefix = ''): string {
  return `${prefix}${index + 1} / ${deck.count} · ${deck.title(index)} — ${DECK_NAME}`;
}

export class DocumentController {
  private readonly original = document.title;
  private readonly skip: HTMLAnchorElement | null = document.querySelector<HTMLAnchorElement>('a.skip-link');
  /** The heading the skip link gave a tabindex to (taken away again when it loses the focus). */
  private target: HTMLElement | null = null;
  private readonly offs: (() => void)[];
  private readonly onSkip = (e: MouseEvent) => {
    e.preventDefault();
    this.focusContent();
  };
  private readonly onTargetBlur = () => this.releaseTarget();

  constructor(
    private readonly deck: Deck,
    /** Before every title: '발표자 보기 — ' in the presenter window. */
    private readonly prefix = '',
    /** Where the skip link lands: the current slide's content (the presenter window: its notes). */
    private readonly content: () => HTMLElement | null = () => deck.section,
  ) {
    this.offs = [deck.onSlide(() => this.retitle()), onMode((mode) => mode === 'print' && this.retitle())];
    this.skip?.addEventListener('click', this.onSkip);
    this.retitle();
  }

  private retitle(): void {
    document.title = hasMode('print') ? this.original : slideDocumentTitle(this.deck, this.deck.state.index, this.prefix);
  }

  /** Focuses the current slide's heading (else the slide itself), scrolled into view. */
  focusContent(): void {
    const box = this.content();
    if (!box) return;
    const el = box.querySelector<HTMLElement>('h1, h2, h3') ?? box;
    this.releaseTarget();
    if (!el.hasAttribute('tabindex')) {
      el.tabIndex = -1;
      this.target = el;
      el.addEventListener('blur', this.onTargetBlur);
    }
    el.focus();
  }

  private releaseTarget(): void {
    if (!this.target) return;
    this.target.removeEventListener('blur', this.onTargetBlur);
    this.target.removeAttribute('tabindex');
    this.target = null;
  }

  destroy(): void {
    for (const off of this.offs) off();
    this.skip?.removeEventListener('click', this.onSkip);
    this.releaseTarget();
    document.title = this.original;
  }
}
