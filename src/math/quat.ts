// Quaternions q = (w, v) = w + xi + yj + zk, in the slides' (w, v) order.
// Small pure functions, gl-matrix style; each returns a new readonly value (one allocation).
// Rotation quaternions are unit quaternions; q and −q are the same rotation.
import type { Mat3, Mat4, Quat, Vec3 } from './types';
import { normalize as normalize3, orthogonal } from './vec';

/** @slide quat-inverse: the identity quaternion (1, 0, 0, 0), no rotation. */
export function identity(): Quat {
  return { w: 1, x: 0, y: 0, z: 0 };
}

/** Builds (w, x, y, z). */
export function create(w: number, x: number, y: number, z: number): Quat {
  return { w, x, y, z };
}

/**
 * @slide unit-quaternion: w = cos(θ/2), v = sin(θ/2)·r̂, exactly, no sign flipping
 * (θ outside [−π, π] gives w < 0). The axis is normalized here; a zero axis gives the identity.
 */
export function fromAxisAngle(axis: Vec3, angle: number): Quat {
  let ax = axis[0],
    ay = axis[1],
    az = axis[2];
  let l2 = ax * ax + ay * ay + az * az;
  if (!(l2 > 1e-290 && l2 < 1e290)) {
    // squares under/overflow: normalize by way of the largest component
    const n = normalize3(axis);
    ax = n[0];
    ay = n[1];
    az = n[2];
    l2 = ax * ax + ay * ay + az * az;
    if (l2 === 0) return { w: 1, x: 0, y: 0, z: 0 };
  }
  const h = 0.5 * angle;
  const s = Math.sin(h) / Math.sqrt(l2);
  return { w: Math.cos(h), x: ax * s, y: ay * s, z: az * s };
}

/** A rotation as a unit axis and an angle in radians. */
export interface AxisAngleValue {
  readonly axis: Vec3;
  readonly angle: number;
}

/**
 * Inverse of fromAxisAngle (@slide unit-quaternion): angle = 2·atan2(|v|, w) in [0, 2π],
 * axis = v/|v|, so fromAxisAngle(toAxisAngle(q)) = q/|q| (same sign). No rotation (v = 0)
 * gives axis [1, 0, 0], angle 0 (or 2π for w < 0); the zero quaternion is treated as identity.
 */
export function toAxisAngle(q: Quat): AxisAngleValue {
  const axis = normalize3([q.x, q.y, q.z]);
  if (axis[0] === 0 && axis[1] === 0 && axis[2] === 0) return { axis: [1, 0, 0], angle: q.w < 0 ? 2 * Math.PI : 0 };
  const vl = Math.hypot(q.x, q.y, q.z);
  return { axis, angle: 2 * Math.atan2(vl, q.w) };
}

/**
 * @slide quat-multiply: the Hamilton product a⊗b =
 * (w_a w_b − v_a·v_b, w_a v_b + w_b v_a + v_a × v_b): the rotation that applies b first, then a.
 * (The slide's "q0 q1 = (w1w0 − v1·v0, w1v0 + w0v1 + v1×v0)" is q1⊗q0 in this convention.)
 */
export function mul(a: Quat, b: Quat): Quat {
  const aw = a.w,
    ax = a.x,
    ay = a.y,
    az = a.z;
  const bw = b.w,
    bx = b.x,
    by = b.y,
    bz = b.z;
  return {
    w: aw * bw - ax * bx - ay * by - az * bz,
    x: aw * bx + ax * bw + ay * bz - az * by,
    y: aw * by + ay * bw + az * bx - ax * bz,
    z: aw * bz + az * bw + ax * by - ay * bx,
  };
}

/**
 * @slide quat-multiply-code exactly as printed (the q_w line's third term reads
 * q0_y * q0_y instead of q1_y * q0_y). It is meant to be q1⊗q0. Kept only for the erratum demo.
 */
export function mulAsPrinted(q0: Quat, q1: Quat): Quat {
  return {
    w: q1.w * q0.w - q1.x * q0.x - q0.y * q0.y - q1.z * q0.z,
    x: q1.w * q0.x + q1.x * q0.w + (q1.y * q0.z - q1.z * q0.y),
    y: q1.w * q0.y + q1.y * q0.w + (q1.z * q0.x - q1.x * q0.z),
    z: q1.w * q0.z + q1.z * q0.w + (q1.x * q0.y - q1.y * q0.x),
  };
}

/** @slide quat-inverse: conjugate q* = (w, −v). */
export function conjugate(q: Quat): Quat {
  return { w: q.w, x: -q.x, y: -q.y, z: -q.z };
}

/** @slide quat-inverse: |q|² = w² + x² + y² + z². */
export function normSq(q: Quat): number {
  return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
}

/** @slide quat-inverse: |q| = √(q q*) = √(w² + x² + y² + z²) (extreme q scaled, no spurious under/overflow). */
export function norm(q: Quat): number {
  const n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  if (n2 > 1e-290 && n2 < 1e290) return Math.sqrt(n2);
  const m = maxAbs(q);
  if (m === 0) return 0;
  const w = q.w / m,
    x = q.x / m,
    y = q.y / m,
    z = q.z / m;
  return Math.sqrt(w * w + x * x + y * y + z * z) * m;
}

function maxAbs(q: Quat): number {
  return Math.max(Math.abs(q.w), Math.abs(q.x), Math.abs(q.y), Math.abs(q.z));
}

/** @slide quat-inverse: q⁻¹ = q* / |q|² (= q* for a unit q). The zero quaternion gives the identity. */
export function inverse(q: Quat): Quat {
  const n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  if (n2 > 1e-290 && n2 < 1e290) return { w: q.w / n2, x: -q.x / n2, y: -q.y / n2, z: -q.z / n2 };
  const n = norm(q); // avoid under/overflow of |q|²: q* / |q|² = (q* / |q|) / |q|
  if (n === 0) return { w: 1, x: 0, y: 0, z: 0 };
  return { w: q.w / n / n, x: -q.x / n / n, y: -q.y / n / n, z: -q.z / n / n };
}

/** @slide unit-quaternion: divide by the length to get a unit quaternion. The zero quaternion gives the identity. */
export function normalize(q: Quat): Quat {
  let w = q.w,
    x = q.x,
    y = q.y,
    z = q.z;
  let n2 = w * w + x * x + y * y + z * z;
  if (!(n2 > 1e-290 && n2 < 1e290)) {
    const m = maxAbs(q); // scale first: no under/overflow of the squares
    if (m === 0) return { w: 1, x: 0, y: 0, z: 0 };
    w /= m;
    x /= m;
    y /= m;
    z /= m;
    n2 = w * w + x * x + y * y + z * z;
  }
  const n = Math.sqrt(n2);
  return { w: w / n, x: x / n, y: y / n, z: z / n };
}

/** @slide quat-negation: of q and −q (the same rotation) the one with w > 0, or, when w = 0, whose first non-zero of x, y, z is > 0. */
export function canonical(q: Quat): Quat {
  const lead = q.w !== 0 ? q.w : q.x !== 0 ? q.x : q.y !== 0 ? q.y : q.z;
  return lead < 0 ? { w: -q.w, x: -q.x, y: -q.y, z: -q.z } : q;
}

/** 4D dot product a·b = w_a w_b + x_a x_b + y_a y_b + z_a z_b (the slerp listing's dotProd). */
export function dot(a: Quat, b: Quat): number {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

/** @slide quat-negation: −q, the same rotation as q. */
export function negate(q: Quat): Quat {
  return { w: -q.w, x: -q.x, y: -q.y, z: -q.z };
}

/** Componentwise a + b. */
export function add(a: Quat, b: Quat): Quat {
  return { w: a.w + b.w, x: a.x + b.x, y: a.y + b.y, z: a.z + b.z };
}

/** Componentwise a − b. */
export function sub(a: Quat, b: Quat): Quat {
  return { w: a.w - b.w, x: a.x - b.x, y: a.y - b.y, z: a.z - b.z };
}

/** Componentwise s·q. */
export function scale(q: Quat, s: number): Quat {
  return { w: q.w * s, x: q.x * s, y: q.y * s, z: q.z * s };
}

/**
 * q and |q|² as the rotation formulas use them (their factor 2/|q|² makes any non-zero q act as
 * q/|q|): q itself, or q normalized first where |q|² would under- or overflow; null for zero.
 */
function scaledForRotation(q: Quat): { q: Quat; n2: number } | null {
  const n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  if (n2 > 1e-290 && n2 < 1e290) return { q, n2 };
  return maxAbs(q) === 0 ? null : { q: normalize(q), n2: 1 };
}

/**
 * @slide quat-rotate-vector: p' = q p q⁻¹ with p = (0, p).
 * Computed as p + (2/|q|²)(w (v×p) + v×(v×p)), which equals q p q⁻¹ for any non-zero q
 * (a non-unit q rotates by q/|q|). The zero quaternion leaves p unchanged.
 */
export function rotate(q: Quat, p: Vec3): Vec3 {
  const px = p[0],
    py = p[1],
    pz = p[2];
  const s = scaledForRotation(q);
  if (!s) return [px, py, pz];
  const { w, x, y, z } = s.q;
  const k = 2 / s.n2;
  // t = v × p
  const tx = y * pz - z * py,
    ty = z * px - x * pz,
    tz = x * py - y * px;
  // w t + v × t
  return [px + k * (w * tx + y * tz - z * ty), py + k * (w * ty + z * tx - x * tz), pz + k * (w * tz + x * ty - y * tx)];
}

/**
 * @slide quat-rotate-vector-expanded (corrected): p' = (w² − v·v)p + 2(v·p)v + 2w(v×p)
 * (= (2w² − 1)p + … for a unit q). Valid for unit q.
 */
export function rotateClosedForm(q: Quat, p: Vec3): Vec3 {
  return closedForm(q, p, q.w * q.w - (q.x * q.x + q.y * q.y + q.z * q.z));
}

/** c·p + 2(v·p)v + 2w(v×p): the closed form with the first coefficient `c` (correct or as printed). */
function closedForm(q: Quat, p: Vec3, c: number): Vec3 {
  const { w, x, y, z } = q;
  const d = 2 * (x * p[0] + y * p[1] + z * p[2]);
  const cx = y * p[2] - z * p[1],
    cy = z * p[0] - x * p[2],
    cz = x * p[1] - y * p[0];
  return [c * p[0] + d * x + 2 * w * cx, c * p[1] + d * y + 2 * w * cy, c * p[2] + d * z + 2 * w * cz];
}

/**
 * @slide quat-rotate-vector-expanded exactly as printed: p' = (1 − w²)p + 2(v·p)v + 2w(v×p).
 * Wrong (the first coefficient must be w² − v·v); kept only for the erratum demo.
 */
export function rotatePrinted(q: Quat, p: Vec3): Vec3 {
  return closedForm(q, p, 1 - q.w * q.w);
}

/**
 * @slide quat-to-matrix: R_q (row-major, v' = R v):
 * [1−2y²−2z², 2xy−2wz, 2xz+2wy; 2xy+2wz, 1−2x²−2z², 2yz−2wx; 2xz−2wy, 2yz+2wx, 1−2x²−2y²].
 * The factor 2 is 2/|q|², so a non-unit q gives the rotation of q/|q|; zero gives the identity.
 */
export function toMat3(q: Quat): Mat3 {
  const scaled = scaledForRotation(q);
  if (!scaled) return [1, 0, 0, 0, 1, 0, 0, 0, 1];
  const { w, x, y, z } = scaled.q;
  const s = 2 / scaled.n2;
  const xs = x * s,
    ys = y * s,
    zs = z * s;
  const wx = w * xs,
    wy = w * ys,
    wz = w * zs;
  const xx = x * xs,
    xy = x * ys,
    xz = x * zs;
  const yy = y * ys,
    yz = y * zs,
    zz = z * zs;
  return [1 - (yy + zz), xy - wz, xz + wy, xy + wz, 1 - (xx + zz), yz - wx, xz - wy, yz + wx, 1 - (xx + yy)];
}

/** @slide translation-rotation (회전 행렬): the 4×4 homogeneous R_q (no translation). */
export function toMat4(q: Quat): Mat4 {
  const m = toMat3(q);
  return [m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1];
}

/**
 * Inverse of @slide quat-to-matrix (Shepperd's method: divide by the largest of
 * 4w², 4x², 4y², 4z²). Returns the unit quaternion with w ≥ 0 (one of ±q). A matrix that is not
 * a rotation gives the normalized Shepperd estimate (e.g. the zero matrix gives (0, 1, 0, 0)),
 * never NaN for finite input.
 */
export function fromMat3(m: Mat3): Quat {
  const m00 = m[0],
    m01 = m[1],
    m02 = m[2];
  const m10 = m[3],
    m11 = m[4],
    m12 = m[5];
  const m20 = m[6],
    m21 = m[7],
    m22 = m[8];
  const tr = m00 + m11 + m22;
  let w: number, x: number, y: number, z: number;
  if (tr > 0) {
    const s = 2 * Math.sqrt(tr + 1); // s = 4w
    w = 0.25 * s;
    x = (m21 - m12) / s;
    y = (m02 - m20) / s;
    z = (m10 - m01) / s;
  } else if (m00 >= m11 && m00 >= m22) {
    const s = 2 * Math.sqrt(Math.max(0, 1 + m00 - m11 - m22)); // s = 4x
    if (s === 0) return { w: 1, x: 0, y: 0, z: 0 };
    w = (m21 - m12) / s;
    x = 0.25 * s;
    y = (m01 + m10) / s;
    z = (m02 + m20) / s;
  } else if (m11 >= m22) {
    const s = 2 * Math.sqrt(Math.max(0, 1 + m11 - m00 - m22)); // s = 4y
    if (s === 0) return { w: 1, x: 0, y: 0, z: 0 };
    w = (m02 - m20) / s;
    x = (m01 + m10) / s;
    y = 0.25 * s;
    z = (m12 + m21) / s;
  } else {
    const s = 2 * Math.sqrt(Math.max(0, 1 + m22 - m00 - m11)); // s = 4z
    if (s === 0) return { w: 1, x: 0, y: 0, z: 0 };
    w = (m10 - m01) / s;
    x = (m02 + m20) / s;
    y = (m12 + m21) / s;
    z = 0.25 * s;
  }
  let n = Math.sqrt(w * w + x * x + y * y + z * z);
  if (n === 0) return { w: 1, x: 0, y: 0, z: 0 };
  if (w < 0) n = -n;
  return { w: w / n, x: x / n, y: y / n, z: z / n };
}

function unit3(v: Vec3): Vec3 | null {
  const u = normalize3(v);
  return u[0] === 0 && u[1] === 0 && u[2] === 0 ? null : u;
}

/**
 * @slide quat-two-vectors, quat-two-vectors-parallel, quat-two-vectors-antiparallel: the smallest rotation
 * taking direction a onto direction b (inputs are normalized here; a zero input gives the identity).
 * Accurate for every angle: with unit a, b, |a + b| = 2cos(θ/2) and |a − b| = 2sin(θ/2), and the
 * axis is a × (b − a) (near parallel) or a × (b + a) (near antiparallel), whose small difference
 * vector is computed without cancellation. Exactly antiparallel: 180° about an axis ⟂ a.
 */
export function fromUnitVectors(a: Vec3, b: Vec3): Quat {
  const ua = unit3(a),
    ub = unit3(b);
  if (ua === null || ub === null) return { w: 1, x: 0, y: 0, z: 0 };
  const ax = ua[0],
    ay = ua[1],
    az = ua[2];
  const bx = ub[0],
    by = ub[1],
    bz = ub[2];
  const sx = ax + bx,
    sy = ay + by,
    sz = az + bz; // a + b
  const dx = bx - ax,
    dy = by - ay,
    dz = bz - az; // b − a
  const cosHalf = Math.hypot(sx, sy, sz); // 2 cos(θ/2)
  const sinHalf = Math.hypot(dx, dy, dz); // 2 sin(θ/2)
  // a × b = a × (b − a) = a × (b + a): use the shorter of the two difference vectors.
  const ux = sinHalf <= cosHalf ? dx : sx,
    uy = sinHalf <= cosHalf ? dy : sy,
    uz = sinHalf <= cosHalf ? dz : sz;
  let axis = normalize3([ay * uz - az * uy, az * ux - ax * uz, ax * uy - ay * ux]);
  if (axis[0] === 0 && axis[1] === 0 && axis[2] === 0) {
    if (sinHalf <= cosHalf) return { w: 1, x: 0, y: 0, z: 0 }; // parallel
    axis = orthogonal(ua); // antiparallel: any axis ⟂ a
  }
  const n = Math.hypot(cosHalf, sinHalf); // = 2 for exactly unit inputs
  const k = sinHalf / n;
  return { w: cosHalf / n, x: axis[0] * k, y: axis[1] * k, z: axis[2] * k };
}

/**
 * @slide quat-two-vectors as printed: r = v1 × v2 (normalized),
 * θ = arccos(v1·v2) (clamped), q = (cos θ/2, sin θ/2·r). Inaccurate for nearly parallel inputs;
 * parallel or antiparallel inputs (r = 0) give the identity, which is wrong for antiparallel ones.
 */
export function fromUnitVectorsBasic(a: Vec3, b: Vec3): Quat {
  const ua = unit3(a),
    ub = unit3(b);
  if (ua === null || ub === null) return { w: 1, x: 0, y: 0, z: 0 };
  const d = Math.min(1, Math.max(-1, ua[0] * ub[0] + ua[1] * ub[1] + ua[2] * ub[2]));
  const r = unit3([ua[1] * ub[2] - ua[2] * ub[1], ua[2] * ub[0] - ua[0] * ub[2], ua[0] * ub[1] - ua[1] * ub[0]]);
  if (r === null) return { w: 1, x: 0, y: 0, z: 0 };
  const h = 0.5 * Math.acos(d);
  const s = Math.sin(h);
  return { w: Math.cos(h), x: r[0] * s, y: r[1] * s, z: r[2] * s };
}

/**
 * @slide quat-two-vectors-parallel (corrected): s = √(2(1 + v1·v2)), q = (s/2, (v1 × v2)/s) (the slide prints
 * (2s, r/s)). Good for nearly parallel inputs but loses digits as v1 → −v2 (s → 0); exactly
 * antiparallel (s = 0) gives 180° about an axis ⟂ v1. Not renormalized, so the drift is visible.
 */
export function fromUnitVectorsStable(a: Vec3, b: Vec3): Quat {
  const ua = unit3(a),
    ub = unit3(b);
  if (ua === null || ub === null) return { w: 1, x: 0, y: 0, z: 0 };
  const d = ua[0] * ub[0] + ua[1] * ub[1] + ua[2] * ub[2];
  const s = Math.sqrt(Math.max(0, 2 * (1 + d)));
  if (s === 0) {
    const o = orthogonal(ua);
    return { w: 0, x: o[0], y: o[1], z: o[2] };
  }
  return {
    w: s / 2,
    x: (ua[1] * ub[2] - ua[2] * ub[1]) / s,
    y: (ua[2] * ub[0] - ua[0] * ub[2]) / s,
    z: (ua[0] * ub[1] - ua[1] * ub[0]) / s,
  };
}

/**
 * @slide quat-two-vectors-parallel exactly as printed: q = (2s, r/s). Not a unit quaternion and, once
 * normalized, not the rotation from v1 to v2; kept only for the erratum demo. s = 0 gives identity.
 */
export function fromUnitVectorsPrinted(a: Vec3, b: Vec3): Quat {
  const ua = unit3(a),
    ub = unit3(b);
  if (ua === null || ub === null) return { w: 1, x: 0, y: 0, z: 0 };
  const d = ua[0] * ub[0] + ua[1] * ub[1] + ua[2] * ub[2];
  const s = Math.sqrt(Math.max(0, 2 * (1 + d)));
  if (s === 0) return { w: 1, x: 0, y: 0, z: 0 };
  return {
    w: 2 * s,
    x: (ua[1] * ub[2] - ua[2] * ub[1]) / s,
    y: (ua[2] * ub[0] - ua[0] * ub[2]) / s,
    z: (ua[0] * ub[1] - ua[1] * ub[0]) / s,
  };
}

/**
 * The point at angle u·α from `base` on the great circle through base and `toward` (both unit,
 * d = base·toward): cos(uα) base + sin(uα) ô, ô = the unit part of `toward` orthogonal to base,
 * α = atan2(|toward − d base|, d). `away` is the 4D direction used when toward = −base exactly
 * (no circle is defined). u = 0 returns base itself, bit for bit.
 */
function arc(base: Quat, toward: Quat, d: number, u: number, away: Quat | null): Quat {
  if (u === 0) return { w: base.w, x: base.x, y: base.y, z: base.z };
  const bw = base.w,
    bx = base.x,
    by = base.y,
    bz = base.z;
  let ow = toward.w - d * bw,
    ox = toward.x - d * bx,
    oy = toward.y - d * by,
    oz = toward.z - d * bz;
  // hypot, not the root of the squares: a subnormal orthogonal part (toward within 1e-308 of ±base) must not square to 0.
  let s = Math.hypot(ow, ox, oy, oz);
  const alpha = Math.atan2(s, d);
  if (s === 0 && d < 0 && away) {
    ({ w: ow, x: ox, y: oy, z: oz } = away);
    s = Math.sqrt(ow * ow + ox * ox + oy * oy + oz * oz);
  }
  const c = Math.cos(u * alpha);
  const k = Math.sin(u * alpha);
  // ô = o/s first (sin/s would overflow for a subnormal s)
  if (s > 0) {
    ow /= s;
    ox /= s;
    oy /= s;
    oz /= s;
  }
  return { w: c * bw + k * ow, x: c * bx + k * ox, y: c * by + k * oy, z: c * bz + k * oz };
}

/**
 * @slide quat-interpolation, slerp-code-fixed: shortest-path slerp
 * q_t = sin((1−t)α)/sin α · q0 + sin(tα)/sin α · q1, with q1 → −q1 when q0·q1 < 0.
 * Evaluated as cos(tα) q0 + sin(tα) q1' with q1' the unit part of q1 orthogonal to q0 and
 * α = atan2(|q1 − (q0·q1) q0|, q0·q1): no acos (nothing to clamp), no division by a tiny sin α,
 * and (nearly) identical inputs move smoothly instead of jumping. For t > 1/2 the same circle is
 * walked back from q1's end, so t = 0 gives q0 and t = 1 gives q1 (or −q1) exactly, bit for bit.
 * Inputs should be unit quaternions; t outside [0, 1] extrapolates along the same great circle.
 */
export function slerp(a: Quat, b: Quat, t: number): Quat {
  const d = dot(a, b);
  const b1 = d < 0 ? negate(b) : b;
  return t <= 0.5 ? arc(a, b1, Math.abs(d), t, null) : arc(b1, a, Math.abs(d), 1 - t, null);
}

/**
 * The slerp formula without the q → −q check (for the "long way round" demo): goes through
 * α = angle between q0 and q1 in [0, π]. When q1 = −q0 exactly the great circle is not defined;
 * it then turns through (−x, w, −z, y), the 4D direction ⟂ q0 (a full 360° turn about x).
 * t = 0 gives q0 and t = 1 gives q1 exactly, bit for bit.
 */
export function slerpNoFlip(a: Quat, b: Quat, t: number): Quat {
  if (t === 1) return { w: b.w, x: b.x, y: b.y, z: b.z };
  const d = dot(a, b);
  // q1 − (q0·q1) q0 = 0 with q0·q1 < 0: no circle; walk it from q0's end only (from q1's it would turn the other way).
  const none = d < 0 && b.w - d * a.w === 0 && b.x - d * a.x === 0 && b.y - d * a.y === 0 && b.z - d * a.z === 0;
  if (none) return arc(a, b, d, t, { w: -a.x, x: a.w, y: -a.z, z: a.y });
  return t <= 0.5 ? arc(a, b, d, t, null) : arc(b, a, d, 1 - t, null);
}

/** Componentwise (1 − t) q0 + t q1 without normalizing (a matrix-lerp-like demo; not a rotation in general). */
export function lerp(a: Quat, b: Quat, t: number): Quat {
  return { w: a.w + (b.w - a.w) * t, x: a.x + (b.x - a.x) * t, y: a.y + (b.y - a.y) * t, z: a.z + (b.z - a.z) * t };
}

/**
 * Normalized lerp on the shortest path: normalize((1 − t) q0 + t q1'), q1' = ±q1 with q0·q1' ≥ 0.
 * Same path as slerp but not constant speed. A zero result (not possible for unit inputs) gives the identity.
 */
export function nlerp(a: Quat, b: Quat, t: number): Quat {
  const sgn = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z < 0 ? -1 : 1;
  const u = 1 - t,
    v = sgn * t;
  return normalize({ w: u * a.w + v * b.w, x: u * a.x + v * b.x, y: u * a.y + v * b.y, z: u * a.z + v * b.z });
}

/**
 * Quaternion exponential, @slide complex-slerp-derivation (q_t = q0 (q0⁻¹ q1)^t):
 * exp(w, v) = e^w (cos|v|, sin|v| · v/|v|); smooth at v → 0 (sin|v|/|v| → 1).
 */
export function exp(q: Quat): Quat {
  const vl = Math.hypot(q.x, q.y, q.z);
  const ew = Math.exp(q.w);
  const sinc = vl < 1e-4 ? 1 - (vl * vl) / 6 : Math.sin(vl) / vl; // sin|v|/|v|
  // e^w may overflow to Infinity: then 0 components stay 0 instead of Infinity·0 = NaN
  const m = (a: number) => (a === 0 ? 0 : ew * a);
  return { w: m(Math.cos(vl)), x: m(q.x * sinc), y: m(q.y * sinc), z: m(q.z * sinc) };
}

/**
 * Quaternion logarithm: log q = (ln|q|, φ · v/|v|) with φ = atan2(|v|, w) in [0, π]
 * (for a unit q, φ = θ/2). No rotation axis (v = 0, w < 0): axis x is chosen, (ln|q|, π, 0, 0).
 * The zero quaternion gives (−Infinity, 0, 0, 0), i.e. ln 0.
 */
export function log(q: Quat): Quat {
  const axis = normalize3([q.x, q.y, q.z]);
  const lw = Math.log(norm(q));
  if (axis[0] === 0 && axis[1] === 0 && axis[2] === 0) return q.w < 0 ? { w: lw, x: Math.PI, y: 0, z: 0 } : { w: lw, x: 0, y: 0, z: 0 };
  const phi = Math.atan2(Math.hypot(q.x, q.y, q.z), q.w);
  return { w: lw, x: axis[0] * phi, y: axis[1] * phi, z: axis[2] * phi };
}

/**
 * Power q^t = exp(t log q), @slide lerp-to-slerp ((M1 M0⁻¹)^t M0) for quaternions:
 * for a unit q = (cos φ, sin φ r̂) it is (cos tφ, sin tφ r̂), i.e. t times the rotation angle.
 * Non-unit q: |q|^t times that. The zero quaternion gives zero for t > 0 and the identity for t = 0.
 * No rotation axis (v = 0) and w < 0: axis x is used, as in log.
 */
export function pow(q: Quat, t: number): Quat {
  const n = norm(q);
  if (n === 0) return t === 0 ? { w: 1, x: 0, y: 0, z: 0 } : { w: 0, x: 0, y: 0, z: 0 };
  let axis = normalize3([q.x, q.y, q.z]);
  if (axis[0] === 0 && axis[1] === 0 && axis[2] === 0) axis = [1, 0, 0];
  const phi = Math.atan2(Math.hypot(q.x, q.y, q.z), q.w);
  const r = Math.pow(n, t);
  // r may overflow to Infinity: keep exact zeros zero instead of Infinity·0 = NaN
  const m = (a: number) => (a === 0 ? 0 : r * a);
  const c = Math.cos(t * phi),
    sn = Math.sin(t * phi);
  return { w: m(c), x: m(sn * axis[0]), y: m(sn * axis[1]), z: m(sn * axis[2]) };
}

/**
 * Squad (spherical cubic between keys q0 → q1 with inner control points s0, s1; Shoemake):
 * squad = slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2t(1 − t)). Keys should already be on one
 * hemisphere (see squadCurve), so the inner slerps take the path as given.
 */
export function squad(q0: Quat, q1: Quat, s0: Quat, s1: Quat, t: number): Quat {
  return slerpNoFlip(slerpNoFlip(q0, q1, t), slerpNoFlip(s0, s1, t), 2 * t * (1 - t));
}

/**
 * Squad inner control point for key q between its neighbours:
 * s = q ⊗ exp(−(log(q⁻¹ qNext) + log(q⁻¹ qPrev)) / 4). Neighbours are sign-aligned to q first.
 */
export function squadControlPoint(qPrev: Quat, q: Quat, qNext: Quat): Quat {
  const qi = inverse(q);
  const p = dot(q, qPrev) < 0 ? negate(qPrev) : qPrev;
  const n = dot(q, qNext) < 0 ? negate(qNext) : qNext;
  const l1 = log(mul(qi, n)),
    l0 = log(mul(qi, p));
  return mul(q, exp({ w: -(l1.w + l0.w) / 4, x: -(l1.x + l0.x) / 4, y: -(l1.y + l0.y) / 4, z: -(l1.z + l0.z) / 4 }));
}

function segment(n: number, t: number): { i: number; u: number } {
  const tc = Math.min(1, Math.max(0, t)) * n;
  const i = Math.min(n - 1, Math.floor(tc));
  return { i, u: tc - i };
}

function alignedKeys(keys: readonly Quat[]): Quat[] {
  const out: Quat[] = [];
  for (const k of keys) {
    const prev = out[out.length - 1];
    out.push(prev !== undefined && dot(prev, k) < 0 ? negate(k) : k);
  }
  return out;
}

/** Piecewise slerp through keys, t in [0, 1] over the whole sequence (keys.length − 1 equal segments). No keys → identity. */
export function slerpCurve(keys: readonly Quat[], t: number): Quat {
  if (keys.length === 0) return identity();
  if (keys.length === 1) return keys[0];
  const { i, u } = segment(keys.length - 1, t);
  return slerp(keys[i], keys[i + 1], u);
}

/**
 * Squad through keys, t in [0, 1] over the whole sequence: C¹-smooth orientation keyframing.
 * Keys are made hemisphere-consistent first; the end keys use themselves as missing neighbours.
 */
export function squadCurve(keys: readonly Quat[], t: number): Quat {
  if (keys.length === 0) return identity();
  if (keys.length === 1) return keys[0];
  const k = alignedKeys(keys);
  const { i, u } = segment(k.length - 1, t);
  const at = (j: number) => k[Math.max(0, Math.min(k.length - 1, j))];
  const s0 = squadControlPoint(at(i - 1), k[i], k[i + 1]);
  const s1 = squadControlPoint(k[i], k[i + 1], at(i + 2));
  return squad(k[i], k[i + 1], s0, s1, u);
}

/**
 * Angle of the rotation that takes orientation a to orientation b, in [0, π]
 * (q and −q count as one): 4·atan2(|a − b'|, |a + b'|) with b' = ±b on a's hemisphere. Unit inputs.
 */
export function angleBetween(a: Quat, b: Quat): number {
  const sg = dot(a, b) < 0 ? -1 : 1;
  const dw = a.w - sg * b.w,
    dx = a.x - sg * b.x,
    dy = a.y - sg * b.y,
    dz = a.z - sg * b.z;
  const sw = a.w + sg * b.w,
    sx = a.x + sg * b.x,
    sy = a.y + sg * b.y,
    sz = a.z + sg * b.z;
  return 4 * Math.atan2(Math.hypot(dw, dx, dy, dz), Math.hypot(sw, sx, sy, sz));
}

/** Componentwise equality within eps. */
export function approxEqual(a: Quat, b: Quat, eps = 1e-9): boolean {
  return Math.abs(a.w - b.w) <= eps && Math.abs(a.x - b.x) <= eps && Math.abs(a.y - b.y) <= eps && Math.abs(a.z - b.z) <= eps;
}

/** @slide quat-negation: same rotation, i.e. a ≈ b or a ≈ −b componentwise within eps. */
export function approxEqualRotation(a: Quat, b: Quat, eps = 1e-9): boolean {
  return (
    approxEqual(a, b, eps) ||
    (Math.abs(a.w + b.w) <= eps && Math.abs(a.x + b.x) <= eps && Math.abs(a.y + b.y) <= eps && Math.abs(a.z + b.z) <= eps)
  );
}
