// Stroke shape: perfect-freehand turns a stroke's points into an outline polygon, written here as
// SVG path data (its README's quadratic-midpoint form). A pen with real pressure thins with it;
// mouse and finger strokes simulate pressure from speed, gently, so they stay readable from afar.
import { getStroke, type StrokeOptions } from 'perfect-freehand';
import type { InkTool, Stroke } from './model';
import { NO_PRESSURE } from './tools';

const SHAPES: Record<InkTool, StrokeOptions> = {
  pen: { thinning: 0.5, smoothing: 0.5, streamline: 0.45 },
  highlighter: { thinning: 0, smoothing: 0.6, streamline: 0.6, simulatePressure: false },
};

const cache = new WeakMap<Stroke, string>();

const mid = (a: number, b: number): string => ((a + b) / 2).toFixed(1);

/** SVG path data of a closed outline. */
function outlinePath(points: readonly number[][]): string {
  const n = points.length;
  if (n < 4) return '';
  const [a, b, c] = points;
  let d = `M${a[0].toFixed(1)},${a[1].toFixed(1)} Q${b[0].toFixed(1)},${b[1].toFixed(1)} ${mid(b[0], c[0])},${mid(b[1], c[1])} T`;
  for (let i = 2; i < n - 1; i++) d += `${mid(points[i][0], points[i + 1][0])},${mid(points[i][1], points[i + 1][1])} `;
  return `${d}Z`;
}

/** A dot of diameter `size` at (x, y), for a tap too short to have an outline. */
function dotPath(x: number, y: number, size: number): string {
  const r = (size / 2).toFixed(1);
  return `M${(x - size / 2).toFixed(1)},${y.toFixed(1)} a${r},${r} 0 1 0 ${size.toFixed(1)},0 a${r},${r} 0 1 0 ${(-size).toFixed(1)},0Z`;
}

/** True when any point carries a real pressure reading (a stylus). */
function hasPressure(pts: readonly number[]): boolean {
  for (let i = 2; i < pts.length; i += 3) if (pts[i] !== NO_PRESSURE) return true;
  return false;
}

/** The path data of `stroke`; `done` false for a stroke still being drawn (its end is not tapered). */
export function strokePath(stroke: Pick<Stroke, 'tool' | 'size' | 'pts'>, done: boolean): string {
  const { pts, size } = stroke;
  const points: number[][] = [];
  for (let i = 0; i + 2 < pts.length; i += 3) points.push([pts[i], pts[i + 1], pts[i + 2]]);
  const shape = SHAPES[stroke.tool];
  const real = hasPressure(pts);
  const outline = getStroke(points, {
    ...shape,
    size,
    simulatePressure: shape.simulatePressure ?? !real,
    thinning: real ? shape.thinning : Math.min(shape.thinning ?? 0, 0.3),
    last: done,
  });
  return outlinePath(outline) || dotPath(pts[0] ?? 0, pts[1] ?? 0, size);
}

/** The path data of a finished stroke, computed once per stroke. */
export function finishedPath(stroke: Stroke): string {
  let d = cache.get(stroke);
  if (d === undefined) {
    d = strokePath(stroke, true);
    cache.set(stroke, d);
  }
  return d;
}
