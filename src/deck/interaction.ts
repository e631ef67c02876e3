// The reader's first interaction with the page (a scroll, touch, click or key). Work that only
// pays off once the reader does something — content beyond the screen, every slide's text for
// find-in-page, a phone's live scenes — waits for it, so that a weak phone's first seconds go to
// the slide on screen.
const INPUT = ['wheel', 'touchstart', 'pointerdown', 'keydown'] as const;

export class FirstInteraction {
  /** Resolves at the first interaction. */
  readonly happened: Promise<void>;
  private done = false;
  private resolve!: () => void;
  private readonly onInput = () => this.fire();

  constructor() {
    this.happened = new Promise((r) => (this.resolve = r));
    for (const type of INPUT) window.addEventListener(type, this.onInput, { capture: true, passive: true });
  }

  /** True once the reader has interacted. */
  get interacted(): boolean {
    return this.done;
  }

  /** Counts as the first interaction (a control that starts what waits for one). */
  fire(): void {
    if (this.done) return;
    this.done = true;
    this.removeListeners();
    this.resolve();
  }

  private removeListeners(): void {
    for (const type of INPUT) window.removeEventListener(type, this.onInput, { capture: true });
  }

  destroy(): void {
    this.removeListeners();
  }
}
