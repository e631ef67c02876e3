// Curves for positions (@slide splines: Cubic B-Spline, Bezier Spline, Hermit Spline),
// on Vec3 points. Whole-curve functions take t in [0, 1] (clamped) over equal-length segments; their
// derivatives are d/dt of that global parameter (for speed plots).
import type { Vec3 } from './types';

const ZERO: Vec3 = [0, 0, 0];

/** Which segment of `count` equal segments a global t in [0, 1] (clamped) falls into, and the local u in [0, 1]. */
export function segmentAt(count: number, t: number): { readonly index: number; readonly u: number } {
  if (count <= 0) return { index: 0, u: 0 };
  const x = Math.min(1, Math.max(0, t)) * count;
  const index = Math.min(count - 1, Math.floor(x));
  return { index, u: x - index };
}

function comb(a: Vec3, ka: number, b: Vec3, kb: number, c: Vec3, kc: number, d: Vec3, kd: number): Vec3 {
  return [
    a[0] * ka + b[0] * kb + c[0] * kc + d[0] * kd,
    a[1] * ka + b[1] * kb + c[1] * kc + d[1] * kd,
    a[2] * ka + b[2] * kb + c[2] * kc + d[2] * kd,
  ];
}

/** @slide splines, slerp-movers-init (lerp 힌트: B = C·t + A(1 − t)): the polyline through the points. 0 points → [0, 0, 0]. */
export function linear(points: readonly Vec3[], t: number): Vec3 {
  if (points.length === 0) return ZERO;
  if (points.length === 1) return points[0];
  const { index: i, u } = segmentAt(points.length - 1, t);
  const a = points[i],
    b = points[i + 1];
  return [a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u];
}

/** d/dt of linear: (n − 1)(p_{i+1} − p_i) on segment i (piecewise constant). */
export function linearDerivative(points: readonly Vec3[], t: number): Vec3 {
  if (points.length < 2) return ZERO;
  const n = points.length - 1;
  const { index: i } = segmentAt(n, t);
  const a = points[i],
    b = points[i + 1];
  return [(b[0] - a[0]) * n, (b[1] - a[1]) * n, (b[2] - a[2]) * n];
}

/**
 * @slide splines (Hermit Spline): cubic Hermite from p0 (tangent m0) to p1 (tangent m1), u in [0, 1]:
 * h00 p0 + h10 m0 + h01 p1 + h11 m1 with h00 = 2u³ − 3u² + 1, h10 = u³ − 2u² + u, h01 = −2u³ + 3u², h11 = u³ − u².
 */
export function hermite(p0: Vec3, m0: Vec3, p1: Vec3, m1: Vec3, u: number): Vec3 {
  const u2 = u * u,
    u3 = u2 * u;
  return comb(p0, 2 * u3 - 3 * u2 + 1, m0, u3 - 2 * u2 + u, p1, -2 * u3 + 3 * u2, m1, u3 - u2);
}

/** d/du of hermite: (6u² − 6u) p0 + (3u² − 4u + 1) m0 + (−6u² + 6u) p1 + (3u² − 2u) m1. */
export function hermiteTangent(p0: Vec3, m0: Vec3, p1: Vec3, m1: Vec3, u: number): Vec3 {
  const u2 = u * u;
  return comb(p0, 6 * u2 - 6 * u, m0, 3 * u2 - 4 * u + 1, p1, -6 * u2 + 6 * u, m1, 3 * u2 - 2 * u);
}

/** @slide splines (Bezier Spline): Bézier curve of any degree (points.length − 1) by de Casteljau, t in [0, 1]. 0 points → [0, 0, 0]. */
export function bezier(points: readonly Vec3[], t: number): Vec3 {
  const n = points.length;
  if (n === 0) return ZERO;
  const xs = new Float64Array(n),
    ys = new Float64Array(n),
    zs = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    xs[i] = points[i][0];
    ys[i] = points[i][1];
    zs[i] = points[i][2];
  }
  const s = 1 - t;
  for (let r = n - 1; r > 0; r--) {
    for (let i = 0; i < r; i++) {
      xs[i] = s * xs[i] + t * xs[i + 1];
      ys[i] = s * ys[i] + t * ys[i + 1];
      zs[i] = s * zs[i] + t * zs[i + 1];
    }
  }
  return [xs[0], ys[0], zs[0]];
}

/** d/dt of bezier: n · (Bézier of the differences p_{i+1} − p_i). Fewer than 2 points → [0, 0, 0]. */
export function bezierDerivative(points: readonly Vec3[], t: number): Vec3 {
  const n = points.length - 1;
  if (n < 1) return ZERO;
  const diff: Vec3[] = [];
  for (let i = 0; i < n; i++) {
    const a = points[i],
      b = points[i + 1];
    diff.push([(b[0] - a[0]) * n, (b[1] - a[1]) * n, (b[2] - a[2]) * n]);
  }
  return bezier(diff, t);
}

/**
 * @slide splines (Cubic B-Spline): one uniform cubic B-spline segment with control points p0..p3, u in [0, 1]:
 * (1/6)[(1 − u)³ p0 + (3u³ − 6u² + 4) p1 + (−3u³ + 3u² + 3u + 1) p2 + u³ p3]. Does not pass through the points.
 */
export function bsplineSegment(p0: Vec3, p1: Vec3, p2: Vec3, p3: Vec3, u: number): Vec3 {
  const u2 = u * u,
    u3 = u2 * u,
    s = 1 - u;
  return comb(p0, (s * s * s) / 6, p1, (3 * u3 - 6 * u2 + 4) / 6, p2, (-3 * u3 + 3 * u2 + 3 * u + 1) / 6, p3, u3 / 6);
}

/** d/du of bsplineSegment: (1/6)[−3(1 − u)² p0 + (9u² − 12u) p1 + (−9u² + 6u + 3) p2 + 3u² p3]. */
export function bsplineSegmentDerivative(p0: Vec3, p1: Vec3, p2: Vec3, p3: Vec3, u: number): Vec3 {
  const u2 = u * u,
    s = 1 - u;
  return comb(p0, (-3 * s * s) / 6, p1, (9 * u2 - 12 * u) / 6, p2, (-9 * u2 + 6 * u + 3) / 6, p3, (3 * u2) / 6);
}

/** Control points padded to at least 4 by repeating the end points (so 1–3 points still give a curve). */
function padded(points: readonly Vec3[]): readonly Vec3[] {
  if (points.length >= 4 || points.length === 0) return points;
  const p = points.slice();
  while (p.length < 4) {
    if (p.length % 2 === 0) p.push(p[p.length - 1]);
    else p.unshift(p[0]);
  }
  return p;
}

/**
 * @slide splines (Cubic B-Spline): the uniform cubic B-spline over all control points, t in [0, 1] across
 * its points.length − 3 segments (fewer than 4 points are padded by repeating the ends; 0 → [0, 0, 0]).
 */
export function bsplineUniform(points: readonly Vec3[], t: number): Vec3 {
  const p = padded(points);
  if (p.length === 0) return ZERO;
  const { index: i, u } = segmentAt(p.length - 3, t);
  return bsplineSegment(p[i], p[i + 1], p[i + 2], p[i + 3], u);
}

/** d/dt of bsplineUniform (the segment derivative times the number of segments). */
export function bsplineUniformDerivative(points: readonly Vec3[], t: number): Vec3 {
  const p = padded(points);
  if (p.length === 0) return ZERO;
  const n = p.length - 3;
  const { index: i, u } = segmentAt(n, t);
  const d = bsplineSegmentDerivative(p[i], p[i + 1], p[i + 2], p[i + 3], u);
  return [d[0] * n, d[1] * n, d[2] * n];
}

/** Catmull-Rom tangents m_i = tension·(p_{i+1} − p_{i−1}); the ends use one-sided differences 2·tension·(p1 − p0). */
function crTangent(points: readonly Vec3[], i: number, tension: number): Vec3 {
  const n = points.length;
  const a = points[Math.max(0, i - 1)],
    b = points[Math.min(n - 1, i + 1)];
  const k = i === 0 || i === n - 1 ? 2 * tension : tension;
  return [(b[0] - a[0]) * k, (b[1] - a[1]) * k, (b[2] - a[2]) * k];
}

/**
 * Catmull-Rom spline through all points (a Hermite spline with m_i = tension·(p_{i+1} − p_{i−1}),
 * tension 0.5 = classic uniform Catmull-Rom), t in [0, 1] across points.length − 1 segments.
 * 0 points → [0, 0, 0]; 1 point → that point.
 */
export function catmullRom(points: readonly Vec3[], t: number, tension = 0.5): Vec3 {
  if (points.length === 0) return ZERO;
  if (points.length === 1) return points[0];
  const { index: i, u } = segmentAt(points.length - 1, t);
  return hermite(points[i], crTangent(points, i, tension), points[i + 1], crTangent(points, i + 1, tension), u);
}

/** d/dt of catmullRom (Hermite tangent times the number of segments). */
export function catmullRomDerivative(points: readonly Vec3[], t: number, tension = 0.5): Vec3 {
  if (points.length < 2) return ZERO;
  const n = points.length - 1;
  const { index: i, u } = segmentAt(n, t);
  const d = hermiteTangent(points[i], crTangent(points, i, tension), points[i + 1], crTangent(points, i + 1, tension), u);
  return [d[0] * n, d[1] * n, d[2] * n];
}
