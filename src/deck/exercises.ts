// Exercise controller: mounts the exercise cards of a slide when it is first shown. The
// exercises module (parser, checker, KaTeX solutions) loads only when a card is reached; a failed
// load shows a retry message (./retry) and is tried again on the next visit or when online.
import type { Deck } from './deck';
import { clearLoadError, showLoadError } from './retry';
import { onNetworkBack } from './network-back';
import { raiseNotice } from './notice';
import type { AnswerSink } from '../class/poll';
import { tr } from '../i18n/text';

type ExercisesModule = typeof import('../exercises');

export class ExerciseController {
  private module: Promise<ExercisesModule> | null = null;
  private readonly mounted = new Map<HTMLElement, { dispose(): void }>();
  private readonly off: () => void;
  private readonly offNetworkBack: () => void;

  constructor(
    private readonly deck: Deck,
    /** A student's way to answer the class poll (src/class/poll.ts), while they are in a class. */
    private readonly answers: () => AnswerSink | null = () => null,
  ) {
    this.off = deck.onChange(() => void this.mountCurrent());
    this.offNetworkBack = onNetworkBack(() => void this.mountCurrent());
    void this.mountCurrent();
  }

  /** Mounts the cards of the current slide (and of every slide, with `all`), once their content is in. */
  async mountCurrent(all = false): Promise<void> {
    // Formulas a failed KaTeX load left as TeX get another try on every visit.
    this.module?.then((m) => m.retryTypeset()).catch(() => undefined);
    const section = this.deck.section;
    await (all ? this.deck.ensureAll() : this.deck.ensureContent(this.deck.state.index));
    const scope = all ? this.deck.root : section;
    const cards = Array.from(scope.querySelectorAll<HTMLElement>('[data-exercise]')).filter((el) => !this.mounted.has(el));
    if (!cards.length) return;
    let mod: ExercisesModule;
    try {
      // Solutions show formulas: the content stylesheet (KaTeX) comes with the cards.
      mod = await (this.module ??= Promise.all([import('../exercises'), import('../styles/content')]).then(([m]) => m));
    } catch {
      this.module = null; // not remembered: the next visit tries again
      for (const el of cards) showLoadError(el, tr('연습 문제를', 'The exercise'), () => void this.mountCurrent(all));
      return;
    }
    for (const el of cards) {
      if (this.mounted.has(el)) continue;
      clearLoadError(el);
      this.mounted.set(el, mod.mountExercise(el, raiseNotice, this.answers));
    }
  }

  destroy(): void {
    this.off();
    this.offNetworkBack();
    for (const m of this.mounted.values()) m.dispose();
    this.mounted.clear();
  }
}
