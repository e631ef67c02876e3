// Stereographic projection from −1 (@slide quat-hypersphere, quat-double-cover, quat-short-path, belt-trick): the unit
// circle onto a line, the unit sphere S² onto a plane and the unit quaternions S³ into 3D space.
// A point is projected along the ray from −1 onto the plane through 0 orthogonal to the real axis:
// the real part is the first coordinate (Complex re, S² point [w, x, y], Quat w), so 1 goes to the
// origin, the pure imaginary units (w = 0) to the unit circle / sphere, and −1 to infinity (null).
// The inputs are taken as unit points (normalise first); the lifts always return unit points.
import type { Complex, Quat, Vec2, Vec3 } from './types';

/**
 * 1 + w for a unit point whose imaginary part has squared length v2, without cancellation near −1
 * (1 + w = v2 / (1 − w) for w < 0); 0 when w ≤ −1: −1 itself within rounding (w = −1 in doubles puts the
 * point within 1.5e−8 of −1, its projection beyond 1e8; a lift of |p| > 1e8 rounds to w = −1 likewise).
 */
function onePlus(w: number, v2: number): number {
  if (w <= -1) return 0;
  return w >= 0 ? 1 + w : v2 / (1 - w);
}

/** The unit circle onto the imaginary axis: e^{iφ} = re + im·i ↦ im / (1 + re) = tan(φ/2); −1 ↦ null (infinity). */
export function projectCircle(z: Complex): number | null {
  const d = onePlus(z.re, z.im * z.im);
  return d > 0 ? z.im / d : null;
}

/** Inverse of projectCircle: t ↦ ((1 − t²) + 2t·i) / (1 + t²) on the unit circle; a non-finite t gives −1. */
export function liftCircle(t: number): Complex {
  if (!Number.isFinite(t)) return { re: -1, im: 0 };
  const t2 = t * t;
  if (t2 > 1e300) return { re: -1, im: 2 / t };
  return { re: (1 - t2) / (1 + t2), im: (2 * t) / (1 + t2) };
}

/** The unit sphere S² (points [w, x, y], w the real axis) onto the plane w = 0: [w, x, y] ↦ (x, y) / (1 + w); −1 ↦ null. */
export function projectS2(p: Vec3): Vec2 | null {
  const d = onePlus(p[0], p[1] * p[1] + p[2] * p[2]);
  return d > 0 ? [p[1] / d, p[2] / d] : null;
}

/** Inverse of projectS2: (a, b) ↦ [1 − r², 2a, 2b] / (1 + r²), r² = a² + b²; non-finite input gives −1 = [−1, 0, 0]. */
export function liftS2(p: Vec2): Vec3 {
  if (!Number.isFinite(p[0]) || !Number.isFinite(p[1])) return [-1, 0, 0];
  const m = Math.max(Math.abs(p[0]), Math.abs(p[1]));
  if (m > 1e150) {
    // r² would overflow: 2p / (1 + r²) ≈ 2p / r², scaled by m first
    const a = p[0] / m,
      b = p[1] / m;
    const s = 2 / ((a * a + b * b) * m);
    return [-1, a * s, b * s];
  }
  const r2 = p[0] * p[0] + p[1] * p[1];
  return [(1 - r2) / (1 + r2), (2 * p[0]) / (1 + r2), (2 * p[1]) / (1 + r2)];
}

/**
 * @slide quat-hypersphere: a unit quaternion q = (w, x, y, z) ↦ (x, y, z) / (1 + w) in 3D space;
 * −1 (w ≤ −1) ↦ null, the point at infinity. On the great circle (cos θ/2, sin θ/2·r̂) this is tan(θ/4)·r̂.
 */
export function projectS3(q: Quat): Vec3 | null {
  const d = onePlus(q.w, q.x * q.x + q.y * q.y + q.z * q.z);
  return d > 0 ? [q.x / d, q.y / d, q.z / d] : null;
}

/** Inverse of projectS3: p ↦ ((1 − |p|²), 2p) / (1 + |p|²), a unit quaternion; non-finite input gives −1. */
export function liftS3(p: Vec3): Quat {
  if (!p.every(Number.isFinite)) return { w: -1, x: 0, y: 0, z: 0 };
  const m = Math.max(Math.abs(p[0]), Math.abs(p[1]), Math.abs(p[2]));
  if (m > 1e150) {
    // |p|² would overflow: 2p / (1 + |p|²) ≈ 2p / |p|², scaled by m first
    const a = p[0] / m,
      b = p[1] / m,
      c = p[2] / m;
    const s = 2 / ((a * a + b * b + c * c) * m);
    return { w: -1, x: a * s, y: b * s, z: c * s };
  }
  const r2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
  return { w: (1 - r2) / (1 + r2), x: (2 * p[0]) / (1 + r2), y: (2 * p[1]) / (1 + r2), z: (2 * p[2]) / (1 + r2) };
}
