// The scenes' keyboard steps, pure (no DOM): which way an arrow points, how far one press turns
// or moves, and where a 3D handle lands after one press on its sphere or plane. The DOM side —
// focus, the handles' focusable overlay, who gets which key — is kit/figure-keys.ts.
import type { Vector3 } from 'three';

/** One press turns a view or an angle handle this far, degrees (Shift: FINE_TURN_DEG). */
export const TURN_DEG = 5;
export const FINE_TURN_DEG = 1;
/** One press moves a point handle this far, world units; Shift moves a fifth of it. */
export const MOVE_STEP_2D = 0.05;
export const MOVE_STEP_3D = 0.1;
export const FINE_FACTOR = 0.2;
/** One press of + scales the camera's distance by this (− by its inverse): + is typed with Shift on many layouts, so there is no fine zoom. */
export const ZOOM = 0.9;

/** An arrow key's direction on screen, x right and y up; null for any other key. */
export function arrowOf(key: string): readonly [number, number] | null {
  switch (key) {
    case 'ArrowLeft':
      return LEFT;
    case 'ArrowRight':
      return RIGHT;
    case 'ArrowUp':
      return UP;
    case 'ArrowDown':
      return DOWN;
    default:
      return null;
  }
}
const LEFT = [-1, 0] as const;
const RIGHT = [1, 0] as const;
const UP = [0, 1] as const;
const DOWN = [0, -1] as const;

/** + (or =, its unshifted key) zooms in: 1; − zooms out: −1; other keys 0. */
export function zoomOf(key: string): -1 | 0 | 1 {
  if (key === '+' || key === '=') return 1;
  if (key === '-' || key === '−' || key === '_') return -1;
  return 0;
}

/** An arrow as one signed amount, as a slider reads it: → and ↑ increase (+1), ← and ↓ decrease (−1). */
export const arrowAmount = (dx: number, dy: number): number => Math.sign(dx + dy);

/** How far one arrow press turns an angle, degrees: → and ↑ counterclockwise (the angle grows). */
export const turnDeg = (dx: number, dy: number, fine: boolean): number => arrowAmount(dx, dy) * (fine ? FINE_TURN_DEG : TURN_DEG);

/** (x, y) turned by `deg` degrees about (cx, cy), into `out`. */
export function turnPoint(x: number, y: number, deg: number, out: number[], cx = 0, cy = 0): number[] {
  const a = (deg * Math.PI) / 180;
  const c = Math.cos(a);
  const s = Math.sin(a);
  const dx = x - cx;
  const dy = y - cy;
  out[0] = cx + c * dx - s * dy;
  out[1] = cy + s * dx + c * dy;
  return out;
}

/**
 * The point of the sphere (`center`, `radius`) `angle` radians from `p`'s direction along the great
 * circle that heads towards `dir` (the camera's right or up, as the arrow says): the tip moves that
 * way on the screen by exactly one step wherever it is (turning about the camera's up axis would
 * stall at its poles). Where `dir` points straight out of the sphere at `p` (the tip on the rim,
 * pushed outwards) it heads towards `away` instead (the camera's forward: over the rim to the back).
 * Into `out`; `scratch` is used on the way. Pure.
 */
export function stepOnSphere(
  p: Vector3,
  center: Vector3,
  radius: number,
  dir: Vector3,
  away: Vector3,
  angle: number,
  out: Vector3,
  scratch: Vector3,
): Vector3 {
  const r = out.copy(p).sub(center).length();
  if (r < 1e-12) return out.copy(p);
  out.multiplyScalar(1 / r); // the unit radius at p
  if (!tangentPart(dir, out, scratch) && !tangentPart(away, out, scratch)) return out.copy(p);
  // p on the great circle through the radius and the tangent, `angle` further along it.
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  return out
    .multiplyScalar(c * radius)
    .addScaledVector(scratch, s * radius)
    .add(center);
}

/**
 * A point moved in the plane through `p` with unit normal `normal` by `step` along `dir` laid into
 * the plane (the screen's direction, seen on the plane); where the plane is seen edge-on along
 * `dir`, along `away` laid into it. Into `out`. Pure.
 */
export function stepOnPlane(p: Vector3, normal: Vector3, dir: Vector3, away: Vector3, step: number, out: Vector3): Vector3 {
  if (!tangentPart(dir, normal, out)) tangentPart(away, normal, out);
  return out.multiplyScalar(step).add(p);
}

/** The unit part of `v` across the unit vector `n` into `out`; false when there is next to none. */
function tangentPart(v: Vector3, n: Vector3, out: Vector3): boolean {
  out.copy(v).addScaledVector(n, -v.dot(n));
  const len = out.length();
  if (len < 1e-6) {
    out.set(0, 0, 0);
    return false;
  }
  out.multiplyScalar(1 / len);
  return true;
}
