// State → what the `slerp-movers` scene draws: @slide slerp-movers, slerp-movers-ui, slerp-movers-init exactly. Three Movers:
// A fixed (−45° about x, at (0, 1.5, 0)), C fixed (45° about (1, 1, 0), at (0, 10.5, 0)) and B
// between them: orientation slerp(A, C, v), position B = C·t + A(1 − t) (the slide's lerp hint),
// v = the slider of MyGlWindow::testValue. For comparison B can also be made by normalized lerp,
// by lerping the two matrices entrywise (not a rotation: the box shrinks and skews) or by lerping
// Euler angles. `flip: false` drops the "dot < 0 → use −q" rule; since A·C = 0.75 > 0 for the
// slide's values, `negate` offers −C (the same orientation as C) to make the dot product negative.
// Pure: tested without a browser.
import { euler, mat3, mat4, quat, toDegrees, toRadians, vec, type Mat3, type Mat4, type Quat, type Vec3 } from '../../math';

export type SlerpMode = 'slerp' | 'nlerp' | 'matrix-lerp' | 'euler-lerp';
export const MODES: readonly SlerpMode[] = ['slerp', 'nlerp', 'matrix-lerp', 'euler-lerp'];

export const A_AXIS: Vec3 = [1, 0, 0];
export const A_DEG = -45;
export const C_AXIS: Vec3 = [1, 1, 0];
export const C_DEG = 45;
export const A_POS: Vec3 = [0, 1.5, 0];
export const C_POS: Vec3 = [0, 10.5, 0];
/** The slides' initial orientations (cyclone's Quaternion(angle, axis) constructor normalizes the axis). */
export const A_Q: Quat = quat.fromAxisAngle(A_AXIS, toRadians(A_DEG));
export const C_Q: Quat = quat.fromAxisAngle(C_AXIS, toRadians(C_DEG));
/** Euler-lerp uses x-y-z Euler angles (moving axes): R = Rx(a0)·Ry(a1)·Rz(a2). */
export const EULER_ORDER = 'XYZ' as const;

export interface SlerpState {
  readonly t: number;
  readonly mode: SlerpMode;
  /** Apply the slides' rule: if A·C < 0, interpolate towards −C (the short way). */
  readonly flip: boolean;
  /** Use −C instead of C (same orientation, opposite 4D sign: A·(−C) < 0). */
  readonly negate: boolean;
}

export interface SlerpMoversModel {
  readonly t: number;
  readonly a: Quat;
  /** The C quaternion actually used (C or −C). */
  readonly c: Quat;
  readonly aMatrix: Mat4;
  readonly cMatrix: Mat4;
  readonly bPos: Vec3;
  /** B's 3×3 block (a rotation except in matrix-lerp mode) and its 4×4 transform. */
  readonly bRot: Mat3;
  readonly bMatrix: Mat4;
  /** B as a quaternion (quaternion modes; the nearest rotation's quaternion for matrix-lerp). */
  readonly bQuat: Quat | null;
  /** A·C (4D dot product) and whether the flip rule turned C into −C. */
  readonly dot: number;
  readonly flipped: boolean;
  /** Half-angle of the 4D arc actually travelled (radians, in [0, π]): α = acos(A·C') with C' = ±C. */
  readonly alpha: number;
  /** Total rotation from A to C along the path taken, degrees (2α): < 180° short way, > 180° long way. */
  readonly pathDeg: number;
  readonly longWay: boolean;
  /** Rotation angle from A to B and from B to C (degrees, each the short measure in [0, 180]). */
  readonly fromADeg: number;
  /** Rotation travelled from A along the 4D path (quaternion modes: 2·acos(A·B), up to 360°); else fromADeg. */
  readonly travelledDeg: number;
  /** For the comparison modes: angle between this B and slerp's B at the same t (degrees). */
  readonly vsSlerpDeg: number;
  /** Matrix-lerp diagnostics: det, column lengths, angle between the first two columns (degrees). */
  readonly det: number;
  readonly columnLengths: Vec3;
  readonly xyAngleDeg: number;
  readonly isRotation: boolean;
  /** Euler-lerp: the two angle triples and B's (degrees). */
  readonly eulerA: Vec3;
  readonly eulerC: Vec3;
  readonly eulerB: Vec3;
}

const clamp01 = (x: number) => (Number.isFinite(x) ? Math.min(1, Math.max(0, x)) : 0);
const column = (m: Mat3, c: number): Vec3 => [m[c], m[3 + c], m[6 + c]];

/** B's orientation as a quaternion in the quaternion modes (slerp / nlerp, with or without the flip). */
export function interpolateQuat(a: Quat, c: Quat, t: number, mode: 'slerp' | 'nlerp', flip: boolean): Quat {
  if (mode === 'slerp') return flip ? quat.slerp(a, c, t) : quat.slerpNoFlip(a, c, t);
  return flip ? quat.nlerp(a, c, t) : quat.normalize(quat.lerp(a, c, t));
}

export function slerpMoversModel(s: SlerpState): SlerpMoversModel {
  const t = clamp01(s.t);
  const a = A_Q;
  const c = s.negate ? quat.negate(C_Q) : C_Q;
  const dot = quat.dot(a, c);
  const flipped = s.flip && dot < 0;
  const dUsed = flipped ? -dot : dot;
  const alpha = Math.acos(Math.min(1, Math.max(-1, dUsed)));
  const pathDeg = toDegrees(2 * alpha);
  const bPos = vec.lerp(A_POS, C_POS, t); // B = C·t + A(1 − t)
  const ra = quat.toMat3(a);
  const rc = quat.toMat3(c);
  const slerpB = quat.slerp(a, c, t);
  const eulerA = euler.fromQuat(a, EULER_ORDER, 'euler');
  const eulerC = euler.fromQuat(c, EULER_ORDER, 'euler');
  let eulerB: Vec3 = vec.lerp(eulerA, eulerC, t);
  let bRot: Mat3;
  let bQuat: Quat | null;
  if (s.mode === 'matrix-lerp') {
    bRot = mat3.lerp(ra, rc, t);
    bQuat = null;
  } else if (s.mode === 'euler-lerp') {
    bRot = euler.toMat3(eulerB, EULER_ORDER, 'euler');
    bQuat = euler.toQuat(eulerB, EULER_ORDER, 'euler');
  } else {
    bQuat = interpolateQuat(a, c, t, s.mode, s.flip);
    bRot = quat.toMat3(bQuat);
  }
  if (s.mode !== 'euler-lerp') eulerB = euler.fromMat3(bRot, EULER_ORDER, 'euler');
  const cols = [column(bRot, 0), column(bRot, 1), column(bRot, 2)] as const;
  const qForAngles = bQuat ?? quat.fromMat3(bRot);
  return {
    t,
    a,
    c,
    aMatrix: mat4.fromOrientationAndPos(a, A_POS),
    cMatrix: mat4.fromOrientationAndPos(c, C_POS),
    bPos,
    bRot,
    bMatrix: mat4.fromMat3(bRot, bPos),
    bQuat,
    dot,
    flipped,
    alpha,
    pathDeg,
    longWay: pathDeg > 180 + 1e-9,
    fromADeg: toDegrees(quat.angleBetween(a, qForAngles)),
    travelledDeg:
      s.mode === 'slerp' || s.mode === 'nlerp'
        ? toDegrees(2 * Math.acos(Math.min(1, Math.max(-1, quat.dot(a, qForAngles)))))
        : toDegrees(quat.angleBetween(a, qForAngles)),
    vsSlerpDeg: toDegrees(quat.angleBetween(slerpB, qForAngles)),
    det: mat3.det(bRot),
    columnLengths: [vec.length(cols[0]), vec.length(cols[1]), vec.length(cols[2])],
    xyAngleDeg: toDegrees(vec.angleBetween(cols[0], cols[1])),
    isRotation: mat3.isRotation(bRot, 1e-9),
    eulerA: eulerA.map(toDegrees) as unknown as Vec3,
    eulerC: eulerC.map(toDegrees) as unknown as Vec3,
    eulerB: eulerB.map(toDegrees) as unknown as Vec3,
  };
}
