// Background content: every slide's content is put in, one slide per idle period, nearest to the
// current slide first — from the reader's first interaction, or once the page has been open a
// while. Off-stage slides cost no style or layout (content-visibility), and then find-in-page in
// the reading layout, screen readers and printing from the browser's menu (no time to wait
// there) have every slide. Until then a weak phone's network and CPU go to the slide on screen.
import type { Deck } from './deck';
import type { FirstInteraction } from './interaction';
import { onIdle } from './idle';

/** Without any interaction, the background work starts this long after the page has loaded. */
const START_AFTER_MS = 15_000;

export class BackgroundContent {
  private timer = 0;
  private cancelIdle = () => {};
  private started = false;
  private stopped = false;
  private readonly onLoad = () => {
    this.timer = window.setTimeout(() => this.start(), START_AFTER_MS);
  };

  constructor(
    private readonly deck: Deck,
    interaction: FirstInteraction,
  ) {
    if (document.readyState === 'complete') this.onLoad();
    else window.addEventListener('load', this.onLoad, { once: true });
    void interaction.happened.then(() => this.start());
  }

  private start(): void {
    if (this.started || this.stopped) return;
    this.started = true;
    this.next();
  }

  /** The missing slide nearest to the current one, or −1. */
  private nearestMissing(): number {
    const { index } = this.deck.state;
    for (let d = 0; d < this.deck.count; d++)
      for (const i of [index + d, index - d]) if (i >= 0 && i < this.deck.count && !this.deck.hasContent(i)) return i;
    return -1;
  }

  private next(): void {
    this.cancelIdle = onIdle(
      async () => {
        const i = this.nearestMissing();
        if (this.stopped || i < 0) return;
        // A slide that cannot be loaded now (offline) is left for its visit to retry.
        if (!(await this.deck.ensureContent(i))) return;
        this.next();
      },
      { fallbackMs: 30 },
    );
  }

  destroy(): void {
    this.stopped = true;
    window.removeEventListener('load', this.onLoad);
    window.clearTimeout(this.timer);
    this.cancelIdle();
  }
}
