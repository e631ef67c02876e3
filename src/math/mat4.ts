// 4×4 homogeneous matrices: flat, row-major (m[r * 4 + c] = M_rc), acting on column vectors.
// Points are (x, y, z, 1), directions (x, y, z, 0) (@slide cyclone-why-4x4).
import type { Mat3, Mat4, Quat, Vec3 } from './types';
import * as quat from './quat';

/** The identity matrix I. */
export function identity(): Mat4 {
  return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
}

/** @slide translation-rotation: M = [1, 0, 0, t; 0, 1, 0, u; 0, 0, 1, v; 0, 0, 0, 1]. */
export function translation(t: Vec3): Mat4 {
  return [1, 0, 0, t[0], 0, 1, 0, t[1], 0, 0, 1, t[2], 0, 0, 0, 1];
}

/** The homogeneous matrix [R, t; 0, 1] from a 3×3 block and an optional translation. */
export function fromMat3(m: Mat3, t: Vec3 = [0, 0, 0]): Mat4 {
  return [m[0], m[1], m[2], t[0], m[3], m[4], m[5], t[1], m[6], m[7], m[8], t[2], 0, 0, 0, 1];
}

/** @slide translation-rotation (회전 행렬): R_q as 4×4 (no translation). */
export function fromQuat(q: Quat): Mat4 {
  return quat.toMat4(q);
}

/**
 * @slide mover-set-orientation: what cyclone's Matrix4::setOrientationAndPos is meant to
 * build — [R(q), p; 0, 1], i.e. rotate by q, then translate by p. (Compare cycloneSetOrientationAndPos.)
 */
export function fromOrientationAndPos(q: Quat, p: Vec3): Mat4 {
  const r = quat.toMat3(q);
  return [r[0], r[1], r[2], p[0], r[3], r[4], r[5], p[1], r[6], r[7], r[8], p[2], 0, 0, 0, 1];
}

/**
 * The erratum of @slide mover-set-orientation: reproduces cyclone's Matrix4::setOrientationAndPos exactly as written
 * (data[1] = 2ij + 2kr, …), whose 3×3 block is R(q)ᵀ = R(q⁻¹) — the inverse rotation — while
 * cyclone's own body.cpp (_calculateTransformMatrix) writes R(q). Unit q assumed (no 2/|q|² factor,
 * as in cyclone). For the erratum demo only; use fromOrientationAndPos.
 */
export function cycloneSetOrientationAndPos(q: Quat, p: Vec3): Mat4 {
  const r = q.w,
    i = q.x,
    j = q.y,
    k = q.z;
  return [
    1 - (2 * j * j + 2 * k * k),
    2 * i * j + 2 * k * r,
    2 * i * k - 2 * j * r,
    p[0],
    2 * i * j - 2 * k * r,
    1 - (2 * i * i + 2 * k * k),
    2 * j * k + 2 * i * r,
    p[1],
    2 * i * k + 2 * j * r,
    2 * j * k - 2 * i * r,
    1 - (2 * i * i + 2 * j * j),
    p[2],
    0,
    0,
    0,
    1,
  ];
}

/** @slide rotate-about-point-code: the product a·b (b first, then a), e.g. m2 * m. */
export function mul(a: Mat4, b: Mat4): Mat4 {
  const out = new Array<number>(16);
  for (let r = 0; r < 4; r++) {
    const a0 = a[r * 4],
      a1 = a[r * 4 + 1],
      a2 = a[r * 4 + 2],
      a3 = a[r * 4 + 3];
    out[r * 4] = a0 * b[0] + a1 * b[4] + a2 * b[8] + a3 * b[12];
    out[r * 4 + 1] = a0 * b[1] + a1 * b[5] + a2 * b[9] + a3 * b[13];
    out[r * 4 + 2] = a0 * b[2] + a1 * b[6] + a2 * b[10] + a3 * b[14];
    out[r * 4 + 3] = a0 * b[3] + a1 * b[7] + a2 * b[11] + a3 * b[15];
  }
  return out;
}

/**
 * @slide rotate-about-point, rotate-about-point-code: rotation by q about a pivot point P, T(P)·R(q)·T(−P)
 * (the pivot stays put). The slide's m2 * m = R·T(1.5, 0, 1.5) instead moves the pivot to the origin first.
 */
export function rotationAboutPoint(q: Quat, pivot: Vec3): Mat4 {
  const r = quat.toMat3(q);
  const [px, py, pz] = pivot;
  // T(P) R T(−P) = [R, P − R P; 0, 1]
  return [
    r[0],
    r[1],
    r[2],
    px - (r[0] * px + r[1] * py + r[2] * pz),
    r[3],
    r[4],
    r[5],
    py - (r[3] * px + r[4] * py + r[5] * pz),
    r[6],
    r[7],
    r[8],
    pz - (r[6] * px + r[7] * py + r[8] * pz),
    0,
    0,
    0,
    1,
  ];
}

/** The transpose Mᵀ. */
export function transpose(m: Mat4): Mat4 {
  return [m[0], m[4], m[8], m[12], m[1], m[5], m[9], m[13], m[2], m[6], m[10], m[14], m[3], m[7], m[11], m[15]];
}

/** The 2×2 minors of M's top two rows (b00…b05) and bottom two rows (b06…b11), as det and invert use them. */
function minors(m: Mat4): number[] {
  const [a00, a01, a02, a03, a10, a11, a12, a13, a20, a21, a22, a23, a30, a31, a32, a33] = m;
  return [
    a00 * a11 - a01 * a10,
    a00 * a12 - a02 * a10,
    a00 * a13 - a03 * a10,
    a01 * a12 - a02 * a11,
    a01 * a13 - a03 * a11,
    a02 * a13 - a03 * a12,
    a20 * a31 - a21 * a30,
    a20 * a32 - a22 * a30,
    a20 * a33 - a23 * a30,
    a21 * a32 - a22 * a31,
    a21 * a33 - a23 * a31,
    a22 * a33 - a23 * a32,
  ];
}

/** The determinant from the minors (Laplace expansion by the top two rows). */
const detOf = (b: readonly number[]): number => b[0] * b[11] - b[1] * b[10] + b[2] * b[9] + b[3] * b[8] - b[4] * b[7] + b[5] * b[6];

/** Determinant of M. */
export function det(m: Mat4): number {
  return detOf(minors(m));
}

/**
 * General inverse M⁻¹ (cofactors). Degenerate: a singular matrix (det = 0, or 1/det not finite)
 * gives null — callers decide what to show (there is no meaningful inverse).
 */
export function invert(m: Mat4): Mat4 | null {
  const [a00, a01, a02, a03, a10, a11, a12, a13, a20, a21, a22, a23, a30, a31, a32, a33] = m;
  const b = minors(m);
  const [b00, b01, b02, b03, b04, b05, b06, b07, b08, b09, b10, b11] = b;
  const d = detOf(b);
  if (d === 0) return null;
  const k = 1 / d;
  if (!Number.isFinite(k)) return null;
  return [
    (a11 * b11 - a12 * b10 + a13 * b09) * k,
    (a02 * b10 - a01 * b11 - a03 * b09) * k,
    (a31 * b05 - a32 * b04 + a33 * b03) * k,
    (a22 * b04 - a21 * b05 - a23 * b03) * k,
    (a12 * b08 - a10 * b11 - a13 * b07) * k,
    (a00 * b11 - a02 * b08 + a03 * b07) * k,
    (a32 * b02 - a30 * b05 - a33 * b01) * k,
    (a20 * b05 - a22 * b02 + a23 * b01) * k,
    (a10 * b10 - a11 * b08 + a13 * b06) * k,
    (a01 * b08 - a00 * b10 - a03 * b06) * k,
    (a30 * b04 - a31 * b02 + a33 * b00) * k,
    (a21 * b02 - a20 * b04 - a23 * b00) * k,
    (a11 * b07 - a10 * b09 - a12 * b06) * k,
    (a00 * b09 - a01 * b07 + a02 * b06) * k,
    (a31 * b01 - a30 * b03 - a32 * b00) * k,
    (a20 * b03 - a21 * b01 + a22 * b00) * k,
  ];
}

/**
 * @slide cyclone-why-4x4: a point (x, y, z, 1) → M·(x, y, z, 1), divided by the
 * resulting w when it is neither 1 nor 0 (w = 1 for every affine M; w = 0 returns x, y, z as is).
 */
export function transformPoint(m: Mat4, p: Vec3): Vec3 {
  const x = p[0],
    y = p[1],
    z = p[2];
  const rx = m[0] * x + m[1] * y + m[2] * z + m[3];
  const ry = m[4] * x + m[5] * y + m[6] * z + m[7];
  const rz = m[8] * x + m[9] * y + m[10] * z + m[11];
  const w = m[12] * x + m[13] * y + m[14] * z + m[15];
  if (w === 1 || w === 0) return [rx, ry, rz];
  return [rx / w, ry / w, rz / w];
}

/** @slide cyclone-why-4x4: a direction (x, y, z, 0) → M·(x, y, z, 0): rotated, never translated. */
export function transformDirection(m: Mat4, v: Vec3): Vec3 {
  const x = v[0],
    y = v[1],
    z = v[2];
  return [m[0] * x + m[1] * y + m[2] * z, m[4] * x + m[5] * y + m[6] * z, m[8] * x + m[9] * y + m[10] * z];
}

/** The translation column (M03, M13, M23). */
export function getTranslation(m: Mat4): Vec3 {
  return [m[3], m[7], m[11]];
}

/** The upper-left 3×3 block. */
export function getMat3(m: Mat4): Mat3 {
  return [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
}

/**
 * Column-major copy (what cyclone's fillGLArray / glGetTransform hands to glMultMatrixf, and the
 * layout of three.js Matrix4.elements / Matrix4.fromArray).
 */
export function toColumnMajor(m: Mat4): number[] {
  return [m[0], m[4], m[8], m[12], m[1], m[5], m[9], m[13], m[2], m[6], m[10], m[14], m[3], m[7], m[11], m[15]];
}

/** Inverse of toColumnMajor: reads a column-major array of 16 into the row-major Mat4. */
export function fromColumnMajor(a: readonly number[]): Mat4 {
  return [a[0], a[4], a[8], a[12], a[1], a[5], a[9], a[13], a[2], a[6], a[10], a[14], a[3], a[7], a[11], a[15]];
}

/** Componentwise equality within eps. */
export function approxEqual(a: Mat4, b: Mat4, eps = 1e-9): boolean {
  for (let i = 0; i < 16; i++) if (!(Math.abs(a[i] - b[i]) <= eps)) return false;
  return true;
}
