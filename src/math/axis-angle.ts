// Axis-angle (@slide axis-angle-intro, rodrigues, axis-angle-rotate-vector): a rotation axis r and an
// angle θ, counter-clockwise (right-handed) about r.
import type { Mat3, Quat, Vec3 } from './types';
import * as quat from './quat';
import { fromAxisAngle as mat3FromAxisAngle } from './mat3';
import { normalize } from './vec';

/** A rotation as an axis (any non-zero length) and an angle in radians. */
export interface AxisAngle {
  readonly axis: Vec3;
  readonly angle: number;
}

function unit(axis: Vec3): Vec3 | null {
  const u = normalize(axis);
  return u[0] === 0 && u[1] === 0 && u[2] === 0 ? null : u;
}

/**
 * @slide rodrigues (회전 법칙, Rodrigues): R(p, r̂, θ) = cos θ·p + (1 − cos θ)(p·r̂) r̂ + sin θ (r̂ × p).
 * The axis is normalized here; a zero axis leaves p unchanged.
 */
export function rotate(p: Vec3, axis: Vec3, angle: number): Vec3 {
  const r = unit(axis);
  if (r === null) return [p[0], p[1], p[2]];
  const c = Math.cos(angle),
    s = Math.sin(angle);
  const d = (1 - c) * (p[0] * r[0] + p[1] * r[1] + p[2] * r[2]);
  const cx = r[1] * p[2] - r[2] * p[1],
    cy = r[2] * p[0] - r[0] * p[2],
    cz = r[0] * p[1] - r[1] * p[0];
  return [c * p[0] + d * r[0] + s * cx, c * p[1] + d * r[1] + s * cy, c * p[2] + d * r[2] + s * cz];
}

/**
 * @slide axis-angle-rotate-vector: p = a + b with a = (p·r̂) r̂ along the axis and b = p − a
 * across it (b ⟂ r̂, spanning the plane in which the 2D rotation happens). Zero axis: a = 0, b = p.
 */
export function decompose(p: Vec3, axis: Vec3): { readonly along: Vec3; readonly across: Vec3 } {
  const r = unit(axis);
  if (r === null) return { along: [0, 0, 0], across: [p[0], p[1], p[2]] };
  const d = p[0] * r[0] + p[1] * r[1] + p[2] * r[2];
  const along: Vec3 = [d * r[0], d * r[1], d * r[2]];
  return { along, across: [p[0] - along[0], p[1] - along[1], p[2] - along[2]] };
}

/**
 * @slide axis-angle-rotate-vector (최종 로테이션된 벡터): a stays, b turns by θ in its plane:
 * p' = a + cos θ·b + sin θ·(r̂ × b). Equals rotate(p, axis, angle).
 */
export function rotateByDecomposition(p: Vec3, axis: Vec3, angle: number): Vec3 {
  const r = unit(axis);
  if (r === null) return [p[0], p[1], p[2]];
  const { along: a, across: b } = decompose(p, r);
  const c = Math.cos(angle),
    s = Math.sin(angle);
  const x = r[1] * b[2] - r[2] * b[1],
    y = r[2] * b[0] - r[0] * b[2],
    z = r[0] * b[1] - r[1] * b[0];
  return [a[0] + c * b[0] + s * x, a[1] + c * b[1] + s * y, a[2] + c * b[2] + s * z];
}

/** @slide unit-quaternion (수정된 axis-angle): the unit quaternion (cos θ/2, sin θ/2 r̂). Zero axis → identity. */
export function toQuat(axis: Vec3, angle: number): Quat {
  return quat.fromAxisAngle(axis, angle);
}

/** Axis and angle of a quaternion: angle in [0, 2π], unit axis; no rotation gives axis [1, 0, 0], angle 0. */
export function fromQuat(q: Quat): AxisAngle {
  return quat.toAxisAngle(q);
}

/** @slide axis-angle-intro (결합을 위해서는 행렬로 변환): the rotation matrix cos θ I + (1 − cos θ) r̂r̂ᵀ + sin θ [r̂]×. */
export function toMat3(axis: Vec3, angle: number): Mat3 {
  return mat3FromAxisAngle(axis, angle);
}
