import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  CANDIDATES,
  GAP,
  candidateOffset,
  createObstacles,
  placeLabels,
  segmentHitsBox,
  type Obstacles,
  type PlacedLabel,
} from '../../src/scenes/kit/label-placement';

const W = 600;
const H = 400;

/** A w × h label preferring centre (px, py), anchored there, inside the W × H panel. */
function label(px: number, py: number, w = 60, h = 20, choice = 0): PlacedLabel {
  return { ax: px, ay: py, px, py, w, h, bx0: 0, by0: 0, bx1: W, by1: H, active: true, choice, x: 0, y: 0 };
}

/** Whether two placed labels' boxes overlap. */
function overlaps(a: PlacedLabel, b: PlacedLabel): boolean {
  return Math.abs(a.x - b.x) < (a.w + b.w) / 2 && Math.abs(a.y - b.y) < (a.h + b.h) / 2;
}

/** Whether a placed label's box overlaps the box [x0, y0, x1, y1]. */
function coversBox(l: PlacedLabel, x0: number, y0: number, x1: number, y1: number): boolean {
  return l.x + l.w / 2 > x0 && l.x - l.w / 2 < x1 && l.y + l.h / 2 > y0 && l.y - l.h / 2 < y1;
}

const inside = (l: PlacedLabel) => l.x - l.w / 2 >= l.bx0 && l.x + l.w / 2 <= l.bx1 && l.y - l.h / 2 >= l.by0 && l.y + l.h / 2 <= l.by1;

function obstacles(rects: number[][] = [], segments: number[][] = []): Obstacles {
  const o = createObstacles();
  for (const r of rects) o.rects.push(...r);
  o.rectCount = rects.length;
  for (const s of segments) o.segments.push(...s);
  o.segmentCount = segments.length;
  return o;
}

describe('label placement', () => {
  it('a label with nothing in its way stays at its preferred centre', () => {
    const l = label(300, 200);
    placeLabels([l], 1, obstacles());
    expect([l.x, l.y, l.choice]).toEqual([300, 200, 0]);
  });

  it('of two labels at one point the first keeps it and the second moves off it, nearest first (a line up or down)', () => {
    const a = label(300, 200);
    const b = label(300, 200);
    placeLabels([a, b], 2, obstacles());
    expect([a.x, a.y]).toEqual([300, 200]);
    expect(overlaps(a, b)).toBe(false);
    expect(b.x).toBe(300);
    expect(Math.abs(b.y - 200)).toBe(2 * (10 + GAP)); // one line: two half-height steps
  });

  it('a label leaves a box obstacle (a knob) and the panel edge, and stays inside the panel', () => {
    const knob = [290, 190, 310, 210];
    const a = label(300, 200);
    const edge = label(590, 10); // half outside the top right corner
    placeLabels([a, edge], 2, obstacles([knob]));
    expect(coversBox(a, knob[0], knob[1], knob[2], knob[3])).toBe(false);
    expect(inside(a) && inside(edge)).toBe(true);
  });

  it('a label does not cross a drawn line, except the line ending at its own anchor (the arrow it names)', () => {
    const line = [200, 200, 400, 200];
    const crossing = label(300, 203);
    crossing.ay = 240; // names a point below the line
    const own = label(400, 200); // at the arrow's tip
    placeLabels([crossing, own], 2, obstacles([], [line]));
    const box = (l: PlacedLabel) => [l.x - l.w / 2, l.y - l.h / 2, l.x + l.w / 2, l.y + l.h / 2] as const;
    expect(segmentHitsBox(200, 200, 400, 200, ...box(crossing))).toBe(false);
    expect([own.x, own.y]).toEqual([400, 200]);
  });

  it("keeps the previous frame's place while it is free and near, and returns home from a far one", () => {
    const off = [0, 0];
    const distance = (k: number) => (candidateOffset(k, 60, 20, off), Math.hypot(off[0], off[1]));
    const ks = Array.from({ length: CANDIDATES - 1 }, (_, i) => i + 1).sort((a, b) => distance(a) - distance(b));
    const near = label(300, 200, 60, 20, ks[0]); // a step of a quarter width
    placeLabels([near], 1, obstacles());
    expect(distance(ks[0])).toBeGreaterThan(0);
    expect(near.choice).toBe(ks[0]);
    const far = label(300, 200, 60, 20, ks[ks.length - 1]); // the grid's far corner
    placeLabels([far], 1, obstacles());
    expect(far.choice).toBe(0);
  });

  it('hidden labels take no place', () => {
    const a = label(300, 200);
    a.active = false;
    const b = label(300, 200);
    placeLabels([a, b], 2, obstacles());
    expect([b.x, b.y]).toEqual([300, 200]);
  });

  it('segmentHitsBox: crossing, inside, beside and touching a corner', () => {
    expect(segmentHitsBox(0, 5, 20, 5, 5, 0, 15, 10)).toBe(true);
    expect(segmentHitsBox(6, 4, 8, 6, 5, 0, 15, 10)).toBe(true);
    expect(segmentHitsBox(0, 20, 20, 20, 5, 0, 15, 10)).toBe(false);
    expect(segmentHitsBox(0, 0, 4, 30, 5, 0, 15, 10)).toBe(false);
  });
});

/**
 * Instances with a known solution: each label's true box sits in its own cell of a 4 × 8 grid over
 * the panel (so true boxes are apart by more than the gap), some free cells hold obstacle boxes,
 * and each label prefers the centre its true place is a random candidate away from.
 */
const solvable = fc.uniqueArray(fc.integer({ min: 0, max: 31 }), { minLength: 1, maxLength: 12 }).chain((cells) =>
  fc.record({
    cells: fc.constant(cells),
    sizes: fc.array(fc.record({ w: fc.integer({ min: 16, max: 120 }), h: fc.integer({ min: 16, max: 28 }) }), {
      minLength: cells.length,
      maxLength: cells.length,
    }),
    picks: fc.array(fc.integer({ min: 0, max: CANDIDATES - 1 }), { minLength: cells.length, maxLength: cells.length }),
    jitter: fc.array(fc.integer({ min: -5, max: 5 }), { minLength: cells.length, maxLength: cells.length }),
    blocks: fc.uniqueArray(fc.integer({ min: 0, max: 31 }), { maxLength: 6 }),
  }),
);

/** The cell's centre: 4 columns of 150 px, 8 rows of 50 px. */
const cellCentre = (c: number) => [(c % 4) * 150 + 75, Math.floor(c / 4) * 50 + 25];

function build(inst: { cells: number[]; sizes: { w: number; h: number }[]; picks: number[]; jitter: number[]; blocks: number[] }) {
  const off = [0, 0];
  const labels = inst.cells.map((c, i) => {
    const [cx, cy] = cellCentre(c);
    const { w, h } = inst.sizes[i];
    const tx = cx + inst.jitter[i];
    const ty = cy + Math.sign(inst.jitter[i]);
    candidateOffset(inst.picks[i], w, h, off);
    const l = label(tx - off[0], ty - off[1], w, h);
    return l;
  });
  // Obstacles only in cells no label's true box uses, inset so they keep the gap from neighbours.
  const rects = inst.blocks
    .filter((b) => !inst.cells.includes(b))
    .map((b) => {
      const [cx, cy] = cellCentre(b);
      return [cx - 60, cy - 15, cx + 60, cy + 15];
    });
  return { labels, o: obstacles(rects) };
}

describe('label placement (properties)', () => {
  it('when the candidates hold a placement with no overlaps, the output has none: labels, obstacles, bounds', () => {
    fc.assert(
      fc.property(solvable, (inst) => {
        const { labels, o } = build(inst);
        placeLabels(labels, labels.length, o);
        for (let i = 0; i < labels.length; i++) {
          expect(inside(labels[i])).toBe(true);
          for (let j = 0; j < i; j++) expect(overlaps(labels[i], labels[j])).toBe(false);
          for (let r = 0; r < o.rectCount * 4; r += 4)
            expect(coversBox(labels[i], o.rects[r], o.rects[r + 1], o.rects[r + 2], o.rects[r + 3])).toBe(false);
        }
      }),
      { numRuns: 300 },
    );
  });

  it('is deterministic and every label lands on one of its candidates', () => {
    const box = fc.record({
      x: fc.integer({ min: 0, max: W }),
      y: fc.integer({ min: 0, max: H }),
      w: fc.integer({ min: 10, max: 160 }),
      h: fc.integer({ min: 16, max: 30 }),
      prev: fc.integer({ min: 0, max: CANDIDATES - 1 }),
    });
    fc.assert(
      fc.property(
        fc.array(box, { minLength: 1, maxLength: 20 }),
        fc.array(fc.integer({ min: 0, max: W }), { maxLength: 8 }),
        (boxes, knobs) => {
          const make = () => boxes.map((b) => label(b.x, b.y, b.w, b.h, b.prev));
          const rects = knobs.map((x) => [x - 10, H / 2 - 10, x + 10, H / 2 + 10]);
          const first = make();
          const second = make();
          placeLabels(first, first.length, obstacles(rects));
          placeLabels(second, second.length, obstacles(rects));
          expect(second.map((l) => [l.x, l.y, l.choice])).toEqual(first.map((l) => [l.x, l.y, l.choice]));
          const off = [0, 0];
          for (const l of first) {
            candidateOffset(l.choice, l.w, l.h, off);
            expect([l.x, l.y]).toEqual([l.px + off[0], l.py + off[1]]);
          }
        },
      ),
      { numRuns: 200 },
    );
  });
});
