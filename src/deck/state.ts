// The deck's state, kept apart from the DOM: which slide (0-based index) and how many of its
// step-reveal items are shown. Every move is a pure function from one state to the next.

export interface DeckState {
  /** 0-based slide index. */
  readonly index: number;
  /** Step-reveal items shown on the current slide (0 … steps[index]). */
  readonly step: number;
}

export interface DeckShape {
  /** Step-reveal item count of each slide; its length is the slide count. */
  readonly steps: readonly number[];
}

const clamp = (x: number, lo: number, hi: number): number => Math.min(hi, Math.max(lo, x));

/** Slide `index` (clamped into range), with `step` items shown (clamped; 'all' shows every one). */
export function goTo(shape: DeckShape, index: number, step: number | 'all' = 0): DeckState {
  const i = clamp(Math.trunc(Number.isFinite(index) ? index : 0), 0, Math.max(0, shape.steps.length - 1));
  const max = shape.steps[i] ?? 0;
  return { index: i, step: step === 'all' ? max : clamp(Math.trunc(step), 0, max) };
}

/** Next step-reveal item, else the next slide; stays put on the last. */
export function next(shape: DeckShape, s: DeckState): DeckState {
  if (s.step < (shape.steps[s.index] ?? 0)) return { index: s.index, step: s.step + 1 };
  return s.index + 1 < shape.steps.length ? goTo(shape, s.index + 1, 0) : s;
}

/** Previous step, else the previous slide fully revealed (as reveal.js does); stays put on the first. */
export function prev(shape: DeckShape, s: DeckState): DeckState {
  if (s.step > 0) return { index: s.index, step: s.step - 1 };
  return s.index > 0 ? goTo(shape, s.index - 1, 'all') : s;
}

/** Next slide, skipping remaining steps. */
export function nextSlide(shape: DeckShape, s: DeckState): DeckState {
  return goTo(shape, s.index + 1, 0);
}

/** Previous slide, skipping steps. */
export function prevSlide(shape: DeckShape, s: DeckState): DeckState {
  return goTo(shape, s.index - 1, 'all');
}
