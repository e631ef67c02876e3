// 3D vectors (Vec3 = readonly [x, y, z]): small pure functions, each returns a new value.
import type { Vec3 } from './types';

/** Vector addition a + b. */
export function add(a: Vec3, b: Vec3): Vec3 {
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

/** Vector difference a − b. */
export function sub(a: Vec3, b: Vec3): Vec3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

/** Scalar multiple s·v. */
export function scale(v: Vec3, s: number): Vec3 {
  return [v[0] * s, v[1] * s, v[2] * s];
}

/** a + s·b (one step of the slides' decompositions, without a temporary). */
export function addScaled(a: Vec3, b: Vec3, s: number): Vec3 {
  return [a[0] + b[0] * s, a[1] + b[1] * s, a[2] + b[2] * s];
}

/** −v. */
export function negate(v: Vec3): Vec3 {
  return [-v[0], -v[1], -v[2]];
}

/** @slide quat-two-vectors: dot product v1 · v2 (내적). */
export function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/** @slide quat-two-vectors: cross product r = v1 × v2 (외적), right-handed. */
export function cross(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/** Squared Euclidean length |v|². */
export function lengthSq(v: Vec3): number {
  return v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
}

/** Euclidean length |v| (no spurious under/overflow: extreme vectors are scaled by their largest component). */
export function length(v: Vec3): number {
  const l2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  if (l2 > 1e-290 && l2 < 1e290) return Math.sqrt(l2);
  const m = Math.max(Math.abs(v[0]), Math.abs(v[1]), Math.abs(v[2]));
  if (m === 0) return 0;
  const x = v[0] / m,
    y = v[1] / m,
    z = v[2] / m;
  return Math.sqrt(x * x + y * y + z * z) * m; // Infinity only if the true length exceeds the double range
}

/**
 * v / |v|, for any finite non-zero v (also tiny or huge components). Degenerate: the zero vector
 * (and only it) gives [0, 0, 0].
 */
export function normalize(v: Vec3): Vec3 {
  let x = v[0],
    y = v[1],
    z = v[2];
  let l2 = x * x + y * y + z * z;
  if (!(l2 > 1e-290 && l2 < 1e290)) {
    const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
    if (m === 0) return [0, 0, 0];
    x /= m;
    y /= m;
    z /= m;
    l2 = x * x + y * y + z * z;
  }
  const l = Math.sqrt(l2);
  return [x / l, y / l, z / l];
}

/** @slide lerp: (x1 − x0)t + x0, componentwise. */
export function lerp(a: Vec3, b: Vec3, t: number): Vec3 {
  return [(b[0] - a[0]) * t + a[0], (b[1] - a[1]) * t + a[1], (b[2] - a[2]) * t + a[2]];
}

/** Distance |a − b|. */
export function distance(a: Vec3, b: Vec3): number {
  return length(sub(a, b));
}

/**
 * @slide quat-two-vectors: θ = arccos(v1 · v2), computed as
 * atan2(|a × b|, a · b), which is accurate near 0 and π and needs no normalization.
 * In [0, π]; 0 if either vector is zero.
 */
export function angleBetween(a: Vec3, b: Vec3): number {
  return Math.atan2(length(cross(a, b)), dot(a, b));
}

/**
 * A unit vector orthogonal to v (used to pick a rotation axis for antiparallel vectors).
 * Crosses v with the basis vector along its smallest component. Zero v gives [1, 0, 0].
 */
export function orthogonal(v: Vec3): Vec3 {
  const ax = Math.abs(v[0]),
    ay = Math.abs(v[1]),
    az = Math.abs(v[2]);
  let c: Vec3;
  if (ax <= ay && ax <= az)
    c = [0, -v[2], v[1]]; // e_x × v
  else if (ay <= az)
    c = [v[2], 0, -v[0]]; // e_y × v
  else c = [-v[1], v[0], 0]; // e_z × v
  const n = normalize(c);
  return n[0] === 0 && n[1] === 0 && n[2] === 0 ? [1, 0, 0] : n;
}

/** Componentwise |a_i − b_i| ≤ eps. */
export function approxEqual(a: Vec3, b: Vec3, eps = 1e-9): boolean {
  return Math.abs(a[0] - b[0]) <= eps && Math.abs(a[1] - b[1]) <= eps && Math.abs(a[2] - b[2]) <= eps;
}
