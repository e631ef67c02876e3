// State → what the `rotate-about-point` scene draws: @slide rotate-about-point, rotate-about-point-code, set-orientation-once.
// The cyclone code builds
//   m  = setOrientationAndPos((1, 0, 0, 0), (1.5, 0, 1.5))   — the translation T
//   m2 = setOrientationAndPos(c, (0, 0, 0)), c = θ about y    — the rotation R
// and draws the box with m2 * m = R·T: T first (the box's lower-left corner edge lands on the
// y axis), then R about the origin, so that corner stays put. "At once",
// setOrientationAndPos(c, (1.5, 0, 1.5)) = [R | t] = T·R: the box turns about its own centre,
// then moves. Same 3×3 block R; the translation columns differ: R t against t.
// Pure: tested without a browser.
import { mat4, quat, toRadians, type Mat4, type Quat, type Vec3 } from '../../math';

/** The slides' translation (1.5, 0, 1.5): half the 3×3×3 box, so its corner edge sits on the y axis. */
export const T: Vec3 = [1.5, 0, 1.5];
export const HALF = 1.5;
/** The box's "왼쪽 아래 꼭짓점" in its own coordinates: the vertical corner edge at x = z = −1.5 (shown at y = 0). */
export const CORNER_LOCAL: Vec3 = [-HALF, 0, -HALF];
export const AXIS: Vec3 = [0, 1, 0];

export interface RotateAboutPointModel {
  readonly angleDeg: number;
  readonly q: Quat;
  /** m: translation only. */
  readonly m: Mat4;
  /** m2: rotation only. */
  readonly m2: Mat4;
  /** m2 * m = R·T: translate, then rotate about the origin. */
  readonly composed: Mat4;
  /** setOrientationAndPos(c, t) = [R | t] = T·R: rotate about the box's own origin, then translate. */
  readonly atOnce: Mat4;
  /** cyclone's own Matrix4::setOrientationAndPos(c, t): the block is R(q)ᵀ (the erratum), for the note. */
  readonly cycloneAtOnce: Mat4;
  /** R t: the translation column of R·T. */
  readonly rotatedT: Vec3;
  /** Where the corner edge ends up (y = 0): under m (ghost), R·T and T·R. */
  readonly cornerGhost: Vec3;
  readonly cornerComposed: Vec3;
  readonly cornerAtOnce: Vec3;
  /** Box centres under m, R·T and T·R. */
  readonly centerGhost: Vec3;
  readonly centerComposed: Vec3;
  readonly centerAtOnce: Vec3;
  /** The arc the box centre sweeps under R·T (rotation about the origin), from t to R t. */
  readonly arcComposed: readonly Vec3[];
  /** The arc the corner edge sweeps under T·R (rotation about the box's own centre t), from the origin to its end. */
  readonly arcAtOnce: readonly Vec3[];
  /** True when the two results coincide (only when θ ≡ 0 mod 360°). */
  readonly same: boolean;
}

export const ARC_POINTS = 33;

export function rotateAboutPointModel(angleDeg: number): RotateAboutPointModel {
  const deg = Number.isFinite(angleDeg) ? angleDeg : 0;
  const theta = toRadians(deg);
  const q = quat.normalize(quat.fromAxisAngle(AXIS, theta)); // c.normalise(), as on the slide
  const m = mat4.fromOrientationAndPos(quat.identity(), T);
  const m2 = mat4.fromOrientationAndPos(q, [0, 0, 0]);
  const composed = mat4.mul(m2, m);
  const atOnce = mat4.fromOrientationAndPos(q, T);
  const arcComposed: Vec3[] = [];
  const arcAtOnce: Vec3[] = [];
  for (let i = 0; i < ARC_POINTS; i++) {
    const qi = quat.fromAxisAngle(AXIS, (theta * i) / (ARC_POINTS - 1));
    arcComposed.push(quat.rotate(qi, T));
    arcAtOnce.push(mat4.transformPoint(mat4.fromOrientationAndPos(qi, T), CORNER_LOCAL));
  }
  return {
    angleDeg: deg,
    q,
    m,
    m2,
    composed,
    atOnce,
    cycloneAtOnce: mat4.cycloneSetOrientationAndPos(q, T),
    rotatedT: mat4.transformDirection(m2, T),
    cornerGhost: mat4.transformPoint(m, CORNER_LOCAL),
    cornerComposed: mat4.transformPoint(composed, CORNER_LOCAL),
    cornerAtOnce: mat4.transformPoint(atOnce, CORNER_LOCAL),
    centerGhost: mat4.getTranslation(m),
    centerComposed: mat4.getTranslation(composed),
    centerAtOnce: mat4.getTranslation(atOnce),
    arcComposed,
    arcAtOnce,
    same: mat4.approxEqual(composed, atOnce, 1e-9),
  };
}
