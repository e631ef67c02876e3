// State → what the `angle-2d` scene draws (@slide angle-2d, angle-concat, angle-lerp-setup, angle-range):
// a frame turned by θ then by φ (addition, commutative), and the
// interpolation pitfall: the naive (1 − t)θ + tφ from 30° to 390° spins a whole turn, the
// angles wrapped into [0°, 360°) do not, and the shortest way uses a difference in (−180°, 180°].
// Pure: degrees in and out, every number from src/math.
import { angle2d, mat2, toDegrees, toRadians, type Vec2 } from '../../math';

export type Angle2DMode = 'concat' | 'lerp';

export interface Angle2DState {
  /** Degrees. */
  readonly theta: number;
  readonly phi: number;
  readonly t: number;
  readonly mode: Angle2DMode;
  /** Also show the shortest-way interpolation. */
  readonly shortest: boolean;
}

export interface Angle2DModel {
  /** θ then φ and φ then θ (degrees, not wrapped). */
  readonly thetaThenPhi: number;
  readonly phiThenTheta: number;
  /** The same, wrapped into [0°, 360°). */
  readonly concatWrapped: number;
  /** Naive lerp (1 − t)θ + tφ, degrees. */
  readonly naive: number;
  /** θ and φ wrapped into [0°, 360°), and the lerp between them. */
  readonly wrapFrom: number;
  readonly wrapTo: number;
  readonly wrapped: number;
  /** θ + t·Δ with Δ = φ − θ wrapped into (−180°, 180°]. */
  readonly delta: number;
  readonly shortest: number;
  /** True when θ and φ are one orientation (equal after wrapping). */
  readonly sameOrientation: boolean;
  /** True when wrapping changed θ or φ (so the wrapped lerp differs from the naive one). */
  readonly wrapChanges: boolean;
}

const EPS = 1e-9;

export function angle2dModel(s: Angle2DState): Angle2DModel {
  const th = toRadians(s.theta),
    ph = toRadians(s.phi);
  const wf = angle2d.wrap(th),
    wt = angle2d.wrap(ph);
  const wrapFrom = toDegrees(wf),
    wrapTo = toDegrees(wt);
  const sameOrientation = Math.abs(angle2d.shortestDelta(th, ph)) < EPS;
  return {
    thetaThenPhi: toDegrees(angle2d.concat(th, ph)),
    phiThenTheta: toDegrees(angle2d.concat(ph, th)),
    concatWrapped: toDegrees(angle2d.wrap(angle2d.concat(th, ph))),
    naive: toDegrees(angle2d.lerp(th, ph, s.t)),
    wrapFrom,
    wrapTo,
    wrapped: toDegrees(angle2d.lerp(wf, wt, s.t)),
    delta: toDegrees(angle2d.shortestDelta(th, ph)),
    shortest: toDegrees(angle2d.lerpShortest(th, ph, s.t)),
    sameOrientation,
    wrapChanges: Math.abs(wrapFrom - s.theta) > EPS || Math.abs(wrapTo - s.phi) > EPS,
  };
}

/** The frame turned by `deg`: its x and y axes, the columns of R(θ) (@slide matrix-2d). */
export function frameAxes(deg: number): { readonly x: Vec2; readonly y: Vec2 } {
  const r = mat2.rotation(toRadians(deg));
  return { x: [r[0], r[2]], y: [r[1], r[3]] };
}

/**
 * The concatenation played as a path, s in [0, 2]: first s ∈ [0, 1] turns by the first angle,
 * then s ∈ [1, 2] by the second. Returns the angle (degrees) reached by "θ then φ" and by "φ then θ".
 */
export function concatPath(theta: number, phi: number, s: number): readonly [number, number] {
  const a = Math.min(1, Math.max(0, s)),
    b = Math.min(1, Math.max(0, s - 1));
  const th = toRadians(theta),
    ph = toRadians(phi);
  return [toDegrees(angle2d.concat(th * a, ph * b)), toDegrees(angle2d.concat(ph * a, th * b))];
}

/** Whole turns swept by an angle change of `sweepDeg` (for spacing the spiral trails). */
export function turns(sweepDeg: number): number {
  return Math.abs(sweepDeg) / 360;
}
