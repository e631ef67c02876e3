// State → what the `spline-paths` scene draws: @slide splines. Keyframe positions
// joined by a polyline (linear), a Hermite spline (explicit tangents), one Bézier curve over all
// control points, a uniform cubic B-spline and a Catmull-Rom spline (math/spline), with a box moving
// along at global t ∈ [0, 1], oriented by piecewise slerp or by squad of the keyframe orientations.
// Speed |dp/dt| comes from the math module's derivatives, angular speed from the orientation curve,
// so the plots show linear interpolation's (and piecewise slerp's) kinks. Pure: tested without a browser.
import { euler, mat4, quat, spline, toDegrees, toRadians, vec, type Mat4, type Quat, type Vec3 } from '../../math';
import { SCENES } from '../catalog';

export type CurveKind = 'linear' | 'hermite' | 'bezier' | 'bspline' | 'catmull-rom';
export const CURVES: readonly CurveKind[] = ['linear', 'hermite', 'bezier', 'bspline', 'catmull-rom'];
export type OrientKind = 'slerp' | 'squad';

const PARAMS = SCENES['spline-paths'].params;
/** Five keyframe positions (the catalog's default of `points`): uneven segments, zig-zag, so the polyline's kinks and speed jumps show. */
export const DEFAULT_POINTS: readonly Vec3[] = PARAMS.points.default;
/** Hermite tangents (d p/du per segment; the catalog's default of `tangents`): all along +x, unlike Catmull-Rom's automatic ones. */
export const DEFAULT_TANGENTS: readonly Vec3[] = PARAMS.tangents.default;
/** Keyframe orientations as x-y-z Euler angles (degrees): a turn about y with some tilt. */
export const KEY_EULER_DEG: readonly Vec3[] = [
  [0, 0, 0],
  [0, 80, 0],
  [50, 140, 0],
  [0, 200, -40],
  [0, 270, 0],
];
export const KEY_QUATS: readonly Quat[] = KEY_EULER_DEG.map((e) =>
  euler.toQuat([toRadians(e[0]), toRadians(e[1]), toRadians(e[2])], 'XYZ', 'euler'),
);

/** Bounds for dragged points (world units): the catalog's range of `points`. */
export const BOUNDS = {
  x: [PARAMS.points.min[0], PARAMS.points.max[0]],
  y: [PARAMS.points.min[1], PARAMS.points.max[1]],
  z: [PARAMS.points.min[2], PARAMS.points.max[2]],
} as const;
export const CURVE_SAMPLES = 160;
export const PLOT_SAMPLES = 200;

const clamp = (x: number, lo: number, hi: number) => (Number.isFinite(x) ? Math.min(hi, Math.max(lo, x)) : (lo + hi) / 2);
const clamp01 = (x: number) => clamp(x, 0, 1);

/** A dragged point kept inside BOUNDS (non-finite components go to the middle). */
export function clampPoint(p: Vec3): Vec3 {
  return [clamp(p[0], BOUNDS.x[0], BOUNDS.x[1]), clamp(p[1], BOUNDS.y[0], BOUNDS.y[1]), clamp(p[2], BOUNDS.z[0], BOUNDS.z[1])];
}

/** Hermite spline through the points with explicit tangents, global t over points.length − 1 segments. */
export function hermiteCurve(points: readonly Vec3[], tangents: readonly Vec3[], t: number): Vec3 {
  if (points.length === 0) return [0, 0, 0];
  if (points.length === 1) return points[0];
  const { index: i, u } = spline.segmentAt(points.length - 1, t);
  return spline.hermite(points[i], tangents[i], points[i + 1], tangents[i + 1], u);
}

/** d/dt of hermiteCurve (the segment's d/du times the number of segments). */
export function hermiteCurveDerivative(points: readonly Vec3[], tangents: readonly Vec3[], t: number): Vec3 {
  if (points.length < 2) return [0, 0, 0];
  const n = points.length - 1;
  const { index: i, u } = spline.segmentAt(n, t);
  return vec.scale(spline.hermiteTangent(points[i], tangents[i], points[i + 1], tangents[i + 1], u), n);
}

type CurveFn = (points: readonly Vec3[], tangents: readonly Vec3[], t: number) => Vec3;

/** Each curve's position and velocity dp/dt at global t (velocities from the math module's derivatives). */
const CURVE_FNS: Record<CurveKind, { readonly at: CurveFn; readonly velocity: CurveFn }> = {
  linear: { at: (p, _m, t) => spline.linear(p, t), velocity: (p, _m, t) => spline.linearDerivative(p, t) },
  hermite: { at: hermiteCurve, velocity: hermiteCurveDerivative },
  bezier: { at: (p, _m, t) => spline.bezier(p, t), velocity: (p, _m, t) => spline.bezierDerivative(p, t) },
  bspline: { at: (p, _m, t) => spline.bsplineUniform(p, t), velocity: (p, _m, t) => spline.bsplineUniformDerivative(p, t) },
  'catmull-rom': { at: (p, _m, t) => spline.catmullRom(p, t), velocity: (p, _m, t) => spline.catmullRomDerivative(p, t) },
};

/** Position on the chosen curve at global t ∈ [0, 1]. */
export const position = (kind: CurveKind, points: readonly Vec3[], tangents: readonly Vec3[], t: number): Vec3 =>
  CURVE_FNS[kind].at(points, tangents, clamp01(t));

/** Velocity dp/dt on the chosen curve. */
export const velocity = (kind: CurveKind, points: readonly Vec3[], tangents: readonly Vec3[], t: number): Vec3 =>
  CURVE_FNS[kind].velocity(points, tangents, clamp01(t));

/** Global t of the joints between polynomial pieces (where kinks can be): none for the single Bézier. */
export function joints(kind: CurveKind, count: number): number[] {
  const segments = kind === 'bezier' ? 1 : kind === 'bspline' ? Math.max(1, count - 3) : Math.max(1, count - 1);
  const out: number[] = [];
  for (let i = 1; i < segments; i++) out.push(i / segments);
  return out;
}

/** Orientation at global t: piecewise slerp or squad through the keyframe orientations. */
export function orientation(kind: OrientKind, keys: readonly Quat[], t: number): Quat {
  return kind === 'squad' ? quat.squadCurve(keys, clamp01(t)) : quat.slerpCurve(keys, clamp01(t));
}

const H = 1e-4;

/** Which side of a key (or joint) a value is taken from: piecewise curves have two values there. */
export type Side = 'before' | 'after';

/**
 * Angular speed |ω| in degrees per unit t: a difference of the orientation curve over a step that
 * stays inside one piece between keys — the piece after t (default) or before it. At a key of
 * piecewise slerp the two sides differ; a step across the key would blend them into a false notch.
 */
export function angularSpeed(kind: OrientKind, keys: readonly Quat[], t: number, side: Side = 'after'): number {
  const n = Math.max(1, keys.length - 1);
  const tc = clamp01(t);
  const x = tc * n;
  const i = Math.min(n - 1, Math.max(0, side === 'before' ? Math.ceil(x) - 1 : Math.floor(x)));
  const a = Math.min(Math.max(tc - H / 2, i / n), (i + 1) / n - H);
  return toDegrees(quat.angleBetween(orientation(kind, keys, a), orientation(kind, keys, a + H))) / H;
}

export interface JointKink {
  readonly t: number;
  /** Angle between the velocity just before and just after the joint (degrees). */
  readonly turnDeg: number;
  /** |v⁺| − |v⁻|. */
  readonly speedJump: number;
}

/** Velocity direction and speed jumps at the joints (0 for C¹ curves). */
export function kinks(kind: CurveKind, points: readonly Vec3[], tangents: readonly Vec3[]): JointKink[] {
  const e = 1e-7;
  return joints(kind, points.length).map((t) => {
    const before = velocity(kind, points, tangents, t - e);
    const after = velocity(kind, points, tangents, t + e);
    return { t, turnDeg: toDegrees(vec.angleBetween(before, after)), speedJump: vec.length(after) - vec.length(before) };
  });
}

/** Kinks at the orientation keys for piecewise slerp vs squad: the jump in angular speed at each inner key (deg per unit t). */
export function angularSpeedJumps(kind: OrientKind, keys: readonly Quat[]): number[] {
  return innerKeys(keys.length).map((tk) => angularSpeed(kind, keys, tk, 'after') - angularSpeed(kind, keys, tk, 'before'));
}

/** The curve sampled for drawing: CURVE_SAMPLES + 1 points. */
export function sampleCurve(kind: CurveKind, points: readonly Vec3[], tangents: readonly Vec3[], samples = CURVE_SAMPLES): Vec3[] {
  const out: Vec3[] = [];
  for (let i = 0; i <= samples; i++) out.push(position(kind, points, tangents, i / samples));
  return out;
}

/** Global t of the inner keys of `count` keyframes (where piecewise slerp kinks). */
export const innerKeys = (count: number): number[] => Array.from({ length: Math.max(0, count - 2) }, (_, i) => (i + 1) / (count - 1));

/** dp/dt just before or just after t (they differ at a joint where the curve kinks). */
function velocityAt(kind: CurveKind, points: readonly Vec3[], tangents: readonly Vec3[], t: number, side: Side): Vec3 {
  const e = 1e-9;
  return velocity(kind, points, tangents, side === 'before' ? Math.max(0, t - e) : Math.min(1, t + e));
}

export interface SpeedProfile {
  /** The sample's t: i / PLOT_SAMPLES, and every joint and key twice (its before and after values), sorted. */
  readonly t: readonly number[];
  /** |dp/dt| at each t. */
  readonly speed: readonly number[];
  readonly maxSpeed: number;
  /** |ω| (degrees per unit t) at the same t. */
  readonly angular: readonly number[];
  readonly maxAngular: number;
}

export function speedProfile(
  kind: CurveKind,
  points: readonly Vec3[],
  tangents: readonly Vec3[],
  orient: OrientKind,
  keys: readonly Quat[] = KEY_QUATS,
  samples = PLOT_SAMPLES,
): SpeedProfile {
  const breaks = new Set([...joints(kind, points.length), ...innerKeys(keys.length)]);
  const ts = [...new Set([...Array.from({ length: samples + 1 }, (_, i) => i / samples), ...breaks])].sort((a, b) => a - b);
  const t: number[] = [];
  const speed: number[] = [];
  const angular: number[] = [];
  const push = (x: number, side: Side) => {
    t.push(x);
    speed.push(vec.length(velocityAt(kind, points, tangents, x, side)));
    angular.push(angularSpeed(orient, keys, x, side));
  };
  for (const x of ts) {
    if (breaks.has(x)) push(x, 'before');
    push(x, x === 1 ? 'before' : 'after');
  }
  return { t, speed, maxSpeed: Math.max(...speed), angular, maxAngular: Math.max(...angular) };
}

export interface Pose {
  readonly t: number;
  readonly position: Vec3;
  readonly velocity: Vec3;
  /** |dp/dt| at t, and just before t: they differ at a joint where the curve kinks (linear). */
  readonly speed: number;
  readonly speedBefore: number;
  readonly orientation: Quat;
  /** |ω| at t (from the piece after t), and from the piece before t: they differ at a key of piecewise slerp. */
  readonly angularSpeed: number;
  readonly angularSpeedBefore: number;
  readonly matrix: Mat4;
}

/** The moving box at global t. */
export function pose(
  kind: CurveKind,
  orient: OrientKind,
  points: readonly Vec3[],
  tangents: readonly Vec3[],
  t: number,
  keys: readonly Quat[] = KEY_QUATS,
): Pose {
  const tc = clamp01(t);
  const p = position(kind, points, tangents, tc);
  const v = velocity(kind, points, tangents, tc);
  const q = orientation(orient, keys, tc);
  return {
    t: tc,
    position: p,
    velocity: v,
    speed: vec.length(v),
    speedBefore: vec.length(velocityAt(kind, points, tangents, tc, tc === 0 ? 'after' : 'before')),
    orientation: q,
    angularSpeed: angularSpeed(orient, keys, tc, tc === 1 ? 'before' : 'after'),
    angularSpeedBefore: angularSpeed(orient, keys, tc, tc === 0 ? 'after' : 'before'),
    matrix: mat4.fromOrientationAndPos(q, p),
  };
}

/** Whether the curve passes through the keyframe positions (Hermite, Catmull-Rom, linear) or only near them. */
export function interpolates(kind: CurveKind): boolean {
  return kind === 'linear' || kind === 'hermite' || kind === 'catmull-rom';
}
