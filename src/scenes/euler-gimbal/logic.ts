// State → what the `euler-gimbal` scene draws (@slide euler-angles, euler-vs-fixed, euler-fixed-conversion, gimbal-lock):
// three nested gimbal rings, the object's
// rotation matrix, the gimbal-lock state, and the ghost copy of the demos. Pure: src/math only.
//
// A gimbal realizes intrinsic (moving-axes) angles: the outer ring turns about a world axis, each
// inner ring about an axis carried by its parent. 'euler' angles (a0, a1, a2) in order o0 o1 o2
// use the rings o0 (outer), o1, o2 (inner). 'fixed' angles are the same rotation as 'euler'
// angles in the reversed order with reversed angles (euler.convertKind), so their outer ring turns
// by a2 about o2 and their inner ring by a0 about o0: the last fixed-axis turn is the outermost.
import { euler, mat3, toDegrees, toRadians, vec, type EulerKind, type EulerOrder, type Mat3, type Vec3 } from '../../math';
import { fmtSci } from '../kit/format';
import { tr } from '../../i18n/text';

export type GimbalDemo = 'none' | 'lock' | 'equivalence' | 'ghost';

export interface GimbalState {
  readonly order: EulerOrder;
  readonly kind: EulerKind;
  /** Degrees; angles[i] turns about order[i]. */
  readonly angles: Vec3;
  readonly demo: GimbalDemo;
}

export interface Ring {
  /** World basis axis the ring turns about in its parent's frame: 0 = x, 1 = y, 2 = z (its colour). */
  readonly axis: number;
  /** Which slider (a0, a1, a2) drives it. */
  readonly slider: number;
  readonly angleDeg: number;
  /** World orientation of the ring (and everything inside it). */
  readonly frame: Mat3;
  /** The axis it turns about, in world coordinates. */
  readonly axisWorld: Vec3;
}

export type LockLevel = 'free' | 'near' | 'locked';

export interface GimbalModel {
  /** R = euler.toMat3(angles, order, kind): the object's orientation. */
  readonly R: Mat3;
  /** Outer → inner. rings[2].frame equals R. */
  readonly rings: readonly [Ring, Ring, Ring];
  /** |cos a1| (Tait-Bryan) or |sin a1| (proper): 0 at gimbal lock. */
  readonly lockDistance: number;
  readonly lock: LockLevel;
  /** At (near) lock, the outer and inner ring axes are (nearly) parallel: +1 same sense, −1 opposite. */
  readonly lockSign: number;
  /** Angle between the outer and inner ring axes (degrees, 0…90, via the line they span). */
  readonly outerInnerAngle: number;
  /** Korean status line for the readout. */
  readonly lockNote: string;
  /** The ghost of the demo (null when the demo shows none). */
  readonly ghost: Ghost | null;
}

export interface Ghost {
  readonly angles: Vec3;
  readonly order: EulerOrder;
  readonly kind: EulerKind;
  readonly R: Mat3;
  /** max |R − R_ghost| entry. */
  readonly difference: number;
  /** True when the ghost is the same orientation (difference ≤ 1e-9). */
  readonly same: boolean;
}

/**
 * Lock level thresholds on lockDistance: 'near' within ~10° of the singularity, 'locked' at it up to
 * rounding (cos 90° = 6e−17): a₁ = 89.9999° (|cos a₁| = 1.7×10⁻⁶) is near, not locked.
 */
export const NEAR_LOCK = Math.sin(toRadians(10));
export const LOCKED = 1e-9;

const BASIS: readonly Vec3[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];
const AXIS_NAMES = ['x', 'y', 'z'];

/** The gimbal's order and angle (degrees) per ring, outer → inner, with the slider of each. */
export function gimbalSequence(
  order: EulerOrder,
  kind: EulerKind,
  angles: Vec3,
): { order: EulerOrder; angles: Vec3; sliders: readonly [number, number, number] } {
  if (kind === 'euler') return { order, angles, sliders: [0, 1, 2] };
  const c = euler.convertKind(angles, order, kind);
  return { order: c.order, angles: c.angles, sliders: [2, 1, 0] };
}

/**
 * Partial application for the step-through: angle i of `angles` scaled by clamp(t − i, 0, 1),
 * t in [0, 3]. The rotation applied first in time (angles[0], for either kind) moves first.
 */
export function partialAngles(angles: Vec3, t: number): Vec3 {
  const f = (i: number) => Math.min(1, Math.max(0, t - i));
  return [angles[0] * f(0), angles[1] * f(1), angles[2] * f(2)];
}

function maxDiff(a: Mat3, b: Mat3): number {
  let d = 0;
  for (let i = 0; i < 9; i++) d = Math.max(d, Math.abs(a[i] - b[i]));
  return d;
}

const rad = (v: Vec3): Vec3 => [toRadians(v[0]), toRadians(v[1]), toRadians(v[2])];

/** The ring frames of angles (degrees) in order/kind, outer → inner. */
export function ringsOf(order: EulerOrder, kind: EulerKind, angles: Vec3): [Ring, Ring, Ring] {
  const g = gimbalSequence(order, kind, angles);
  const ax = euler.axes(g.order);
  const a = rad(g.angles);
  const frames: Mat3[] = [
    euler.toMat3([a[0], 0, 0], g.order, 'euler'),
    euler.toMat3([a[0], a[1], 0], g.order, 'euler'),
    euler.toMat3(a, g.order, 'euler'),
  ];
  const parent = (k: number): Mat3 => (k === 0 ? mat3.identity() : frames[k - 1]);
  return [0, 1, 2].map((k) => ({
    axis: ax[k],
    slider: g.sliders[k],
    angleDeg: g.angles[k],
    frame: frames[k],
    axisWorld: mat3.apply(parent(k), BASIS[ax[k]]),
  })) as [Ring, Ring, Ring];
}

/** @slide gimbal-lock: the two angle triples of the equivalence demo (degrees). */
export const EQUIVALENCE: { readonly from: Vec3; readonly to: Vec3 } = { from: [90, 90, 90], to: [0, 90, 0] };

/** The ghost's angles for a demo: ghost = the other kind (converted); equivalence = EQUIVALENCE.to. */
export function ghostAngles(s: GimbalState): { angles: Vec3; order: EulerOrder; kind: EulerKind } | null {
  if (s.demo === 'ghost') return euler.convertKind(s.angles, s.order, s.kind);
  if (s.demo === 'equivalence') return { angles: EQUIVALENCE.to, order: s.order, kind: s.kind };
  return null;
}

/** The sliders' angles after `demo` is picked: a lock pose for 'lock', EQUIVALENCE.from for 'equivalence', else as they are. */
export function demoAngles(demo: GimbalDemo, order: EulerOrder, angles: Vec3): Vec3 {
  if (demo === 'lock') return lockPose(order, angles);
  if (demo === 'equivalence') return [...EQUIVALENCE.from];
  return angles;
}

/** Every order/kind pair (in euler.ORDERS order, Euler before Fixed) for which angles `a` and `b` (degrees) are one orientation. */
export function sameOrientationPairs(a: Vec3, b: Vec3): { order: EulerOrder; kind: EulerKind }[] {
  const kinds: EulerKind[] = ['euler', 'fixed'];
  return euler.ORDERS.flatMap((order) =>
    kinds
      .filter((kind) => maxDiff(euler.toMat3(rad(a), order, kind), euler.toMat3(rad(b), order, kind)) <= 1e-9)
      .map((kind) => ({ order, kind })),
  );
}

/** The lock pose of `order`: the middle angle at its singularity (90° Tait-Bryan, 0° proper). */
export function lockPose(order: EulerOrder, angles: Vec3): Vec3 {
  return [angles[0], euler.isProper(order) ? 0 : 90, angles[2]];
}

export function gimbalModel(s: GimbalState): GimbalModel {
  const R = euler.toMat3(rad(s.angles), s.order, s.kind);
  const rings = ringsOf(s.order, s.kind, s.angles);
  const d = euler.lockDistance(rad(s.angles), s.order);
  const lock: LockLevel = d <= LOCKED ? 'locked' : d <= NEAR_LOCK ? 'near' : 'free';
  const c = vec.dot(rings[0].axisWorld, rings[2].axisWorld);
  const lockSign = c >= 0 ? 1 : -1;
  const outerInnerAngle = toDegrees(Math.acos(Math.min(1, Math.abs(c))));
  const g = ghostAngles(s);
  let ghost: Ghost | null = null;
  if (g) {
    const Rg = euler.toMat3(rad(g.angles), g.order, g.kind);
    const difference = maxDiff(R, Rg);
    ghost = { ...g, R: Rg, difference, same: difference <= 1e-9 };
  }
  return { R, rings, lockDistance: d, lock, lockSign, outerInnerAngle, lockNote: lockNote(s, rings, d, lock, lockSign), ghost };
}

/** |cos a₁| or |sin a₁| as shown (TeX): three decimals, a small value near the lock in scientific notation (never "0.000" unless locked). */
export function lockMeasureText(d: number, lock: LockLevel): string {
  return lock === 'locked' || d >= 1e-3 ? d.toFixed(3) : fmtSci(d, true);
}

function lockNote(s: GimbalState, rings: readonly Ring[], d: number, lock: LockLevel, sign: number): string {
  const proper = euler.isProper(s.order);
  // The note is prose with inline TeX ($…$).
  const measure = `$${proper ? '|\\sin a_1|' : '|\\cos a_1|'} = ${lockMeasureText(d, lock)}$`;
  const singular = proper ? tr('$a_1 = 0^\\circ$ 또는 $180^\\circ$', '$a_1 = 0^\\circ$ or $180^\\circ$') : '$a_1 = \\pm 90^\\circ$';
  if (lock === 'free')
    return tr(`gimbal lock 아님 (${measure}; lock 은 ${singular}).`, `No gimbal lock (${measure}; the lock is at ${singular}).`);
  const outer = AXIS_NAMES[rings[0].axis];
  const inner = AXIS_NAMES[rings[2].axis];
  const i0 = `a_${rings[0].slider}`,
    i2 = `a_${rings[2].slider}`;
  const combo = sign > 0 ? `$${i0} + ${i2}$` : `$${i0} - ${i2}$`;
  if (lock === 'near')
    return tr(
      `gimbal lock 근접 (${measure}, lock 은 ${singular}): 바깥 링(${outer})과 안쪽 링(${inner})의 축이 거의 겹칩니다.`,
      `Near gimbal lock (${measure}, the lock is at ${singular}): the axes of the outer ring (${outer}) and the inner ring (${inner}) nearly coincide.`,
    );
  return tr(
    `gimbal lock (${measure}): 바깥 링(${outer})과 안쪽 링(${inner})의 축이 겹침 → $${i0}, ${i2}$ 가 같은 축으로 돌림 (${combo} 만 의미, 자유도 하나 잃음).`,
    `Gimbal lock (${measure}): the axes of the outer ring (${outer}) and the inner ring (${inner}) coincide → $${i0}, ${i2}$ turn about the same axis (only ${combo} matters: one degree of freedom is lost).`,
  );
}
