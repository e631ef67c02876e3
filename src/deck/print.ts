// Print controller: `?print` or Ctrl+P lays out one page per slide at slide size, every step
// shown, each scene printed as a static copy of its panel as the room saw it (picture, labels,
// charts, readout; no controls). Printing from the browser menu without Ctrl+P still gets the
// layout; scenes not yet copied print as their labelled panel.
import type { Deck } from './deck';
import type { Actions } from './actions';
import { setMode } from './shell';
import type { SceneController } from './scenes';
import type { ExerciseController } from './exercises';
import type { FitController } from './fit';
import { tr } from '../i18n/text';

export class PrintController {
  private readonly offAction: () => void;
  private readonly onBefore = () => {
    setMode('print', true);
    this.fit.fitAll();
  };
  private readonly onAfter = () => {
    if (!this.printMode) setMode('print', false);
  };

  constructor(
    actions: Actions,
    private readonly deck: Deck,
    private readonly scenes: SceneController,
    private readonly exercises: ExerciseController,
    private readonly fit: FitController,
    private readonly printMode: boolean,
  ) {
    this.offAction = actions.add({
      name: 'print',
      keys: ['Ctrl+p', 'Ctrl+P'],
      keyLabel: 'Ctrl+P',
      label: tr('인쇄 / PDF', 'Print / PDF'),
      help: tr('인쇄 / PDF (슬라이드당 한 쪽)', 'Print / PDF (one page per slide)'),
      whileTyping: true,
      run: () => void this.print(),
    });
    window.addEventListener('beforeprint', this.onBefore);
    window.addEventListener('afterprint', this.onAfter);
    if (printMode) void this.prepare().then(() => setMode('print-ready', true));
  }

  /** Print layout, every slide's content in, every card mounted, every scene copied. */
  async prepare(): Promise<void> {
    setMode('print', true);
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
    this.offAction();
    window.removeEventListener('beforeprint', this.onBefore);
    window.removeEventListener('afterprint', this.onAfter);
    setMode('print', false);
    setMode('print-ready', false);
  }
}
