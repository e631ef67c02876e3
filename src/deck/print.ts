// Print controller: `?print` or Ctrl+P lays out one page per slide at slide size, every step
// shown, each scene replaced by a snapshot of its canvas. Printing from the browser menu without
// Ctrl+P still gets the layout; scenes not yet snapshotted print as their labelled panel.
import type { Deck } from './deck';
import type { SceneController } from './scenes';
import type { ExerciseController } from './exercises';
import type { FitController } from './fit';

export class PrintController {
  private readonly onKey = (e: KeyboardEvent) => {
    if ((e.ctrlKey || e.metaKey) && (e.key === 'p' || e.key === 'P')) {
      e.preventDefault();
      void this.print();
    }
  };
  private readonly onBefore = () => {
    document.body.classList.add('mode-print');
    this.fit.fitAll();
  };
  private readonly onAfter = () => {
    if (!this.printMode) document.body.classList.remove('mode-print');
  };

  constructor(
    private readonly deck: Deck,
    private readonly scenes: SceneController,
    private readonly exercises: ExerciseController,
    private readonly fit: FitController,
    private readonly printMode: boolean,
  ) {
    window.addEventListener('keydown', this.onKey);
    window.addEventListener('beforeprint', this.onBefore);
    window.addEventListener('afterprint', this.onAfter);
    if (printMode) void this.prepare().then(() => (document.body.dataset.printReady = 'true'));
  }

  /** Print layout, every slide's content in, every card mounted, every scene snapshotted. */
  async prepare(): Promise<void> {
    document.body.classList.add('mode-print');
    await this.deck.ensureAll();
    await document.fonts.ready;
    this.fit.fitAll();
    await this.exercises.mountCurrent(true);
    await this.scenes.snapshotAll();
    await document.fonts.ready;
  }

  async print(): Promise<void> {
    await this.prepare();
    window.print();
  }

  destroy(): void {
    window.removeEventListener('keydown', this.onKey);
    window.removeEventListener('beforeprint', this.onBefore);
    window.removeEventListener('afterprint', this.onAfter);
    document.body.classList.remove('mode-print');
    delete document.body.dataset.printReady;
  }
}
