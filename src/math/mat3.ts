// 3×3 matrices: flat, row-major (m[r * 3 + c] = M_rc), acting on column vectors (v' = M v).
import type { Mat3, Vec3 } from './types';
import * as quat from './quat';
import { normalize } from './vec';

/** The identity matrix I. */
export function identity(): Mat3 {
  return [1, 0, 0, 0, 1, 0, 0, 0, 1];
}

/** @slide matrix-3d: the product a·b (apply b first, then a; 곱해지는 순서가 중요). */
export function mul(a: Mat3, b: Mat3): Mat3 {
  const out = new Array<number>(9);
  for (let r = 0; r < 3; r++)
    for (let c = 0; c < 3; c++) out[r * 3 + c] = a[r * 3] * b[c] + a[r * 3 + 1] * b[3 + c] + a[r * 3 + 2] * b[6 + c];
  return out;
}

/** @slide rotation-matrix-properties: the transpose Mᵀ, which is R⁻¹ for a rotation R. */
export function transpose(m: Mat3): Mat3 {
  return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
}

/** Determinant det M (1 for a rotation). */
export function det(m: Mat3): number {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
}

/** General inverse M⁻¹ by the adjugate. Degenerate: a singular matrix (det = 0) gives null. */
export function invert(m: Mat3): Mat3 | null {
  const a = m[0],
    b = m[1],
    c = m[2],
    d = m[3],
    e = m[4],
    f = m[5],
    g = m[6],
    h = m[7],
    i = m[8];
  const A = e * i - f * h,
    B = -(d * i - f * g),
    C = d * h - e * g;
  const D = a * A + b * B + c * C;
  if (D === 0 || !Number.isFinite(1 / D)) return null;
  const k = 1 / D;
  return [
    A * k,
    -(b * i - c * h) * k,
    (b * f - c * e) * k,
    B * k,
    (a * i - c * g) * k,
    -(a * f - c * d) * k,
    C * k,
    -(a * h - b * g) * k,
    (a * e - b * d) * k,
  ];
}

/** @slide matrix-3d: rotating a vector is 3D rotation matrix × vector, v' = M v. */
export function apply(m: Mat3, v: Vec3): Vec3 {
  return [m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2], m[6] * v[0] + m[7] * v[1] + m[8] * v[2]];
}

/** Elementary rotation R_x(θ) = [1, 0, 0; 0, cos, −sin; 0, sin, cos]. */
export function rotationX(theta: number): Mat3 {
  const c = Math.cos(theta),
    s = Math.sin(theta);
  return [1, 0, 0, 0, c, -s, 0, s, c];
}

/** Elementary rotation R_y(θ) = [cos, 0, sin; 0, 1, 0; −sin, 0, cos]. */
export function rotationY(theta: number): Mat3 {
  const c = Math.cos(theta),
    s = Math.sin(theta);
  return [c, 0, s, 0, 1, 0, -s, 0, c];
}

/** Elementary rotation R_z(θ) = [cos, −sin, 0; sin, cos, 0; 0, 0, 1] (the slides' 2D R in the xy-plane). */
export function rotationZ(theta: number): Mat3 {
  const c = Math.cos(theta),
    s = Math.sin(theta);
  return [c, -s, 0, s, c, 0, 0, 0, 1];
}

/**
 * @slide rodrigues as a matrix: R = cos θ I + (1 − cos θ) r̂ r̂ᵀ + sin θ [r̂]×,
 * so R p = cos θ p + (1 − cos θ)(p·r̂) r̂ + sin θ r̂ × p. A zero axis gives the identity.
 */
export function fromAxisAngle(axis: Vec3, angle: number): Mat3 {
  const [x, y, z] = normalize(axis);
  if (x === 0 && y === 0 && z === 0) return identity();
  const c = Math.cos(angle),
    s = Math.sin(angle),
    t = 1 - c;
  return [
    c + t * x * x,
    t * x * y - s * z,
    t * x * z + s * y,
    t * x * y + s * z,
    c + t * y * y,
    t * y * z - s * x,
    t * x * z - s * y,
    t * y * z + s * x,
    c + t * z * z,
  ];
}

/**
 * @slide rotation-matrix-properties (basis 벡터: unit 길이, 서로 끼리 내적은 0, R⁻¹ = Rᵀ): the orthonormality
 * error max |(MᵀM − I)_ij|. 0 for an exact rotation (or reflection).
 */
export function orthonormalityError(m: Mat3): number {
  const p = mul(transpose(m), m);
  let e = 0;
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) e = Math.max(e, Math.abs(p[r * 3 + c] - (r === c ? 1 : 0)));
  return e;
}

/** The orthonormality error in the Frobenius norm, ‖MᵀM − I‖_F (the converter reports it). 0 for a rotation or a reflection. */
export function orthonormalityNorm(m: Mat3): number {
  const p = mul(transpose(m), m);
  let s = 0;
  for (let r = 0; r < 3; r++)
    for (let c = 0; c < 3; c++) {
      const d = p[r * 3 + c] - (r === c ? 1 : 0);
      s += d * d;
    }
  return Math.sqrt(s);
}

/** True when M is a rotation within eps: MᵀM = I and det M = 1. */
export function isRotation(m: Mat3, eps = 1e-9): boolean {
  return orthonormalityError(m) <= eps && Math.abs(det(m) - 1) <= eps;
}

/** @slide matrix-lerp in 3D: naive entrywise lerp (1 − t)M0 + tM1 — not a rotation in general. */
export function lerp(a: Mat3, b: Mat3, t: number): Mat3 {
  const out = new Array<number>(9);
  for (let i = 0; i < 9; i++) out[i] = a[i] + (b[i] - a[i]) * t;
  return out;
}

/** @slide lerp-to-slerp in 3D: slerp (M1 M0⁻¹)^t M0 of rotations, via unit quaternions (shortest path). */
export function slerp(m0: Mat3, m1: Mat3, t: number): Mat3 {
  return quat.toMat3(quat.slerp(quat.fromMat3(m0), quat.fromMat3(m1), t));
}

/** Componentwise equality within eps. */
export function approxEqual(a: Mat3, b: Mat3, eps = 1e-9): boolean {
  for (let i = 0; i < 9; i++) if (!(Math.abs(a[i] - b[i]) <= eps)) return false;
  return true;
}

/** Reads 9 numbers stored column-major (OpenGL, cyclone's fillGLArray, three.js `elements`): a[c * 3 + r] = M_rc. */
export function fromColumnMajor(a: readonly number[]): Mat3 {
  return [a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]];
}

/** The 9 entries of M column-major (a[c * 3 + r] = M_rc), as OpenGL stores them. */
export function toColumnMajor(m: Mat3): number[] {
  return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
}

/** Frobenius norm ‖M‖_F = √(Σ M_ij²). */
export function frobenius(m: Mat3): number {
  let s = 0;
  for (let i = 0; i < 9; i++) s += m[i] * m[i];
  return Math.sqrt(s);
}

/**
 * The rotation nearest to M in the Frobenius norm: the orthogonal factor U of the polar
 * decomposition M = U H (H symmetric positive definite; U = V Wᵀ from the SVD M = V Σ Wᵀ),
 * by Higham's scaled Newton iteration X ← (γX + (γX)⁻ᵀ)/2. Defined when det M > 0; a
 * reflection (det M < 0), a singular or a non-finite M gives null (no rotation is offered).
 */
export function nearestRotation(m: Mat3): Mat3 | null {
  const d = det(m);
  const size = frobenius(m);
  // Singular within rounding (relative to the matrix's scale), a reflection, or NaN/Infinity.
  if (!(d > 1e-12 * size * size * size) || !Number.isFinite(size)) return null;
  let x: Mat3 = m;
  let scaled = true;
  let last = Infinity;
  for (let k = 0; k < 100; k++) {
    const inv = invert(x);
    if (inv === null) return null;
    const g = scaled ? Math.sqrt(frobenius(inv) / frobenius(x)) : 1;
    const next = new Array<number>(9);
    // (γX + (γX)⁻ᵀ)/2: inv[c * 3 + r] is the (r, c) entry of X⁻ᵀ
    for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) next[r * 3 + c] = 0.5 * (g * x[r * 3 + c] + inv[c * 3 + r] / g);
    let step = 0;
    for (let i = 0; i < 9; i++) step = Math.max(step, Math.abs(next[i] - x[i]));
    x = next;
    // Near U plain Newton converges quadratically; it stops once the step no longer shrinks (rounding).
    if (!scaled && (step <= 1e-16 || step >= last)) break;
    if (step < 1e-2) scaled = false;
    last = step;
  }
  return x;
}
