// The one tolerance shared by the math module, the scenes and the tests.

/** Default absolute tolerance for comparisons of unit-scale quantities. */
export const EPSILON = 1e-9;

/** True when |a − b| ≤ eps (absolute), or within eps relative to the larger magnitude. */
export function approxEqual(a: number, b: number, eps: number = EPSILON): boolean {
  const diff = Math.abs(a - b);
  return diff <= eps || diff <= eps * Math.max(Math.abs(a), Math.abs(b));
}

/** Degrees → radians. */
export const toRadians = (deg: number): number => (deg * Math.PI) / 180;
/** Radians → degrees. */
export const toDegrees = (rad: number): number => (rad * 180) / Math.PI;
