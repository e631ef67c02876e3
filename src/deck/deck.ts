// The deck: one state (slide index + step) over the static `<section data-slide>` elements the
// build put in the page. It shows the current slide and announces changes; it knows nothing of
// what a slide contains. Controllers (keyboard, touch, hash, overview, presenter, …) call its
// moves and listen to its changes.
import * as nav from './state';
import type { DeckShape, DeckState } from './state';

/** Why the deck moved: controllers use it to avoid echoing a move back to where it came from. */
export type MoveSource = 'init' | 'key' | 'touch' | 'hash' | 'ui' | 'remote' | 'scroll';

export interface DeckChange {
  readonly state: DeckState;
  readonly previous: DeckState | null;
  readonly source: MoveSource;
}

type Listener = (change: DeckChange) => void;

export class Deck {
  readonly sections: readonly HTMLElement[];
  readonly shape: DeckShape;
  private current: DeckState | null = null;
  /** False in the reading layout, where every step is shown and next/prev move whole slides. */
  useSteps = true;
  private readonly listeners = new Set<Listener>();

  constructor(readonly root: HTMLElement) {
    this.sections = Array.from(root.querySelectorAll<HTMLElement>('section[data-slide]'));
    this.shape = { steps: this.sections.map((s) => Number(s.dataset.steps) || 0) };
  }

  get count(): number {
    return this.sections.length;
  }

  get state(): DeckState {
    return this.current ?? { index: 0, step: 0 };
  }

  get section(): HTMLElement {
    return this.sections[this.state.index];
  }

  /** Subscribes to changes; returns the unsubscribe function. */
  onChange(listener: Listener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** Moves to `state` (normalised into range) and notifies listeners if anything changed. */
  show(state: DeckState, source: MoveSource): void {
    const s = nav.goTo(this.shape, state.index, state.step);
    const previous = this.current;
    if (previous && previous.index === s.index && previous.step === s.step) return;
    this.current = s;
    this.render(previous, s);
    const change: DeckChange = { state: s, previous, source };
    for (const l of this.listeners) l(change);
  }

  next(source: MoveSource): void {
    this.show((this.useSteps ? nav.next : nav.nextSlide)(this.shape, this.state), source);
  }

  prev(source: MoveSource): void {
    this.show((this.useSteps ? nav.prev : nav.prevSlide)(this.shape, this.state), source);
  }

  /** Slide `index` (0-based), fully revealed when coming back from a later slide. */
  goTo(index: number, source: MoveSource, step: number | 'all' = 0): void {
    this.show(nav.goTo(this.shape, index, step), source);
  }

  first(source: MoveSource): void {
    this.goTo(0, source);
  }

  last(source: MoveSource): void {
    this.goTo(this.count - 1, source);
  }

  /** Title of slide `index`. */
  title(index: number): string {
    return this.sections[index]?.dataset.title ?? '';
  }

  /** Forgets every listener and un-marks the current slide and its steps. */
  destroy(): void {
    this.listeners.clear();
    for (const s of this.sections) {
      s.removeAttribute('aria-current');
      s.classList.remove('is-current');
      s.querySelectorAll('.step').forEach((el) => el.classList.remove('is-shown', 'is-latest'));
    }
    this.current = null;
  }

  private render(previous: DeckState | null, s: DeckState): void {
    if (!previous || previous.index !== s.index) {
      const old = previous ? this.sections[previous.index] : null;
      if (old) {
        old.removeAttribute('aria-current');
        old.classList.remove('is-current');
      }
      const cur = this.sections[s.index];
      cur.setAttribute('aria-current', 'page');
      cur.classList.add('is-current');
    }
    const steps = this.sections[s.index].querySelectorAll<HTMLElement>('.step');
    steps.forEach((el) => {
      const n = Number(el.dataset.step);
      el.classList.toggle('is-shown', n <= s.step);
      el.classList.toggle('is-latest', n === s.step);
    });
  }
}
