// Exercise controller: mounts the exercise cards of a slide when it is first shown. The
// exercises module (parser, checker, KaTeX solutions) loads only when a card is reached.
import type { Deck } from './deck';

type ExercisesModule = typeof import('../exercises');

export class ExerciseController {
  private module: Promise<ExercisesModule> | null = null;
  private readonly mounted = new Map<HTMLElement, { dispose(): void }>();
  private readonly off: () => void;

  constructor(private readonly deck: Deck) {
    this.off = deck.onChange(() => void this.mountCurrent());
    void this.mountCurrent();
  }

  /** Mounts the cards of the current slide (and of every slide, with `all`), once their content is in. */
  async mountCurrent(all = false): Promise<void> {
    const section = this.deck.section;
    await (all ? this.deck.ensureAll() : this.deck.ensureContent(this.deck.state.index));
    const scope = all ? this.deck.root : section;
    const cards = Array.from(scope.querySelectorAll<HTMLElement>('[data-exercise]')).filter((el) => !this.mounted.has(el));
    if (!cards.length) return;
    // Solutions show formulas: the content stylesheet (KaTeX) comes with the cards.
    this.module ??= Promise.all([import('../exercises'), import('../styles/content')]).then(([m]) => m);
    const { mountExercise } = await this.module;
    for (const el of cards) if (!this.mounted.has(el)) this.mounted.set(el, mountExercise(el));
  }

  destroy(): void {
    this.off();
    for (const m of this.mounted.values()) m.dispose();
    this.mounted.clear();
  }
}
