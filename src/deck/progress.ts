// Progress controller: the progress bar, "n / N", the chapter name, and the aria-live
// announcement: once per slide change ("슬라이드 n / N: 제목"), and once per step revealed, with the
// step's text ("단계 2 / 3: …"), since a step not yet shown is hidden from screen readers too
// (visibility: hidden); a step taken back says only where the slide is ("단계 1 / 3").
import type { Deck } from './deck';
import { tr } from '../i18n/text';

/** The most characters of a revealed step read out (the rest is there to read on). */
const STEP_TEXT_MAX = 160;

/** An element's text as a screen reader gets it: without what is aria-hidden (KaTeX's drawn copy) or a formula's TeX source. */
function spokenText(el: HTMLElement): string {
  const copy = el.cloneNode(true) as HTMLElement;
  copy.querySelectorAll('[aria-hidden="true"], annotation').forEach((n) => n.remove());
  return copy.textContent ?? '';
}

export class ProgressController {
  private readonly footer: HTMLElement;
  private readonly bar: HTMLElement;
  private readonly chapter: HTMLElement;
  private readonly counter: HTMLElement;
  private readonly off: () => void;

  constructor(
    private readonly deck: Deck,
    private readonly announcer: HTMLElement,
  ) {
    this.footer = document.createElement('footer'); // the page's contentinfo landmark: its chapter name is in a region
    this.footer.className = 'deck-footer';
    this.footer.innerHTML =
      '<div class="progress" aria-hidden="true"><div class="progress-bar"></div></div>' +
      '<span class="chapter-name"></span><span class="slide-counter" aria-hidden="true"></span>';
    this.bar = this.footer.querySelector('.progress-bar')!;
    this.chapter = this.footer.querySelector('.chapter-name')!;
    this.counter = this.footer.querySelector('.slide-counter')!;
    document.body.append(this.footer);
    this.off = deck.onChange((c) => {
      const announce = c.source !== 'init';
      if (!c.previous || c.previous.index !== c.state.index) this.update(c.state.index, announce);
      else if (announce) this.announceStep(c.state.index, c.state.step, c.state.step > c.previous.step);
    });
    this.update(deck.state.index, false);
  }

  private update(index: number, announce: boolean): void {
    const n = index + 1;
    const total = this.deck.count;
    this.bar.style.transform = `scaleX(${total > 1 ? index / (total - 1) : 1})`;
    const chapter = this.deck.sections[index].dataset.chapter ?? '';
    if (this.chapter.textContent !== chapter) this.chapter.textContent = chapter; // unchanged text is not laid out again
    this.counter.textContent = `${n} / ${total}`;
    if (announce)
      this.announcer.textContent = tr(
        `슬라이드 ${n} / ${total}: ${this.deck.title(index)}`,
        `Slide ${n} / ${total}: ${this.deck.title(index)}`,
      );
  }

  private announceStep(index: number, step: number, revealed: boolean): void {
    const where = tr(`단계 ${step} / ${this.deck.shape.steps[index]}`, `Step ${step} / ${this.deck.shape.steps[index]}`);
    const shown = revealed
      ? Array.from(this.deck.sections[index].querySelectorAll<HTMLElement>(`.step[data-step="${step}"]`))
          .map(spokenText)
          .join(' ')
          .replace(/\s+/g, ' ')
          .trim()
      : '';
    const text = shown.length > STEP_TEXT_MAX ? `${shown.slice(0, STEP_TEXT_MAX)}…` : shown;
    this.announcer.textContent = text ? `${where}: ${text}` : where;
  }

  destroy(): void {
    this.off();
    this.footer.remove();
    this.announcer.textContent = '';
  }
}
