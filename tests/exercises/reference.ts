// Independent reference math for the exercise tests, written out here (not taken from src/math).
export type Q = [number, number, number, number]; // w, x, y, z
export type V = [number, number, number];

export const rad = (d: number) => (d * Math.PI) / 180;
export const deg = (r: number) => (r * 180) / Math.PI;
export const dot = (a: readonly number[], b: readonly number[]) => a.reduce((s, x, i) => s + x * b[i], 0);
export const len = (a: readonly number[]) => Math.sqrt(dot(a, a));
export const cross = (a: readonly number[], b: readonly number[]): V => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
export const unit = (a: readonly number[]) => a.map((x) => x / len(a));
export const wrap360 = (d: number) => ((d % 360) + 360) % 360;

/** Hamilton product written from i² = j² = k² = ijk = −1. */
export function ham(a: Q, b: Q): Q {
  const [a0, a1, a2, a3] = a,
    [b0, b1, b2, b3] = b;
  return [
    a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
    a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
    a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
    a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0,
  ];
}
export const conj = (q: Q): Q => [q[0], -q[1], -q[2], -q[3]];

/** (cos h, sin h · axis): h in radians, `axis` used as it is (unit or not). */
export const halfTurn = (h: number, axis: readonly number[]): Q => [
  Math.cos(h),
  Math.sin(h) * axis[0],
  Math.sin(h) * axis[1],
  Math.sin(h) * axis[2],
];
/** The unit quaternion of `deg` degrees about `axis`. */
export const axisAngle = (axis: readonly number[], degrees: number): Q => halfTurn(rad(degrees) / 2, unit(axis));

/** q p q⁻¹ for a unit q, by two Hamilton products. */
export const sandwich = (q: Q, p: readonly number[]): V => {
  const r = ham(ham(q, [0, p[0], p[1], p[2]]), conj(q));
  return [r[1], r[2], r[3]];
};
