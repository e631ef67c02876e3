// State → what the `quaternion-box` scene draws (@slide unit-quaternion, quat-negation, quat-to-matrix;
// cyclone's Mover): a unit quaternion from axis + angle, its 4×4
// matrix (setOrientationAndPos done right), q vs −q, and a vector p turned by q p q⁻¹. Pure.
import { mat4, quat, toRadians, vec, type Mat4, type Quat, type Vec3 } from '../../math';
import { tr } from '../../i18n/text';

export interface QuaternionBoxState {
  /** Degrees. */
  readonly angle: number;
  /** Any length; normalized by quat.fromAxisAngle. */
  readonly axis: Vec3;
  /** Show −q instead of q (the same rotation). */
  readonly negate: boolean;
}

/** Where the Mover's centre sits (its 3×3×3 box clears the ground at any orientation). */
export const BOX_POSITION: Vec3 = [0, 3, 0];
/** The vector turned by q p q⁻¹, drawn from the box's centre (long enough to poke out of the box). */
export const P: Vec3 = [2.5, 2.5, 0];

export interface QuaternionBoxModel {
  /** q = (cos θ/2, sin θ/2 r̂) from quat.fromAxisAngle. */
  readonly q: Quat;
  /** The quaternion in use: q, or −q when negated. */
  readonly shown: Quat;
  /**
   * −q as a rotation about −r̂: −q = (cos φ/2, sin φ/2·(−r̂)) with φ = 2π − θ for θ ≥ 0 and
   * φ = −2π − θ for θ < 0 (degrees, in the slider's range −360…360; 2π − θ would leave it).
   */
  readonly negAngle: number;
  /** Unit axis r̂ ((0, 0, 0) for a zero axis). */
  readonly rHat: Vec3;
  readonly zeroAxis: boolean;
  /** cos θ/2 and sin θ/2. */
  readonly cosHalf: number;
  readonly sinHalf: number;
  /** The Mover's transformMatrix: [R_q | position] from mat4.fromOrientationAndPos(shown, BOX_POSITION). */
  readonly m: Mat4;
  /** R_q(q) and R_q(−q) as 4×4 (quat.toMat4): equal entry by entry (every term is quadratic). */
  readonly mq: Mat4;
  readonly mNeg: Mat4;
  /** max |R_q(q) − R_q(−q)| entry: 0. */
  readonly negateDifference: number;
  /** p and p' = q p q⁻¹ (by quat.rotate), plus the slide's closed form (2w² − 1)p + 2(v·p)v + 2w(v × p). */
  readonly p: Vec3;
  readonly pRot: Vec3;
  readonly pRotClosedForm: Vec3;
  readonly note: string;
}

/** φ of −q about −r̂ for q of angle θ (degrees): 360 − θ, or −360 − θ for a negative θ. */
export function negatedAngle(theta: number): number {
  return (theta < 0 ? -360 : 360) - theta;
}

export function quaternionBoxModel(s: QuaternionBoxState): QuaternionBoxModel {
  const th = toRadians(s.angle);
  const zeroAxis = vec.length(s.axis) === 0;
  const q = quat.fromAxisAngle(s.axis, th);
  const shown = s.negate ? quat.negate(q) : q;
  const mq = quat.toMat4(q);
  const mNeg = quat.toMat4(quat.negate(q));
  let diff = 0;
  for (let i = 0; i < 16; i++) diff = Math.max(diff, Math.abs(mq[i] - mNeg[i]));
  return {
    q,
    shown,
    negAngle: negatedAngle(s.angle),
    rHat: zeroAxis ? [0, 0, 0] : vec.normalize(s.axis),
    zeroAxis,
    cosHalf: Math.cos(th / 2),
    sinHalf: Math.sin(th / 2),
    m: mat4.fromOrientationAndPos(shown, BOX_POSITION),
    mq,
    mNeg,
    negateDifference: diff,
    p: P,
    pRot: quat.rotate(shown, P),
    pRotClosedForm: quat.rotateClosedForm(shown, P),
    note: zeroAxis
      ? tr(
          '축의 길이가 0 입니다: 축을 정할 수 없어 항등 사원수 (1, 0, 0, 0) 를 씁니다 (회전 없음).',
          'The axis has length 0: with no axis to turn about, the identity quaternion (1, 0, 0, 0) is used (no rotation).',
        )
      : '',
  };
}
