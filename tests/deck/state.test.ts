import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { goTo, next, nextSlide, prev, prevSlide, type DeckShape } from '../../src/deck/state';

const shape: DeckShape = { steps: [0, 2, 0, 3] };

describe('navigation', () => {
  it('walks steps before slides, forward and back', () => {
    let s = goTo(shape, 0);
    const seen: string[] = [];
    for (let i = 0; i < 9; i++) {
      seen.push(`${s.index}.${s.step}`);
      s = next(shape, s);
    }
    expect(seen).toEqual(['0.0', '1.0', '1.1', '1.2', '2.0', '3.0', '3.1', '3.2', '3.3']);
    expect(next(shape, s)).toEqual({ index: 3, step: 3 });
    expect(prev(shape, goTo(shape, 2))).toEqual({ index: 1, step: 2 });
    expect(prev(shape, { index: 1, step: 1 })).toEqual({ index: 1, step: 0 });
    expect(prev(shape, goTo(shape, 0))).toEqual({ index: 0, step: 0 });
  });
  it('skips steps with nextSlide/prevSlide and clamps goTo', () => {
    expect(nextSlide(shape, { index: 1, step: 0 })).toEqual({ index: 2, step: 0 });
    expect(prevSlide(shape, { index: 2, step: 0 })).toEqual({ index: 1, step: 2 });
    expect(goTo(shape, 99)).toEqual({ index: 3, step: 0 });
    expect(goTo(shape, -5)).toEqual({ index: 0, step: 0 });
    expect(goTo(shape, NaN)).toEqual({ index: 0, step: 0 });
    expect(goTo(shape, 3, 'all')).toEqual({ index: 3, step: 3 });
    expect(goTo(shape, 1, 7)).toEqual({ index: 1, step: 2 });
  });
  it('never leaves the deck (property)', () => {
    fc.assert(
      fc.property(fc.array(fc.constantFrom('n', 'p', 'N', 'P')), fc.integer({ min: -3, max: 10 }), (moves, start) => {
        let s = goTo(shape, start);
        for (const m of moves)
          s = m === 'n' ? next(shape, s) : m === 'p' ? prev(shape, s) : m === 'N' ? nextSlide(shape, s) : prevSlide(shape, s);
        return s.index >= 0 && s.index < 4 && s.step >= 0 && s.step <= shape.steps[s.index];
      }),
    );
  });
});
