// The canvas contrast analysis (tests/browser/contrast.ts) on pictures drawn here, pixel by pixel:
// it finds a palette colour at each strength it is drawn at (an opaque stroke, a translucent one),
// passes over antialiased edges and surfaces, and reads a label's text against what is around it.
import { describe, expect, it } from 'vitest';
import { contrast, hexRgb, inkContrast, labelContrast, type Rgb } from '../browser/contrast';
import type { Pixels } from '../browser/harness';

const WHITE: Rgb = [255, 255, 255];
const RED = hexRgb('#d62728');
const PURPLE = hexRgb('#8250df');
const ACCENT = hexRgb('#e36209');
const INKS = [
  { name: 'x', color: RED },
  { name: 'purple', color: PURPLE },
  { name: 'accent', color: ACCENT },
];

/** A w × h picture of `bg`. */
function picture(w: number, h: number, bg: Rgb): Pixels & { data: Uint8Array } {
  const data = new Uint8Array(w * h * 4);
  for (let i = 0; i < data.length; i += 4) data.set([...bg, 255], i);
  return { width: w, height: h, data };
}

/** Paints the rectangle (x, y, w, h) of `p` in `c` at strength `a` over what is there (as a GPU blends). */
function paint(p: Pixels & { data: Uint8Array }, x: number, y: number, w: number, h: number, c: Rgb, a = 1): void {
  for (let v = y; v < y + h; v++)
    for (let u = x; u < x + w; u++) {
      const i = 4 * (v * p.width + u);
      for (let k = 0; k < 3; k++) p.data[i + k] = Math.round(a * c[k] + (1 - a) * p.data[i + k]);
    }
}

const blend = (c: Rgb, a: number, bg: Rgb): Rgb => c.map((v, k) => Math.round(a * v + (1 - a) * bg[k])) as unknown as Rgb;

describe('contrast from pixels', () => {
  it('computes WCAG ratios', () => {
    expect(contrast([0, 0, 0], WHITE)).toBeCloseTo(21, 5);
    expect(contrast(hexRgb('#767676'), WHITE)).toBeCloseTo(4.54, 2);
    expect(contrast(RED, WHITE)).toBeCloseTo(contrast(WHITE, RED), 10);
  });

  it('finds each strength a colour is drawn at, and its ratio on the background', () => {
    const p = picture(240, 120, WHITE);
    paint(p, 10, 10, 200, 3, RED); // an opaque stroke
    paint(p, 10, 40, 200, 2, PURPLE, 0.55); // a translucent one
    const { background, levels } = inkContrast(p, INKS, []);
    expect(background).toEqual(WHITE);
    expect(levels.map((l) => [l.name, Math.round(l.alpha * 10) / 10])).toEqual([
      ['purple', 0.6],
      ['x', 1],
    ]);
    expect(levels[0].ratio).toBeCloseTo(contrast(blend(PURPLE, 0.55, WHITE), WHITE), 2);
    expect(levels[0].ratio).toBeLessThan(3);
    expect(levels[1].ratio).toBeCloseTo(contrast(RED, WHITE), 2);
  });

  it('passes over antialiased edges, surfaces, what is skipped and faint tints', () => {
    const p = picture(240, 160, WHITE);
    paint(p, 10, 10, 200, 3, RED);
    paint(p, 10, 9, 200, 1, RED, 0.5); // the stroke's edges
    paint(p, 10, 13, 200, 1, RED, 0.4);
    paint(p, 20, 40, 80, 80, ACCENT, 0.5); // a box's face in a tint of the accent
    paint(p, 120, 60, 100, 2, PURPLE, 0.5); // a translucent stroke, but under a label
    paint(p, 120, 100, 100, 3, PURPLE, 0.15); // a tint, not a line
    const { levels } = inkContrast(p, INKS, [{ x: 115, y: 55, w: 110, h: 12 }]);
    expect(levels.map((l) => l.name)).toEqual(['x']);
  });

  it('a neutral colour is found at its full strength only (the grid and shadows are grey too)', () => {
    const grey = hexRgb('#848d97');
    const p = picture(240, 120, WHITE);
    paint(p, 10, 10, 200, 3, grey);
    paint(p, 10, 40, 200, 1, grey, 0.5);
    const { levels } = inkContrast(p, [{ name: 'grey', color: grey }], []);
    expect(levels).toHaveLength(1);
    expect(levels[0].alpha).toBeGreaterThan(0.95);
    expect(levels[0].ratio).toBeCloseTo(contrast(grey, WHITE), 2);
  });

  it('reads a label as drawn: its strongest pixels against the colour around its box', () => {
    const text = hexRgb('#57606a');
    const tint = blend(ACCENT, 0.15, WHITE);
    const p = picture(120, 60, WHITE);
    paint(p, 20, 10, 80, 40, tint); // a sector's tint under the label
    for (let x = 32; x < 88; x += 6) paint(p, x, 22, 3, 14, text); // its strokes…
    for (let x = 35; x < 88; x += 6) paint(p, x, 22, 1, 14, text, 0.5); // …antialiased
    const r = labelContrast(p, { x: 30, y: 20, w: 60, h: 20 })!;
    expect(r.around).toEqual(tint);
    expect(r.text).toEqual(text);
    expect(r.ratio).toBeCloseTo(contrast(text, tint), 5);
  });
});
