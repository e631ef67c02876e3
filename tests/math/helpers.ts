// Shared test helpers: a seeded PRNG (reproducible random cases) and comparison utilities.
import { expect } from 'vitest';
import type { Mat3, Quat, Vec3 } from '../../src/math';

/** mulberry32: a small seeded PRNG returning numbers in [0, 1) (the exercises' generator). */
export { mulberry32 as rng } from '../../src/exercises/rng';

/** Standard normal sample (Box–Muller). */
export function gauss(r: () => number): number {
  const u = 1 - r();
  return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * r());
}

/** Uniformly random unit quaternion. */
export function randomQuat(r: () => number): Quat {
  const w = gauss(r),
    x = gauss(r),
    y = gauss(r),
    z = gauss(r);
  const n = Math.hypot(w, x, y, z);
  return { w: w / n, x: x / n, y: y / n, z: z / n };
}

/** Uniformly random unit vector. */
export function randomUnitVec(r: () => number): Vec3 {
  const x = gauss(r),
    y = gauss(r),
    z = gauss(r);
  const n = Math.hypot(x, y, z);
  return [x / n, y / n, z / n];
}

/** Random vector with components in [−s, s]. */
export function randomVec(r: () => number, s = 1): Vec3 {
  return [(2 * r() - 1) * s, (2 * r() - 1) * s, (2 * r() - 1) * s];
}

export function maxAbsDiff(a: readonly number[], b: readonly number[]): number {
  expect(a.length).toBe(b.length);
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

export const q4 = (q: Quat): number[] => [q.w, q.x, q.y, q.z];

/** Asserts componentwise closeness of number lists and returns the max difference. */
export function expectClose(actual: readonly number[], expected: readonly number[], eps: number): void {
  const d = maxAbsDiff(actual, expected);
  if (!(d <= eps)) throw new Error(`max |diff| = ${d} > ${eps}\nactual:   ${actual.join(', ')}\nexpected: ${expected.join(', ')}`);
}

export function expectQuatClose(a: Quat, b: Quat, eps: number): void {
  expectClose(q4(a), q4(b), eps);
}

/** Same rotation: a ≈ b or a ≈ −b. */
export function expectSameRotation(a: Quat, b: Quat, eps: number): void {
  const s = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z < 0 ? -1 : 1;
  expectClose(
    q4(a),
    q4(b).map((c) => s * c),
    eps,
  );
}

export function expectMatClose(a: Mat3, b: Mat3, eps: number): void {
  expectClose(a, b, eps);
}

export const deg = (d: number): number => (d * Math.PI) / 180;
