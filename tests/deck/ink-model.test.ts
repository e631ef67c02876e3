import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as Y from 'yjs';
import { MAX_POINTS, MAX_STROKES, inkFile, parseInkFile, parseStroke, splitStroke, touches, type Stroke } from '../../src/deck/ink/model';
import { InkDoc, packPoints, unpackPoints } from '../../src/deck/ink/doc';
import { legacyStrokes, legacyVersion } from '../../src/deck/ink/legacy';
import { roundPoint } from '../../src/deck/ink/tools';

const stroke = (id: string, pts: number[] = [100, 100, 0.5, 200, 100, 0.5]): Stroke => ({ id, tool: 'pen', color: 'bad', size: 6, pts });
const ids = (d: InkDoc, slide = 's') => d.strokes(slide).map((k) => k.id);

/** Two windows' ink documents kept in step by hand (each update applied to the other at once, or later). */
function pair(): { a: InkDoc; b: InkDoc; flush(): void } {
  const da = new Y.Doc();
  const db = new Y.Doc();
  const queue: [Y.Doc, Uint8Array][] = [];
  da.on('update', (u: Uint8Array, o: unknown) => o !== 'net' && queue.push([db, u]));
  db.on('update', (u: Uint8Array, o: unknown) => o !== 'net' && queue.push([da, u]));
  return {
    a: new InkDoc(da),
    b: new InkDoc(db),
    flush: () => queue.splice(0).forEach(([d, u]) => Y.applyUpdate(d, u, 'net')),
  };
}

describe('ink document', () => {
  it('adds, erases, clears and undoes in order', () => {
    const d = new InkDoc(new Y.Doc());
    for (const id of ['a', 'b', 'c']) d.add('s', stroke(id));
    expect(ids(d)).toEqual(['a', 'b', 'c']);
    d.remove('s', new Set(['b']));
    expect(ids(d)).toEqual(['a', 'c']);
    d.clear('s');
    expect(ids(d)).toEqual([]);
    d.undo('s');
    expect(ids(d)).toEqual(['a', 'c']);
    d.undo('s');
    expect(ids(d)).toEqual(['a', 'b', 'c']);
    d.undo('s');
    expect(ids(d)).toEqual(['a', 'b']);
    d.undo('s');
    d.undo('s');
    expect(ids(d)).toEqual([]);
    expect(d.undo('s')).toBe(false);
    expect(d.remove('s', new Set(['zz']))).toBe(false);
  });

  it('keeps the points to 0.1 px and pressure to 0.01 through the packed form', () => {
    const pts = [0, 0, 0, 1279.9, 719.9, 1, -200, 920, 0.37, 12.3, 45.6, 0.5];
    expect(unpackPoints(packPoints(pts))).toEqual(pts);
    expect(packPoints(pts).byteLength).toBe(pts.length * 2);
    expect(unpackPoints(new Uint8Array(5))).toBeNull();
    expect(unpackPoints([1, 2, 3])).toBeNull();
  });

  it('strokes ended at the same moment in two windows all survive, and each window undoes only its own', () => {
    const { a, b, flush } = pair();
    for (let i = 0; i < 30; i++) {
      a.add('s', stroke(`a${i}`));
      b.add('s', stroke(`b${i}`));
    }
    flush();
    expect(ids(a).length).toBe(60);
    expect(ids(b)).toEqual(ids(a));
    // Both press undo at once: one stroke each goes, each its own window's last.
    a.undo('s');
    b.undo('s');
    flush();
    expect(ids(a)).toEqual(ids(b));
    expect(ids(a).length).toBe(58);
    expect(ids(a)).not.toContain('a29');
    expect(ids(a)).not.toContain('b29');
    expect(ids(a)).toContain('a28');
  });

  it('two windows inking a slide for the first time at once share one array', () => {
    const { a, b, flush } = pair();
    a.add('fresh', stroke('x'));
    b.add('fresh', stroke('y'));
    flush();
    expect(new Set(ids(a, 'fresh'))).toEqual(new Set(['x', 'y']));
    expect(ids(b, 'fresh')).toEqual(ids(a, 'fresh'));
  });

  it('any interleaving of two windows’ edits and deliveries converges (property)', () => {
    const op = fc.oneof(
      fc.record({ kind: fc.constant('add' as const), win: fc.boolean(), id: fc.integer({ min: 0, max: 30 }) }),
      fc.record({ kind: fc.constant('erase' as const), win: fc.boolean(), id: fc.integer({ min: 0, max: 30 }) }),
      fc.record({ kind: fc.constant('undo' as const), win: fc.boolean() }),
      fc.record({ kind: fc.constant('clear' as const), win: fc.boolean() }),
      fc.record({ kind: fc.constant('flush' as const) }),
    );
    fc.assert(
      fc.property(fc.array(op, { maxLength: 40 }), (ops) => {
        const { a, b, flush } = pair();
        for (const o of ops) {
          if (o.kind === 'flush') {
            flush();
            continue;
          }
          const d = o.win ? a : b;
          if (o.kind === 'add') d.add('s', stroke(`${o.win ? 'a' : 'b'}${o.id}`));
          else if (o.kind === 'erase') d.remove('s', new Set([`a${o.id}`, `b${o.id}`]));
          else if (o.kind === 'undo') d.undo('s');
          else d.clear('s');
        }
        flush();
        expect(ids(b)).toEqual(ids(a));
        expect(new Set(ids(a)).size).toBe(ids(a).length);
      }),
      { numRuns: 200 },
    );
  });

  it('a stored stroke that does not read is skipped; its neighbours and other slides stay', () => {
    const doc = new Y.Doc();
    const d = new InkDoc(doc);
    d.add('s', stroke('good-1'));
    doc.getArray('slide:s').push([{ id: 'bad', tool: 'pen', color: 'bad', size: 6, p: new Uint8Array([1, 2, 3]) }, 'garbage', null]);
    d.add('s', stroke('good-2'));
    d.add('t', stroke('other'));
    expect(ids(d)).toEqual(['good-1', 'good-2']);
    expect(ids(d, 't')).toEqual(['other']);
    expect(doc.getArray('slide:s').length).toBe(5); // kept aside, not deleted
    expect(d.slides().sort()).toEqual(['s', 't']);
  });

  it('splits a stroke that is too long instead of dropping it, and refuses one past the slide’s limit', () => {
    const n = MAX_POINTS * 2 + 10;
    const long = stroke(
      'long',
      Array.from({ length: n * 3 }, (_, i) => (i % 3 === 2 ? 0.5 : (i % 600) / 3)),
    );
    const parts = splitStroke(long);
    expect(parts.length).toBe(3);
    expect(parts.every((p) => p.pts.length <= 3 * MAX_POINTS)).toBe(true);
    // The parts share their joints: every point is kept, in order.
    const joined = parts.flatMap((p, i) => (i ? p.pts.slice(3) : p.pts));
    expect(joined).toEqual(long.pts);
    const d = new InkDoc(new Y.Doc());
    expect(d.add('s', long)).toBe('added');
    expect(d.strokes('s').length).toBe(3);
    for (let i = 3; i < MAX_STROKES; i++) d.add('s', stroke(`k${i}`));
    expect(d.strokes('s').length).toBe(MAX_STROKES);
    expect(d.add('s', stroke('one-too-many'))).toBe('full');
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

  it('reads its own export file (by slide id, and the old by number) and names what is wrong with others', () => {
    const deck = ['intro', 'euler', 'quat'];
    const file = JSON.stringify(inkFile('v2', new Map([['euler', [stroke('a')]]])));
    const ok = parseInkFile(file, deck);
    expect('slides' in ok && [...ok.slides.keys()]).toEqual(['euler']);
    expect('slides' in ok && ok.deck).toBe('v2');
    const old = JSON.stringify({ format: 'orientation-ink', version: 1, deck: 'x', slides: { 3: [stroke('b')] } });
    const oldOk = parseInkFile(old, deck);
    expect('slides' in oldOk && [...oldOk.slides.keys()]).toEqual(['quat']);
    expect(parseInkFile('not json', deck)).toEqual({ error: expect.stringContaining('JSON') });
    expect(parseInkFile('{"format":"other"}', deck)).toHaveProperty('error');
    expect(parseInkFile(old, ['a', 'b'])).toEqual({ error: expect.stringContaining('3') });
    expect(parseInkFile(JSON.stringify({ format: 'orientation-ink', version: 2, slides: { '<b>': [] } }), deck)).toHaveProperty('error');
    const broken = JSON.stringify({ format: 'orientation-ink', version: 2, slides: { intro: [{ id: 'a' }] } });
    expect(parseInkFile(broken, deck)).toEqual({ error: expect.stringContaining('손상') });
  });
});

describe('old version name and points', () => {
  it('changes with the slides, not otherwise', () => {
    const slides = [
      { title: 'A', steps: 0 },
      { title: 'B', steps: 2 },
    ];
    expect(legacyVersion(slides)).toBe(legacyVersion([...slides]));
    expect(legacyVersion(slides)).not.toBe(legacyVersion([slides[1], slides[0]]));
    expect(legacyVersion(slides)).not.toBe(legacyVersion([slides[0], { title: 'B', steps: 3 }]));
    expect(legacyVersion(slides)).toMatch(/^[0-9a-z]+$/);
  });

  it('reads an old stored entry’s strokes, skipping a bad one; an entry that does not read is null', () => {
    const entry = JSON.stringify({ rev: 3, by: 'w', strokes: [stroke('a'), { id: 'x', pts: 'no' }, stroke('b')], history: [] });
    expect(legacyStrokes(entry)?.map((k) => k.id)).toEqual(['a', 'b']);
    expect(legacyStrokes('{broken')).toBeNull();
    expect(legacyStrokes(null)).toBeNull();
  });

  it('rounds to 0.1 px and clamps pressure', () => {
    expect(roundPoint(10.04, 20.06, 1.5)).toEqual([10, 20.1, 1]);
    expect(roundPoint(0, 0, -1)).toEqual([0, 0, 0]);
  });
});
