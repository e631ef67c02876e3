// 2D angles (@slide angle-2d, angle-concat, angle-lerp-setup, angle-lerp-30-390, angle-range, rotation-2d). Radians.
import type { Vec2 } from './types';

const TAU = 2 * Math.PI;

/**
 * Rounding residue, not an angle: sin π ≈ 1.2e-16, sin 4π ≈ −4.9e-16 and products of such.
 * direction() reads a y below RESIDUE·|x| as 0; wrapSigned() reads an angle that close to π as π.
 */
export const RESIDUE = 1e-14;

/** @slide angle-concat: θ then φ is θ + φ (commutative in 2D). */
export function concat(theta: number, phi: number): number {
  return theta + phi;
}

/**
 * @slide angle-range (제약: [0, 2π)): θ wrapped into [0, 2π); 30° = 390° = −330° (one orientation,
 * many angles). A result within rounding residue (RESIDUE, relative to |θ|) of 2π is 0: a whole
 * number of turns such as −720° + 1° − 1° (−4π − 4e−16 in radians) wraps to 0, never to 2π − ε, which
 * would show as 360° against the range [0°, 360°). Tiny negative inputs give 0 too.
 */
export function wrap(theta: number): number {
  const r = theta - TAU * Math.floor(theta / TAU);
  return r >= TAU - RESIDUE * Math.max(TAU, Math.abs(theta)) || r < 0 ? 0 : r;
}

/**
 * θ wrapped into (−π, π]. An odd multiple of π up to rounding residue (RESIDUE, relative to |θ|)
 * is exactly +π: opposite angles turn counter-clockwise whatever side the rounding fell on.
 */
export function wrapSigned(theta: number): number {
  const r = wrap(theta);
  if (Math.abs(r - Math.PI) <= RESIDUE * Math.max(TAU, Math.abs(theta))) return Math.PI;
  return r > Math.PI ? r - TAU : r;
}

/**
 * @slide angle-lerp-30-390: the naive (1 − t)θ + tφ the slides warn about —
 * from 30° to 390° it sweeps a full turn although both are one orientation.
 */
export function lerp(a: number, b: number, t: number): number {
  return (b - a) * t + a;
}

/**
 * The direction of (x, y): atan2(y, x) in (−π, π], where a y that is rounding residue next to x
 * (RESIDUE) is read as exactly 0: the x axis gives 0, its opposite +π (counter-clockwise, as
 * shortestDelta does) and never −π. A residue's sign must not pick a side.
 */
export function direction(y: number, x: number): number {
  if (Math.abs(y) <= RESIDUE * Math.abs(x)) return x < 0 ? Math.PI : 0;
  return Math.atan2(y, x);
}

/** Signed shortest turn from a to b, in (−π, π]: wrapSigned(b − a). 30° → 390° gives 0. */
export function shortestDelta(a: number, b: number): number {
  return wrapSigned(b - a);
}

/**
 * Interpolation along the shorter arc: a + t·shortestDelta(a, b) (not wrapped; apply wrap for
 * display). For 30° and 390° it stays at 30° for every t. Opposite angles (Δ = π) turn counter-clockwise.
 */
export function lerpShortest(a: number, b: number, t: number): number {
  return a + t * shortestDelta(a, b);
}

/** @slide rotation-2d: R(x, y, θ) = (x cos θ − y sin θ, x sin θ + y cos θ). */
export function rotate(v: Vec2, theta: number): Vec2 {
  const c = Math.cos(theta),
    s = Math.sin(theta);
  return [v[0] * c - v[1] * s, v[0] * s + v[1] * c];
}
