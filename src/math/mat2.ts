// 2×2 matrices: flat, row-major (m[r * 2 + c] = M_rc), acting on column vectors (v' = M v).
import { direction } from './angle2d';
import type { Mat2, Vec2 } from './types';

/** The identity matrix I. */
export function identity(): Mat2 {
  return [1, 0, 0, 1];
}

/** @slide matrix-2d: R = [cos θ, −sin θ; sin θ, cos θ] (the columns are the turned axes). */
export function rotation(theta: number): Mat2 {
  const c = Math.cos(theta),
    s = Math.sin(theta);
  return [c, -s, s, c];
}

/** @slide matrix-concat: the product a·b (apply b first, then a); R_φ R_θ = R_(φ+θ). */
export function mul(a: Mat2, b: Mat2): Mat2 {
  return [a[0] * b[0] + a[1] * b[2], a[0] * b[1] + a[1] * b[3], a[2] * b[0] + a[3] * b[2], a[2] * b[1] + a[3] * b[3]];
}

/** @slide rotation-matrix-properties (R⁻¹ = Rᵀ): the transpose. */
export function transpose(m: Mat2): Mat2 {
  return [m[0], m[2], m[1], m[3]];
}

/** Determinant M00 M11 − M01 M10 (1 for a rotation). */
export function det(m: Mat2): number {
  return m[0] * m[3] - m[1] * m[2];
}

/** General inverse. Degenerate: a singular matrix (det = 0) gives null. */
export function inverse(m: Mat2): Mat2 | null {
  const d = m[0] * m[3] - m[1] * m[2];
  if (d === 0 || !Number.isFinite(1 / d)) return null;
  return [m[3] / d, -m[1] / d, -m[2] / d, m[0] / d];
}

/** @slide rotation-2d: v' = M v, i.e. (x cos θ − y sin θ, x sin θ + y cos θ) for M = R(θ). */
export function apply(m: Mat2, v: Vec2): Vec2 {
  return [m[0] * v[0] + m[1] * v[1], m[2] * v[0] + m[3] * v[1]];
}

/**
 * @slide matrix-lerp: naive entrywise lerp (1 − t)M0 + tM1. Not a rotation:
 * 0.5·I + 0.5·R90 = [0.5, −0.5; 0.5, 0.5] (basis vectors of length √0.5).
 */
export function lerp(a: Mat2, b: Mat2, t: number): Mat2 {
  return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t, a[3] + (b[3] - a[3]) * t];
}

/**
 * @slide slerp-three-steps (SLERP process), corrected step 2: θ = atan2(M10, M00)
 * for M = [cos θ, −sin θ; sin θ, cos θ]. In (−π, π]: opposite frames (M10 a rounding residue,
 * printed 0.000) give +π, as atan2(0, −1) does (angle2d.direction), so pow and slerp turn that way.
 */
export function angle(m: Mat2): number {
  return direction(m[2], m[0]);
}

/** Step 2 of @slide slerp-three-steps exactly as printed: atan2(M01, M00) — gives −θ (erratum demo only). Same residue rule. */
export function anglePrinted(m: Mat2): number {
  return direction(m[1], m[0]);
}

/** @slide lerp-to-slerp: (M_θ)^t = M_tθ for a rotation M_θ (θ = angle(m) in (−π, π]). */
export function pow(m: Mat2, t: number): Mat2 {
  return rotation(t * angle(m));
}

/**
 * @slide column-vectors (row-vector form): [x y]·M, e.g. [x y]·[cos θ, sin θ; −sin θ, cos θ]
 * = [x cos θ − y sin θ, x sin θ + y cos θ]. The row-vector M is the transpose of the column-vector R.
 */
export function applyRow(v: Vec2, m: Mat2): Vec2 {
  return [v[0] * m[0] + v[1] * m[2], v[0] * m[1] + v[1] * m[3]];
}

/**
 * @slide lerp-to-slerp, slerp-three-steps: slerp = (M1 M0⁻¹)^t M0, with (M_θ)^t = M_tθ.
 * 1. M = M1 M0⁻¹ (M0⁻¹ = M0ᵀ for a rotation), 2. θ = atan2(M10, M00) in (−π, π] (the shorter way),
 * 3. M_tθ M0. Inputs should be rotations.
 */
export function slerp(m0: Mat2, m1: Mat2, t: number): Mat2 {
  return mul(pow(mul(m1, transpose(m0)), t), m0);
}

/** Componentwise equality within eps. */
export function approxEqual(a: Mat2, b: Mat2, eps = 1e-9): boolean {
  return Math.abs(a[0] - b[0]) <= eps && Math.abs(a[1] - b[1]) <= eps && Math.abs(a[2] - b[2]) <= eps && Math.abs(a[3] - b[3]) <= eps;
}
