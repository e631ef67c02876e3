// State → what the `quaternion-compose` scene draws: @slide compose-world-local
// (and @slide quat-compose): two boxes, one turned Y 45° then X 90° (q_x ⊗ q_y, the first
// rotation on the right), the other the reverse order (q_y ⊗ q_x), both about the fixed world axes.
// `progress` runs 0 → 2: 0 = identity, 1 = after the first rotation, 2 = after both; values in
// between turn the current rotation part of the way (the play button). Pure: tested without a browser.
import { mat4, quat, toDegrees, toRadians, type Mat4, type Quat, type Vec3 } from '../../math';

export const Y_DEG = 45;
export const X_DEG = 90;
export const AXIS_X: Vec3 = [1, 0, 0];
export const AXIS_Y: Vec3 = [0, 1, 0];
/** Where both boxes sit (their own centre; the rotations turn about the world axes through it). */
export const CENTER: Vec3 = [0, 2.8, 0];

/** The slides' two quaternions: q_y = 45° about y, q_x = 90° about x. */
export const Q_Y: Quat = quat.fromAxisAngle(AXIS_Y, toRadians(Y_DEG));
export const Q_X: Quat = quat.fromAxisAngle(AXIS_X, toRadians(X_DEG));

export type Axis = 'x' | 'y';

export interface Factor {
  readonly axis: Axis;
  /** Degrees turned so far (0 … 45 or 0 … 90). */
  readonly deg: number;
  /** The full angle of this step. */
  readonly fullDeg: number;
  readonly q: Quat;
}

export interface ComposeSide {
  /** Reads right to left: `order[0]` is applied first. */
  readonly order: readonly [Axis, Axis];
  /** The product so far: second ⊗ first (quat.mul(second, first)). */
  readonly q: Quat;
  readonly matrix: Mat4;
  /** The state before the step now being turned (for the ghost). */
  readonly before: Quat;
  readonly beforeMatrix: Mat4;
  readonly first: Factor;
  readonly second: Factor;
  /** The step that is turning or was turned last (null at progress 0). */
  readonly active: Factor | null;
}

export interface ComposeModel {
  readonly progress: number;
  /** Left: Y 45° first, then X 90°: q_x ⊗ q_y. */
  readonly yThenX: ComposeSide;
  /** Right: X 90° first, then Y 45°: q_y ⊗ q_x. */
  readonly xThenY: ComposeSide;
  /** Angle (degrees) of the rotation taking one box onto the other; 0 = same orientation. */
  readonly differenceDeg: number;
  readonly same: boolean;
}

const clamp01 = (x: number) => Math.min(1, Math.max(0, x));

function factor(axis: Axis, fraction: number): Factor {
  const fullDeg = axis === 'x' ? X_DEG : Y_DEG;
  const deg = fullDeg * clamp01(fraction);
  return { axis, deg, fullDeg, q: quat.fromAxisAngle(axis === 'x' ? AXIS_X : AXIS_Y, toRadians(deg)) };
}

function side(order: readonly [Axis, Axis], progress: number): ComposeSide {
  const p = Math.min(2, Math.max(0, Number.isFinite(progress) ? progress : 0));
  const first = factor(order[0], p);
  const second = factor(order[1], p - 1);
  const q = quat.mul(second.q, first.q);
  // The ghost: the state when the current step began.
  const before = p <= 1 ? quat.identity() : first.q;
  const active = p === 0 ? null : p <= 1 ? first : second;
  return {
    order,
    q,
    matrix: mat4.fromOrientationAndPos(q, CENTER),
    before,
    beforeMatrix: mat4.fromOrientationAndPos(before, CENTER),
    first,
    second,
    active,
  };
}

export function composeModel(progress: number): ComposeModel {
  const yThenX = side(['y', 'x'], progress);
  const xThenY = side(['x', 'y'], progress);
  const differenceDeg = toDegrees(quat.angleBetween(yThenX.q, xThenY.q));
  return {
    progress: Math.min(2, Math.max(0, Number.isFinite(progress) ? progress : 0)),
    yThenX,
    xThenY,
    differenceDeg,
    same: differenceDeg < 1e-6,
  };
}

/** The full products of the slide: q_x q_y (Y first) and q_y q_x (X first). */
export const Q_X_Q_Y: Quat = quat.mul(Q_X, Q_Y);
export const Q_Y_Q_X: Quat = quat.mul(Q_Y, Q_X);

/** Radius of the arc that shows the rotation being applied, around the box centre. */
export const ARC_RADIUS = 4.1;
export const ARC_POINTS = 41;

/**
 * The arc drawn for a step: `deg` degrees about the fixed `axis` through CENTER, starting from +z
 * (for y) or +y (for x), ARC_POINTS points, and the unit tangent at its end (for the arrowhead).
 */
export function stepArc(axis: Axis, deg: number): { readonly points: readonly Vec3[]; readonly endTangent: Vec3 } {
  const ax = axis === 'x' ? AXIS_X : AXIS_Y;
  const start: Vec3 = axis === 'x' ? [0, ARC_RADIUS, 0] : [0, 0, ARC_RADIUS];
  const points: Vec3[] = [];
  for (let i = 0; i < ARC_POINTS; i++) {
    const r = quat.rotate(quat.fromAxisAngle(ax, toRadians((deg * i) / (ARC_POINTS - 1))), start);
    points.push([r[0] + CENTER[0], r[1] + CENTER[1], r[2] + CENTER[2]]);
  }
  const end = quat.rotate(quat.fromAxisAngle(ax, toRadians(deg)), start);
  const s = deg < 0 ? -1 / ARC_RADIUS : 1 / ARC_RADIUS;
  // d/dθ of R(θ)·start is axis × (R(θ)·start).
  const tan: Vec3 = [(ax[1] * end[2] - ax[2] * end[1]) * s, (ax[2] * end[0] - ax[0] * end[2]) * s, (ax[0] * end[1] - ax[1] * end[0]) * s];
  return { points, endTangent: tan };
}
