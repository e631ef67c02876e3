// Progress controller: the progress bar, "n / N", the chapter name, and the aria-live
// announcement of each slide change.
import type { Deck } from './deck';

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
    this.footer = document.createElement('div');
    this.footer.className = 'deck-footer';
    this.footer.innerHTML =
      '<div class="progress" aria-hidden="true"><div class="progress-bar"></div></div>' +
      '<span class="chapter-name"></span><span class="slide-counter" aria-hidden="true"></span>';
    this.bar = this.footer.querySelector('.progress-bar')!;
    this.chapter = this.footer.querySelector('.chapter-name')!;
    this.counter = this.footer.querySelector('.slide-counter')!;
    document.body.append(this.footer);
    this.off = deck.onSlide((c) => this.update(c.state.index, c.source !== 'init'));
    this.update(deck.state.index, false);
  }

  private update(index: number, announce: boolean): void {
    const n = index + 1;
    const total = this.deck.count;
    this.bar.style.transform = `scaleX(${total > 1 ? index / (total - 1) : 1})`;
    const chapter = this.deck.sections[index].dataset.chapter ?? '';
    if (this.chapter.textContent !== chapter) this.chapter.textContent = chapter; // unchanged text is not laid out again
    this.counter.textContent = `${n} / ${total}`;
    if (announce) this.announcer.textContent = `슬라이드 ${n} / ${total}: ${this.deck.title(index)}`;
  }

  destroy(): void {
    this.off();
    this.footer.remove();
    this.announcer.textContent = '';
  }
}
