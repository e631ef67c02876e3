// Euler angles (@slide euler-angles, euler-vs-fixed, gimbal-lock).
// kind 'euler' = intrinsic (moving axes): R = R_o0(a0)·R_o1(a1)·R_o2(a2);
// kind 'fixed' = extrinsic (fixed axes):  R = R_o2(a2)·R_o1(a1)·R_o0(a0); angles[i] turns about order[i].
import type { EulerKind, EulerOrder, Mat3, Quat, Vec3 } from './types';
import * as quat from './quat';

/** All 12 orders: 6 Tait-Bryan (three different axes), then 6 proper Euler (first axis repeated). */
export const ORDERS: readonly EulerOrder[] = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];

/** Both kinds. */
export const KINDS: readonly EulerKind[] = ['euler', 'fixed'];

const AXIS = { X: 0, Y: 1, Z: 2 } as const;

/** Axis indices (0 = x, 1 = y, 2 = z) of an order, e.g. 'ZYX' → [2, 1, 0]. */
export function axes(order: EulerOrder): readonly [number, number, number] {
  return [AXIS[order[0] as 'X'], AXIS[order[1] as 'X'], AXIS[order[2] as 'X']];
}

/** True for the proper Euler orders (XYX, XZX, YXY, YZY, ZXZ, ZYZ). */
export function isProper(order: EulerOrder): boolean {
  return order[0] === order[2];
}

/** The order read backwards, e.g. 'XYZ' → 'ZYX' (proper orders are their own reverse). */
export function reverseOrder(order: EulerOrder): EulerOrder {
  return (order[2] + order[1] + order[0]) as EulerOrder;
}

/**
 * @slide euler-fixed-conversion (x-y-z Euler == z-y-x Fixed): the same rotation
 * written in the other kind — reversed order, reversed angles. E.g. euler XYZ (a, b, c) = fixed ZYX (c, b, a).
 */
export function convertKind(angles: Vec3, order: EulerOrder, kind: EulerKind): { angles: Vec3; order: EulerOrder; kind: EulerKind } {
  return { angles: [angles[2], angles[1], angles[0]], order: reverseOrder(order), kind: kind === 'euler' ? 'fixed' : 'euler' };
}

/** Left-multiplies the row-major 3×3 `m` (in place) by the elementary rotation R_axis(θ). */
function leftRotate(m: number[], axis: number, theta: number): void {
  const c = Math.cos(theta),
    s = Math.sin(theta);
  // R_axis mixes rows u and w (cyclic successors of axis): row_u' = c·row_u − s·row_w, row_w' = s·row_u + c·row_w.
  const u = axis === 0 ? 3 : axis === 1 ? 6 : 0;
  const w = axis === 0 ? 6 : axis === 1 ? 0 : 3;
  const u0 = m[u],
    u1 = m[u + 1],
    u2 = m[u + 2],
    w0 = m[w],
    w1 = m[w + 1],
    w2 = m[w + 2];
  m[u] = c * u0 - s * w0;
  m[u + 1] = c * u1 - s * w1;
  m[u + 2] = c * u2 - s * w2;
  m[w] = s * u0 + c * w0;
  m[w + 1] = s * u1 + c * w1;
  m[w + 2] = s * u2 + c * w2;
}

/**
 * @slide euler-angles, euler-problems (Euler에서 행렬로 변환): the rotation matrix of
 * Euler/fixed angles (radians). 'euler': R = R_o0(a0) R_o1(a1) R_o2(a2); 'fixed': R_o2(a2) R_o1(a1) R_o0(a0).
 */
export function toMat3(angles: Vec3, order: EulerOrder, kind: EulerKind): Mat3 {
  const i = AXIS[order[0] as 'X'],
    j = AXIS[order[1] as 'X'],
    k = AXIS[order[2] as 'X'];
  // Start from the rightmost factor, then left-multiply the other two.
  if (kind === 'euler') {
    const m = elementary(k, angles[2]);
    leftRotate(m, j, angles[1]);
    leftRotate(m, i, angles[0]);
    return m;
  }
  const m = elementary(i, angles[0]);
  leftRotate(m, j, angles[1]);
  leftRotate(m, k, angles[2]);
  return m;
}

/** R_axis(θ) as a fresh row-major array (0 = x, 1 = y, 2 = z). */
function elementary(axis: number, theta: number): number[] {
  const c = Math.cos(theta),
    s = Math.sin(theta);
  if (axis === 0) return [1, 0, 0, 0, c, -s, 0, s, c];
  if (axis === 1) return [c, 0, s, 0, 1, 0, -s, 0, c];
  return [c, -s, 0, s, c, 0, 0, 0, 1];
}

function axisQuat(axis: number, theta: number): Quat {
  const h = 0.5 * theta,
    c = Math.cos(h),
    s = Math.sin(h);
  return axis === 0 ? { w: c, x: s, y: 0, z: 0 } : axis === 1 ? { w: c, x: 0, y: s, z: 0 } : { w: c, x: 0, y: 0, z: s };
}

/** The unit quaternion of Euler/fixed angles: q_o0 ⊗ q_o1 ⊗ q_o2 ('euler') or q_o2 ⊗ q_o1 ⊗ q_o0 ('fixed'). */
export function toQuat(angles: Vec3, order: EulerOrder, kind: EulerKind): Quat {
  const [i, j, k] = axes(order);
  const q0 = axisQuat(i, angles[0]),
    q1 = axisQuat(j, angles[1]),
    q2 = axisQuat(k, angles[2]);
  return kind === 'euler' ? quat.mul(quat.mul(q0, q1), q2) : quat.mul(quat.mul(q2, q1), q0);
}

/**
 * Below this |cos a1| (Tait-Bryan) or |sin a1| (proper), measured from the matrix, the first angle
 * is pure rounding noise: fromMat3 then sets a0 = 0 and puts the whole turn into a2.
 */
export const LOCK_EPS = 1e-14;

/** Intrinsic angles for R = R_x(a) R_y(b) R_z(c) from the entries m(r, c). b in [−π/2, π/2]. */
function xyz(m: (r: number, c: number) => number): [number, number, number, boolean] {
  const m12 = m(1, 2),
    m22 = m(2, 2);
  const cb = Math.hypot(m(0, 0), m(0, 1));
  const b = Math.atan2(m(0, 2), cb);
  const locked = Math.hypot(m12, m22) < LOCK_EPS;
  const a = locked ? 0 : Math.atan2(-m12, m22);
  // With a known, R_x(−a) R = R_y(b) R_z(c), whose middle row is (sin c, cos c, 0): exact also at lock.
  const ca = Math.cos(a),
    sa = Math.sin(a);
  const c = Math.atan2(ca * m(1, 0) + sa * m(2, 0), ca * m(1, 1) + sa * m(2, 1));
  return [a, b, c, locked];
}

/** Intrinsic angles for R = R_x(a) R_y(b) R_x(c) from the entries m(r, c). b in [0, π]. */
function xyx(m: (r: number, c: number) => number): [number, number, number, boolean] {
  const m10 = m(1, 0),
    m20 = m(2, 0);
  const sb = Math.hypot(m(0, 1), m(0, 2));
  const b = Math.atan2(sb, m(0, 0));
  const locked = Math.hypot(m10, m20) < LOCK_EPS;
  const a = locked ? 0 : Math.atan2(m10, -m20);
  // R_x(−a) R = R_y(b) R_x(c), whose middle row is (0, cos c, −sin c).
  const ca = Math.cos(a),
    sa = Math.sin(a);
  const c = Math.atan2(-(ca * m(1, 2) + sa * m(2, 2)), ca * m(1, 1) + sa * m(2, 1));
  return [a, b, c, locked];
}

/**
 * @slide euler-problems (결과 행렬로부터 Euler angle로 다시 변환): angles that reproduce the
 * rotation matrix m (to rounding), also at and near gimbal lock. Ranges: a0, a2 in (−π, π];
 * a1 in [−π/2, π/2] (Tait-Bryan) or [0, π] (proper). At lock (a1 = ±π/2, resp. 0 or π) only
 * a0 ± a2 is defined; then a0 = 0 (for 'euler'; a2 = 0 for 'fixed') and the other carries the turn.
 * Method: conjugate by the axis permutation P (order → x, y, z; det P = ε = ±1) so that
 * P R Pᵀ = R_x(εa0) R_y(εa1) R_z(εa2) (or R_x R_y R_x), solve that case, multiply by ε.
 */
export function fromMat3(m: Mat3, order: EulerOrder, kind: EulerKind): Vec3 {
  const ord = kind === 'euler' ? order : reverseOrder(order);
  const i = AXIS[ord[0] as 'X'],
    j = AXIS[ord[1] as 'X'];
  const k = 3 - i - j; // the axis not in {i, j}
  const odd = (j - i + 3) % 3 !== 1; // parity of (i, j, k): det P = −1
  const rows = [i * 3, j * 3, k * 3],
    cols = [i, j, k];
  const entry = (r: number, c: number) => m[rows[r] + cols[c]];
  let r: [number, number, number];
  if (ord[0] !== ord[2]) {
    const [a, b, c] = xyz(entry);
    r = odd ? [-a, -b, -c] : [a, b, c];
  } else {
    const [a, b, c, locked] = xyx(entry);
    if (!odd) r = [a, b, c];
    // ε = −1 would give a1 = −b in [−π, 0]; R_i(a)R_j(b)R_i(c) = R_i(a + π)R_j(−b)R_i(c + π) gives a1 = b.
    else r = locked ? [0, b, wrapPi(-c)] : [wrapPi(-a - Math.PI), b, wrapPi(-c - Math.PI)];
  }
  // (−π → π for the stated ranges, −0 → 0)
  for (let n = 0; n < 3; n++) r[n] = r[n] === -Math.PI && n !== 1 ? Math.PI : r[n] + 0;
  return kind === 'euler' ? r : [r[2], r[1], r[0]];
}

function wrapPi(x: number): number {
  let y = x % (2 * Math.PI);
  if (y <= -Math.PI) y += 2 * Math.PI;
  else if (y > Math.PI) y -= 2 * Math.PI;
  return y;
}

/** Angles of a unit quaternion: fromMat3(quat.toMat3(q), order, kind). */
export function fromQuat(q: Quat, order: EulerOrder, kind: EulerKind): Vec3 {
  return fromMat3(quat.toMat3(q), order, kind);
}

/**
 * @slide gimbal-lock: distance of the middle angle from its singularity, |cos a1| for Tait-Bryan
 * orders (lock at a1 = ±90°), |sin a1| for proper orders (lock at a1 = 0° or 180°). 0 = locked:
 * the first and last axes are aligned and one degree of freedom is lost. Same for both kinds.
 */
export function lockDistance(angles: Vec3, order: EulerOrder): number {
  return isProper(order) ? Math.abs(Math.sin(angles[1])) : Math.abs(Math.cos(angles[1]));
}

/** @slide gimbal-lock: true when lockDistance(angles, order) ≤ tol. */
export function isNearGimbalLock(angles: Vec3, order: EulerOrder, tol = 1e-6): boolean {
  return lockDistance(angles, order) <= tol;
}

/** The middle-angle values (radians) at which an order locks: ±π/2 (Tait-Bryan) or 0, π (proper). */
export function lockAngles(order: EulerOrder): readonly number[] {
  return isProper(order) ? [0, Math.PI] : [-Math.PI / 2, Math.PI / 2];
}

/** Which combination of the outer angles a rotation at gimbal lock fixes: a0 + sign·a2 = value (radians, in (−π, π]). */
export interface LockCombination {
  /** +1: only the sum a0 + a2 is defined; −1: only the difference a0 − a2. */
  readonly sign: 1 | -1;
  readonly value: number;
}

/**
 * @slide gimbal-lock (두 개의 축이 align): at the lock the first and the last rotation turn about
 * one line, so R depends on a0 + s·a2 alone. 'euler': R_o0(a0) R_o1(a1) R_o2(a2) =
 * R_o0(a0 + s a2) R_o1(a1) with s = e_o0 · R_o1(a1) e_o2; 'fixed': R_o2(a2 + s a0) R_o1(a1) with
 * s = e_o2 · R_o1(a1) e_o0. E.g. XYZ euler at a1 = +90°: the sum, at −90°: the difference; proper
 * orders: the sum at a1 = 0°, the difference at 180°. Meaningful at (or near) the lock only.
 */
export function lockCombination(angles: Vec3, order: EulerOrder, kind: EulerKind): LockCombination {
  const [i, j, k] = axes(order);
  const m = elementary(j, angles[1]);
  const s = kind === 'euler' ? m[i * 3 + k] : m[k * 3 + i];
  const sign = s < 0 ? -1 : 1;
  return { sign, value: wrapPi(angles[0] + sign * angles[2]) };
}
