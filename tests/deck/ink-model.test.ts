import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  EMPTY_INK,
  HISTORY_LIMIT,
  addStroke,
  clearInk,
  inkFile,
  newer,
  parseInkFile,
  parseSlideInk,
  parseStroke,
  removeStrokes,
  replaceStrokes,
  touches,
  undo,
  type SlideInk,
  type Stroke,
} from '../../src/deck/ink/model';
import { deckVersion } from '../../src/deck/ink/version';
import { roundPoint } from '../../src/deck/ink/tools';

const stroke = (id: string, pts: number[] = [100, 100, 0.5, 200, 100, 0.5]): Stroke => ({ id, tool: 'pen', color: 'bad', size: 6, pts });
const ids = (s: SlideInk) => s.strokes.map((k) => k.id);

describe('ink edits', () => {
  it('adds, erases, clears and undoes in order', () => {
    let s = addStroke(addStroke(addStroke(EMPTY_INK, stroke('a')), stroke('b')), stroke('c'));
    expect(ids(s)).toEqual(['a', 'b', 'c']);
    s = removeStrokes(s, ['b']);
    expect(ids(s)).toEqual(['a', 'c']);
    s = clearInk(s);
    expect(ids(s)).toEqual([]);
    s = undo(s);
    expect(ids(s)).toEqual(['a', 'c']);
    s = undo(s);
    expect(ids(s)).toEqual(['a', 'b', 'c']);
    s = undo(s);
    expect(ids(s)).toEqual(['a', 'b']);
    expect(undo(undo(undo(s))).strokes).toEqual([]);
    expect(undo(EMPTY_INK)).toBe(EMPTY_INK);
  });

  it('adding a stroke id twice, or erasing nothing, changes nothing', () => {
    const s = addStroke(EMPTY_INK, stroke('a'));
    expect(addStroke(s, stroke('a'))).toBe(s);
    expect(removeStrokes(s, ['zz'])).toBe(s);
    expect(clearInk(EMPTY_INK)).toBe(EMPTY_INK);
  });

  it('an import replaces the strokes and one undo restores them', () => {
    const s = addStroke(EMPTY_INK, stroke('a'));
    const r = replaceStrokes(s, [stroke('x'), stroke('y')]);
    expect(ids(r)).toEqual(['x', 'y']);
    expect(ids(undo(r))).toEqual(['a']);
  });

  it('keeps at most HISTORY_LIMIT edits', () => {
    let s = EMPTY_INK;
    for (let i = 0; i < HISTORY_LIMIT + 10; i++) s = addStroke(s, stroke(`s${i}`));
    expect(s.history.length).toBe(HISTORY_LIMIT);
    for (let i = 0; i < HISTORY_LIMIT + 10; i++) s = undo(s);
    expect(s.strokes.length).toBe(10);
  });

  it('undo takes back any sequence of edits, one at a time (property)', () => {
    const op = fc.oneof(
      fc.record({ kind: fc.constant('add' as const), id: fc.integer({ min: 0, max: 30 }) }),
      fc.record({ kind: fc.constant('erase' as const), pick: fc.array(fc.integer({ min: 0, max: 30 }), { maxLength: 4 }) }),
      fc.record({ kind: fc.constant('clear' as const) }),
    );
    fc.assert(
      fc.property(fc.array(op, { maxLength: 25 }), (ops) => {
        const states: SlideInk[] = [EMPTY_INK];
        let s = EMPTY_INK;
        for (const o of ops) {
          const next =
            o.kind === 'add'
              ? addStroke(s, stroke(`k${o.id}`))
              : o.kind === 'erase'
                ? removeStrokes(
                    s,
                    o.pick.map((i) => `k${i}`),
                  )
                : clearInk(s);
          if (next !== s) states.push(next);
          s = next;
        }
        for (let i = states.length - 1; i > 0; i--) {
          s = undo(s);
          expect(ids(s)).toEqual(ids(states[i - 1]));
        }
      }),
    );
  });
});

describe('ink sync order', () => {
  it('last writer wins; equal stamps are the same write', () => {
    const a = { ...EMPTY_INK, rev: 3, by: 'aaa' };
    expect(newer({ ...a, rev: 4 }, a)).toBe(true);
    expect(newer(a, { ...a, rev: 4 })).toBe(false);
    expect(newer({ ...a, by: 'bbb' }, a)).toBe(true);
    expect(newer(a, { ...a, by: 'bbb' })).toBe(false);
    expect(newer(a, a)).toBe(false);
  });
});

describe('eraser hit test', () => {
  const s = stroke('a', [100, 100, 0.5, 300, 100, 0.5]);
  it('touches along a segment, not only at its points', () => {
    expect(touches(s, 200, 105, 4)).toBe(true); // 5 px off the middle; reach 4 + 3
    expect(touches(s, 200, 111, 4)).toBe(false);
    expect(touches(s, 320, 100, 4)).toBe(false);
    expect(touches(stroke('d', [50, 50, 0.5]), 52, 52, 1)).toBe(true);
  });
});

describe('untrusted ink', () => {
  it('accepts a well-formed stroke and rejects malformed ones', () => {
    expect(parseStroke(stroke('ok-1'))).toEqual(stroke('ok-1'));
    const bad = [
      null,
      'x',
      { ...stroke('a'), id: '<img onerror=x>' },
      { ...stroke('a'), tool: 'laser' },
      { ...stroke('a'), color: 'red' },
      { ...stroke('a'), size: 0 },
      { ...stroke('a'), size: 1000 },
      { ...stroke('a'), pts: [1, 2] },
      { ...stroke('a'), pts: [1, 2, 0.5, NaN, 1, 0.5] },
      { ...stroke('a'), pts: [1, 2, 3] },
      { ...stroke('a'), pts: [1e6, 2, 0.5] },
      { ...stroke('a'), pts: ['1', 2, 0.5] },
    ];
    for (const b of bad) expect(parseStroke(b)).toBeNull();
  });

  it('round-trips a slide with history through JSON', () => {
    const s = { ...removeStrokes(addStroke(addStroke(EMPTY_INK, stroke('a')), stroke('b')), ['a']), rev: 7, by: 'w1' };
    expect(parseSlideInk(JSON.parse(JSON.stringify(s)))).toEqual(s);
    expect(parseSlideInk({ ...s, rev: -1 })).toBeNull();
    expect(parseSlideInk({ ...s, strokes: [stroke('a'), stroke('a')] })).toBeNull();
  });

  it('reads its own export file and names what is wrong with others', () => {
    const file = JSON.stringify(inkFile('v1', new Map([[3, [stroke('a')]]])));
    const ok = parseInkFile(file, 10);
    expect('slides' in ok && [...ok.slides.keys()]).toEqual([3]);
    expect('slides' in ok && ok.deck).toBe('v1');
    expect(parseInkFile('not json', 10)).toEqual({ error: expect.stringContaining('JSON') });
    expect(parseInkFile('{"format":"other"}', 10)).toHaveProperty('error');
    expect(parseInkFile(file, 2)).toEqual({ error: expect.stringContaining('3') });
    const broken = JSON.stringify({ format: 'orientation-ink', version: 1, slides: { 1: [{ id: 'a' }] } });
    expect(parseInkFile(broken, 10)).toEqual({ error: expect.stringContaining('손상') });
  });
});

describe('deck version and points', () => {
  it('changes with the slides, not otherwise', () => {
    const slides = [
      { title: 'A', steps: 0 },
      { title: 'B', steps: 2 },
    ];
    expect(deckVersion(slides)).toBe(deckVersion([...slides]));
    expect(deckVersion(slides)).not.toBe(deckVersion([slides[1], slides[0]]));
    expect(deckVersion(slides)).not.toBe(deckVersion([slides[0], { title: 'B', steps: 3 }]));
    expect(deckVersion(slides)).toMatch(/^[0-9a-z]+$/);
  });

  it('rounds to 0.1 px and clamps pressure', () => {
    expect(roundPoint(10.04, 20.06, 1.5)).toEqual([10, 20.1, 1]);
    expect(roundPoint(0, 0, -1)).toEqual([0, 0, 0]);
  });
});
