// Contrast measured from a screenshot's pixels, as a person sees the canvas (pure: used by
// scene-walk.test.ts and high-contrast.test.ts on a scene viewport's pixels, and unit-tested
// on drawn pictures in tests/scenes/pixel-contrast.test.ts).
//
// - labelContrast: a label's text as drawn (the pixels inside its box farthest from the background)
//   against the background drawn behind it (the most common colour in and just around its box).
// - inkContrast: the canvas's background is its most common colour; a palette colour's pixels are
//   those on the line from the background to it (blends of the two: α = 1 is the colour itself, a
//   translucent stroke lies lower). Each strength it is drawn at — a sharp peak of α with enough
//   pixels — is measured against the background. Not counted: antialiased edges (next to a stronger
//   pixel of the same colour), surfaces (wider than a stroke both across and down: a box's face),
//   faint tints (under α 0.3), and a grey below full strength (it is the grid's and the shadows' too).
import type { Pixels } from './harness';

export type Rgb = readonly [number, number, number];

/** A rectangle in the image's pixels. */
export interface Box {
  readonly x: number;
  readonly y: number;
  readonly w: number;
  readonly h: number;
}

export function hexRgb(hex: string): Rgb {
  return [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)) as unknown as Rgb;
}

export function rgbHex(c: Rgb): string {
  return `#${c.map((v) => Math.round(v).toString(16).padStart(2, '0')).join('')}`;
}

/** sRGB channel (0–255) → linear light, per WCAG 2. */
const LINEAR = Array.from({ length: 256 }, (_, v) => {
  const c = v / 255;
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
});
const lin = (v: number) => LINEAR[Math.max(0, Math.min(255, Math.round(v)))];

/** WCAG 2's relative luminance of an sRGB colour (0–255 channels). */
export function luminance([r, g, b]: Rgb): number {
  return 0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b);
}

/** WCAG 2's contrast ratio of two colours (1 to 21). */
export function contrast(a: Rgb, b: Rgb): number {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
}

const at = (p: Pixels, i: number): Rgb => [p.data[i], p.data[i + 1], p.data[i + 2]];
const key = (p: Pixels, i: number) => (p.data[i] << 16) | (p.data[i + 1] << 8) | p.data[i + 2];
const inBox = (b: Box, x: number, y: number) => x >= b.x && x < b.x + b.w && y >= b.y && y < b.y + b.h;

/** The most common colour among the pixels (x, y) of `p` that `take` accepts; null if none is. */
function mostCommon(p: Pixels, take: (x: number, y: number) => boolean, x0 = 0, y0 = 0, x1 = p.width, y1 = p.height): Rgb | null {
  const counts = new Map<number, number>();
  let best = -1;
  let bestCount = 0;
  for (let y = Math.max(0, y0); y < Math.min(p.height, y1); y++)
    for (let x = Math.max(0, x0); x < Math.min(p.width, x1); x++) {
      if (!take(x, y)) continue;
      const k = key(p, 4 * (y * p.width + x));
      const n = (counts.get(k) ?? 0) + 1;
      counts.set(k, n);
      if (n > bestCount) [best, bestCount] = [k, n];
    }
  return best < 0 ? null : [best >> 16, (best >> 8) & 255, best & 255];
}

export interface LabelReading {
  /** The text's colour as drawn, and the background around its box. */
  readonly text: Rgb;
  readonly around: Rgb;
  readonly ratio: number;
}

/** How many of a label's most contrasting pixels are passed over (a stray pixel of a line is not the text). */
const STRAY = 6;

/**
 * A label drawn in `p` inside `box`: its text colour (the pixels farthest from the background,
 * past the few most contrasting, which may be a stray pixel) against the background behind it:
 * the most common colour in its box and a ring `ring` px wide around it (the glyphs are the fewer
 * pixels; a plate under the label, a tint or a box's face is what they are read against). Null
 * when too little of it is in the image.
 */
export function labelContrast(p: Pixels, box: Box, ring = 2): LabelReading | null {
  const around = mostCommon(p, () => true, box.x - ring, box.y - ring, box.x + box.w + ring, box.y + box.h + ring);
  if (!around) return null;
  const ratios: { ratio: number; i: number }[] = [];
  for (let y = Math.max(0, box.y); y < Math.min(p.height, box.y + box.h); y++)
    for (let x = Math.max(0, box.x); x < Math.min(p.width, box.x + box.w); x++) {
      const i = 4 * (y * p.width + x);
      ratios.push({ ratio: contrast(at(p, i), around), i });
    }
  if (ratios.length <= STRAY) return null;
  ratios.sort((a, b) => b.ratio - a.ratio);
  const core = ratios[STRAY];
  return { text: at(p, core.i), around, ratio: core.ratio };
}

export interface Ink {
  readonly name: string;
  readonly color: Rgb;
}

export interface InkLevel {
  readonly name: string;
  /** The strength it is drawn at (1: the colour itself over the background) and its pixels there. */
  readonly alpha: number;
  readonly pixels: number;
  /** The mean colour of those pixels, and its contrast with the background. */
  readonly drawn: Rgb;
  readonly ratio: number;
}

export interface InkReading {
  readonly background: Rgb;
  /** Every strength each palette colour is drawn at, weakest first. */
  readonly levels: InkLevel[];
}

/** How far (RGB distance) a pixel may lie off the line from the background to a colour and still be of it. */
const OFF_LINE = 6;
/** A pixel this near (px) a pixel of its colour stronger by STRONGER is that stroke's antialiased edge. */
const EDGE = 2;
const STRONGER = 0.15;
/** A stroke (a line, an arrow's shaft) is at most this wide (px) across or down; wider is a surface (a box's face). */
const STROKE = 12;
/** A pixel at this contrast with the background or more is solid (less: the background, a faint tint). */
const SOLID = 1.25;
/** Strengths are counted in steps of this; an ink is a step with at least MIN_PIXELS pixels, more than its neighbours. */
const STEP = 0.02;
/** A peak holds at least this many times the pixels of the steps two and three away on either side. */
const SHARP = 2;
/** A neutral colour's strengths below this are not measured (see NEUTRAL). */
const NEUTRAL_ALPHA = 0.95;
const MIN_PIXELS = 40;
/** Weaker than this, a colour is a tint (a sector's fill, a shell), not a line to read. */
const MIN_ALPHA = 0.3;
/** A colour this close to grey is confused with the grid and shadows when faded: only its full strength is measured. */
const NEUTRAL = 0.2;

const saturation = ([r, g, b]: Rgb) => {
  const hi = Math.max(r, g, b);
  return hi ? (hi - Math.min(r, g, b)) / hi : 0;
};

/**
 * The palette `inks` as drawn in `p` (pixels in `skip` left out: labels, buttons): see the file's
 * head. A pixel next to (within EDGE px of) a stronger pixel of its colour is that stroke's
 * antialiased edge, not a weaker stroke: it is not counted.
 */
export function inkContrast(p: Pixels, inks: readonly Ink[], skip: readonly Box[]): InkReading {
  const { width, height } = p;
  const skipped = (x: number, y: number) => skip.some((b) => inBox(b, x, y));
  const background = mostCommon(p, (x, y) => !skipped(x, y)) ?? [0, 0, 0];
  const steps = Math.ceil(1.15 / STEP);
  const dirs = inks.map(({ color }) => color.map((v, k) => v - background[k]));
  const norms = dirs.map((d) => d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  // Each pixel's ink (-1: none) and strength.
  const inkOf = new Int8Array(width * height).fill(-1);
  const alphaOf = new Float32Array(width * height);
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) {
      if (skipped(x, y)) continue;
      const i = 4 * (y * width + x);
      const e0 = p.data[i] - background[0];
      const e1 = p.data[i + 1] - background[1];
      const e2 = p.data[i + 2] - background[2];
      if (Math.hypot(e0, e1, e2) < 8) continue;
      let bestOff = OFF_LINE;
      for (let k = 0; k < inks.length; k++) {
        if (norms[k] < 1) continue;
        const d = dirs[k];
        const alpha = (d[0] * e0 + d[1] * e1 + d[2] * e2) / norms[k];
        if (alpha < MIN_ALPHA - STEP || alpha >= steps * STEP) continue;
        const off = Math.hypot(e0 - alpha * d[0], e1 - alpha * d[1], e2 - alpha * d[2]);
        if (off < bestOff) {
          bestOff = off;
          inkOf[y * width + x] = k;
          alphaOf[y * width + x] = alpha;
        }
      }
    }
  // Each pixel's run across (hRun) and down (vRun) of solid pixels (anything but the background and
  // faint tints): a stroke is narrow one way or the other, a surface (a box, a face) is not.
  const solid = new Uint8Array(width * height);
  const bgLum = luminance(background);
  for (let j = 0; j < width * height; j++) {
    const l = 0.2126 * LINEAR[p.data[4 * j]] + 0.7152 * LINEAR[p.data[4 * j + 1]] + 0.0722 * LINEAR[p.data[4 * j + 2]];
    solid[j] = (Math.max(l, bgLum) + 0.05) / (Math.min(l, bgLum) + 0.05) >= SOLID ? 1 : 0;
  }
  const hRun = new Uint16Array(width * height);
  const vRun = new Uint16Array(width * height);
  const runs = (run: Uint16Array, n: number, len: number, index: (a: number, b: number) => number) => {
    for (let a = 0; a < n; a++)
      for (let b = 0; b < len;) {
        const k = solid[index(a, b)];
        let e = b + 1;
        while (e < len && solid[index(a, e)] === k) e++;
        for (let c = b; c < e; c++) run[index(a, c)] = e - b;
        b = e;
      }
  };
  runs(hRun, height, width, (y, x) => y * width + x);
  runs(vRun, width, height, (x, y) => y * width + x);
  const tally = inks.map(() => Array.from({ length: steps }, () => ({ n: 0, r: 0, g: 0, b: 0 })));
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) {
      const j = y * width + x;
      const k = inkOf[j];
      if (k < 0 || Math.min(hRun[j], vRun[j]) > STROKE) continue;
      const alpha = alphaOf[j];
      let edge = false;
      for (let v = Math.max(0, y - EDGE); v <= Math.min(height - 1, y + EDGE) && !edge; v++)
        for (let u = Math.max(0, x - EDGE); u <= Math.min(width - 1, x + EDGE); u++)
          if (inkOf[v * width + u] === k && alphaOf[v * width + u] >= alpha + STRONGER) {
            edge = true;
            break;
          }
      if (edge) continue;
      const t = tally[k][Math.floor(alpha / STEP)];
      t.n++;
      t.r += p.data[4 * j];
      t.g += p.data[4 * j + 1];
      t.b += p.data[4 * j + 2];
    }
  const levels: InkLevel[] = [];
  inks.forEach(({ name, color }, k) => {
    const bins = tally[k];
    const n = (s: number) => bins[s]?.n ?? 0;
    const neutral = saturation(color) < NEUTRAL;
    for (let s = Math.ceil(MIN_ALPHA / STEP); s < steps; s++) {
      // A peak (its step and the next, as a strength may fall between two), sharp: shading and
      // antialiasing spread over many strengths; a stroke of one opacity is at one.
      if (n(s) < n(s - 1) || n(s) <= n(s + 1) || n(s) + Math.max(n(s - 1), n(s + 1)) < MIN_PIXELS) continue;
      const peak = n(s) + Math.max(n(s - 1), n(s + 1));
      if (peak < SHARP * (n(s - 3) + n(s - 2) + n(s + 2) + n(s + 3))) continue;
      const alpha = (s + 0.5) * STEP;
      if (neutral && alpha < NEUTRAL_ALPHA) continue;
      const t = [s - 1, s, s + 1].map((i) => bins[i]).filter(Boolean);
      const count = t.reduce((a, b) => a + b.n, 0);
      const drawn: Rgb = [
        t.reduce((a, b) => a + b.r, 0) / count,
        t.reduce((a, b) => a + b.g, 0) / count,
        t.reduce((a, b) => a + b.b, 0) / count,
      ];
      levels.push({ name, alpha, pixels: count, drawn, ratio: contrast(drawn, background) });
    }
  });
  levels.sort((a, b) => a.alpha - b.alpha);
  return { background, levels };
}
