// Rotation vectors (SciPy's `as_rotvec`, the exponential coordinates of a rotation): v = θ·r̂, a
// rotation by |v| radians about v/|v|; the zero vector is no rotation. Three numbers, no constraint.
import type { Quat, Vec3 } from './types';
import { normalize as normalizeQuat } from './quat';

/**
 * The rotation vector of a quaternion: θ·r̂ with θ in [0, π] (of q and −q the one with w ≥ 0,
 * the shorter turn), so a half turn may come out as +π r̂ or −π r̂. Non-unit q is normalized first;
 * the zero quaternion gives the zero vector.
 */
export function fromQuat(q: Quat): Vec3 {
  const u = normalizeQuat(q);
  const sg = u.w < 0 ? -1 : 1;
  const w = sg * u.w,
    x = sg * u.x,
    y = sg * u.y,
    z = sg * u.z;
  const s = Math.hypot(x, y, z); // sin(θ/2)
  // θ/sin(θ/2) → 2 as θ → 0 (w → 1)
  const k = s > 0 ? (2 * Math.atan2(s, w)) / s : 2;
  return [k * x, k * y, k * z];
}

/** The unit quaternion (cos(θ/2), sin(θ/2)·v/θ) with θ = |v|; smooth at v → 0 (the zero vector gives the identity). */
export function toQuat(v: Vec3): Quat {
  const theta = Math.hypot(v[0], v[1], v[2]);
  const h = 0.5 * theta;
  // sin(θ/2)/θ → 1/2 − θ²/48 as θ → 0
  const k = theta < 1e-4 ? 0.5 - (theta * theta) / 48 : Math.sin(h) / theta;
  return { w: Math.cos(h), x: k * v[0], y: k * v[1], z: k * v[2] };
}

/** The rotation angle |v| in radians (not reduced: |v| > π is a turn the long way, the same rotation as 2π − |v| about −v). */
export function angle(v: Vec3): number {
  return Math.hypot(v[0], v[1], v[2]);
}
