// State → what `hypersphere` draws (issue 26; @slide quat-hypersphere, quat-double-cover, quat-short-path, quat-left-right, belt-trick):
// the unit quaternion q (from axis and θ, or typed as "w, x, y, z"), its stereographic projection from
// −1 (src/math stereo: (x, y, z)/(1 + w)), the warm-ups (the unit circle onto a line, S² onto a plane),
// the slerp/nlerp arcs between sphere-paths' keys, the orbits of left and right multiplication, and
// the belt trick's ribbon frames. Pure: tested without a browser; every number comes from src/math.
import {
  complex,
  quat,
  rotationVector,
  stereo,
  toDegrees,
  toRadians,
  vec,
  type Complex,
  type Quat,
  type Vec2,
  type Vec3,
} from '../../math';
import { tr } from '../../i18n/text';

/** What the logic reads of the scene's state. */
export interface HyperInput {
  /** Degrees, −720…720. */
  readonly theta: number;
  /** Any length: normalised (a zero axis: no rotation). */
  readonly axis: Vec3;
  /** A typed q, "w, x, y, z" (empty: axis and θ). */
  readonly q: string;
}

/** The current rotation as the scene shows it. */
export interface QReading {
  /** The unit quaternion. */
  readonly q: Quat;
  /** θ in degrees: the slider's, or 2·atan2(|v|, w) ∈ [0°, 360°] of a typed q. */
  readonly theta: number;
  /** The unit axis r̂ ([0, 0, 0] when there is none: a zero axis, or q = ±1). */
  readonly axis: Vec3;
  /** q's projection (x, y, z)/(1 + w); null at −1 (infinity). */
  readonly projected: Vec3 | null;
  /** True when q comes from the typed text. */
  readonly typed: boolean;
  /** What was wrong with the input and what was done instead ('' when nothing). */
  readonly note: string;
}

/** World units per unit of the projection: the unit sphere (w = 0) is this wide. */
export const SCALE = 1.5;

/** Where the drawing stops: points farther out (world units of the projection) are drawn at this radius or not at all. */
export const DRAW_LIMIT = 4;

/** The typed q: four finite numbers separated by commas or spaces (parentheses allowed); null when empty; a string when unreadable. */
export function parseQuat(text: string): Quat | null | string {
  const t = text.trim().replace(/^\(|\)$/g, '');
  if (t === '') return null;
  const parts = t.split(/[\s,;]+/).filter((p) => p !== '');
  const nums = parts.map((p) => Number(p.replace('−', '-')));
  if (parts.length !== 4 || !nums.every(Number.isFinite))
    return tr(
      `"${text.trim().slice(0, 24)}" 를 읽을 수 없습니다: w, x, y, z 네 수를 쉼표로 구분해 쓰세요. 축과 θ 를 씁니다.`,
      `Cannot read "${text.trim().slice(0, 24)}": type four numbers w, x, y, z separated by commas. Using the axis and θ.`,
    );
  return quat.create(nums[0], nums[1], nums[2], nums[3]);
}

/** A direction, or [0, 0, 0] for the zero vector. */
const unitOrZero = (v: Vec3): Vec3 => (vec.length(v) === 0 ? [0, 0, 0] : vec.normalize(v));

/** The current q: the typed one (normalised, with a note when it was not unit or zero), else fromAxisAngle(axis, θ). */
export function currentQuat(s: HyperInput): QReading {
  const typed = parseQuat(s.q);
  let note = typeof typed === 'string' ? typed : '';
  if (typed !== null && typeof typed !== 'string') {
    const n = quat.norm(typed);
    if (n === 0)
      note = tr(
        '$q = 0$ 은 길이가 0 이라 방향이 없습니다: 항등 사원수 $q = 1$ 을 씁니다.',
        '$q = 0$ has length 0 and no direction: using the identity quaternion $q = 1$.',
      );
    else if (Math.abs(n - 1) > 1e-9)
      note = tr(
        `$|q| = ${fmtNorm(n)} \\ne 1$: $q/|q|$ 로 정규화했습니다 (단위 사원수만 회전).`,
        `$|q| = ${fmtNorm(n)} \\ne 1$: normalized to $q/|q|$ (only unit quaternions are rotations).`,
      );
    const q = quat.normalize(typed);
    const { axis, angle } = quat.toAxisAngle(q);
    const hasAxis = q.x !== 0 || q.y !== 0 || q.z !== 0;
    return { q, theta: toDegrees(angle), axis: hasAxis ? axis : [0, 0, 0], projected: stereo.projectS3(q), typed: true, note };
  }
  const axis = unitOrZero(s.axis);
  if (axis[0] === 0 && axis[1] === 0 && axis[2] === 0)
    note = tr(
      '축의 길이가 0 입니다: 축을 정할 수 없어 $q = 1$ (회전 없음) 을 씁니다.',
      'The axis has length 0: with no axis to turn about, using $q = 1$ (no rotation).',
    );
  const q = quat.fromAxisAngle(s.axis, toRadians(s.theta));
  return { q, theta: s.theta, axis, projected: stereo.projectS3(q), typed: false, note };
}

/** |q| for the note: three decimals, or a power of ten for tiny and huge lengths. */
function fmtNorm(n: number): string {
  if (n >= 1e-3 && n < 1e6) return n.toFixed(3);
  const [m, e] = n.toExponential(2).split('e');
  return `${m} \\times 10^{${Number(e)}}`;
}

/** `p` (projection units) as drawn, scaled by `scale`: beyond DRAW_LIMIT it is pulled in to that radius along its direction; null stays null. */
export function drawnPoint(p: Vec3 | null, scale: number): Vec3 | null {
  if (p === null) return null;
  const len = vec.length(p) * scale;
  if (!Number.isFinite(len)) return null;
  const k = len > DRAW_LIMIT ? (DRAW_LIMIT / len) * scale : scale;
  return [p[0] * k, p[1] * k, p[2] * k];
}

/** q's projected point on the line of its axis for every θ' from 0 to θ (the double cover's trail), `n + 1` points. */
export function trail(axis: Vec3, thetaDeg: number, n: number): (Vec3 | null)[] {
  return Array.from({ length: n + 1 }, (_, i) => stereo.projectS3(quat.fromAxisAngle(axis, toRadians((thetaDeg * i) / n))));
}

// ---- warm-ups ------------------------------------------------------------------------------

/** The circle warm-up at θ: z = cos θ/2 + i sin θ/2 (the half angle, as in the chapter-7 half-angle slide) and its point tan(θ/4) on the line. */
export function circleWarmup(thetaDeg: number): { z: Complex; t: number | null } {
  const z = complex.fromAngle(toRadians(thetaDeg) / 2);
  return { z, t: stereo.projectCircle(z) };
}

/** The S² warm-up at θ about the axis's (x, y) direction: p = [cos θ/2, sin θ/2·(a, b)] (w first) and its point on the plane. */
export function sphereWarmup(thetaDeg: number, axis: Vec3): { p: Vec3; dir: Vec2; plane: Vec2 | null } {
  const l = Math.hypot(axis[0], axis[1]);
  const dir: Vec2 = l > 0 ? [axis[0] / l, axis[1] / l] : [1, 0];
  const h = toRadians(thetaDeg) / 2;
  const p: Vec3 = [Math.cos(h), Math.sin(h) * dir[0], Math.sin(h) * dir[1]];
  return { p, dir, plane: stereo.projectS2(p) };
}

// ---- paths ---------------------------------------------------------------------------------

/** What the paths view reads: sphere-paths' first two keys (rotation vectors in degrees), t and the long way. */
export interface PathsInput {
  readonly k0: Vec3;
  readonly k1: Vec3;
  readonly t: number;
  readonly long: boolean;
}

/** The two keys as unit quaternions, the second on the first's hemisphere (the short way), or its negation (the long way). */
export function pathKeys(s: PathsInput): [Quat, Quat] {
  const a = rotationVector.toQuat([toRadians(s.k0[0]), toRadians(s.k0[1]), toRadians(s.k0[2])]);
  let b = rotationVector.toQuat([toRadians(s.k1[0]), toRadians(s.k1[1]), toRadians(s.k1[2])]);
  if (quat.dot(a, b) < 0) b = quat.negate(b);
  return [a, s.long ? quat.negate(b) : b];
}

/** slerp and nlerp at t between the keys as given (no flip: the long way stays long). */
export const slerpAt = (a: Quat, b: Quat, t: number): Quat => quat.slerpNoFlip(a, b, t);
/** nlerp at t: the same great-circle arc as slerp, at uneven speed. */
export const nlerpAt = (a: Quat, b: Quat, t: number): Quat => quat.normalize(quat.lerp(a, b, t));

/** `n + 1` points of f(t), t = 0 … 1. */
export function sampled(f: (t: number) => Quat, n: number): Quat[] {
  return Array.from({ length: n + 1 }, (_, i) => f(i / n));
}

/** The whole great circle through a and b (`n` points, a closed loop); empty when a = ±b (no plane). */
export function greatCircle(a: Quat, b: Quat, n: number): Quat[] {
  const d = quat.dot(a, b);
  const perp = quat.sub(b, quat.scale(a, d));
  if (quat.norm(perp) < 1e-9) return [];
  const u = quat.normalize(perp);
  return Array.from({ length: n }, (_, i) => {
    const phi = (2 * Math.PI * i) / n;
    return quat.add(quat.scale(a, Math.cos(phi)), quat.scale(u, Math.sin(phi)));
  });
}

/** The angle slerp turns through between the keys, degrees: twice the 4D angle (360° − the short way's on the long way). */
export function turnAngle(a: Quat, b: Quat): number {
  return toDegrees(4 * Math.atan2(vecLen4(quat.sub(a, b)), vecLen4(quat.add(a, b))));
}
const vecLen4 = (q: Quat) => Math.hypot(q.w, q.x, q.y, q.z);

// ---- left and right multiplication ---------------------------------------------------------------

/** The points of S³ that the multiplication view moves: i, j, k and four points off the unit sphere (w ≠ 0). */
export const ORBIT_POINTS: readonly Quat[] = [
  quat.create(0, 1, 0, 0),
  quat.create(0, 0, 1, 0),
  quat.create(0, 0, 0, 1),
  quat.normalize(quat.create(1, 1, 1, 0)),
  quat.normalize(quat.create(1, -1, 0, 1)),
  quat.normalize(quat.create(-0.5, 0, 1, 1)),
  quat.normalize(quat.create(0.5, 1, -1, -1)),
];

export type Side = 'left' | 'right';

/** p·q (left: p after q, about the world's axes) or q·p (right: p first, about q's own axes). */
export const multiplied = (side: Side, p: Quat, q: Quat): Quat => (side === 'left' ? quat.mul(p, q) : quat.mul(q, p));

/** The orbit of q under side-multiplication by p(φ) = fromAxisAngle(axis, φ), φ over 0 … 720° (`n` points, a closed loop: a circle). */
export function orbit(side: Side, axis: Vec3, q: Quat, n: number): Quat[] {
  return Array.from({ length: n }, (_, i) => multiplied(side, quat.fromAxisAngle(axis, (4 * Math.PI * i) / n), q));
}

// ---- the belt trick ------------------------------------------------------------------------

export type BeltPhase = 'twist' | 'untwist-720' | 'try-360';

/** Which belt animation θ allows: at ±720° the ribbon can be undone, at ±360° only turned into the opposite twist. */
export function beltPhase(thetaDeg: number): BeltPhase {
  const a = Math.abs(thetaDeg);
  return a === 720 ? 'untwist-720' : a === 360 ? 'try-360' : 'twist';
}

/**
 * The ribbon's frame at s ∈ [0, 1] (0 at the wall, 1 at the box) for θ about the axis, and u ∈ [0, 1]
 * of the "풀기" animation. Without it the frames are the quaternion path fromAxisAngle(r̂, θ·s). At
 * ±720° the path is deformed by q_u(s) = fromAxisAngle(n(u), ±360°·s) · fromAxisAngle(r̂, ±360°·s),
 * n(u) the axis r̂ turned through 180°·u towards a perpendicular: u = 0 is the 720° twist, u = 1 is
 * (−r̂ turn)(r̂ turn) = 1 everywhere, flat; the box's end stays (−1)(−1) = 1 all along. At ±360° the
 * same deformation of a single turn, fromAxisAngle(n(u), ±360°·s), ends at −1 whatever u: the twist only
 * flips to the opposite one (u = 1) and never flattens. A zero axis reads as z.
 */
export function ribbonFrame(thetaDeg: number, axis: Vec3, u: number, s: number): Quat {
  const r = vec.length(axis) === 0 ? ([0, 0, 1] as Vec3) : vec.normalize(axis);
  const phase = beltPhase(thetaDeg);
  if (phase === 'twist' || u <= 0) return quat.fromAxisAngle(r, toRadians(thetaDeg) * s);
  const sign = thetaDeg < 0 ? -1 : 1;
  const alpha = Math.PI * Math.min(1, u);
  const n = vec.add(vec.scale(r, Math.cos(alpha)), vec.scale(vec.orthogonal(r), Math.sin(alpha)));
  const turn = quat.fromAxisAngle(n, sign * 2 * Math.PI * s);
  return phase === 'try-360' ? turn : quat.mul(turn, quat.fromAxisAngle(r, sign * 2 * Math.PI * s));
}

/** The ribbon's frames at `n + 1` points s = 0 … 1. */
export function ribbonFrames(thetaDeg: number, axis: Vec3, u: number, n: number): Quat[] {
  return Array.from({ length: n + 1 }, (_, i) => ribbonFrame(thetaDeg, axis, u, i / n));
}

/**
 * How far the ribbon is from flat: the largest angle (degrees) any of its frames turns away from
 * the wall's (0 when flat). A rotation angle, so q and −q read the same.
 */
export function ribbonTwist(frames: readonly Quat[]): number {
  let m = 0;
  for (const f of frames) m = Math.max(m, toDegrees(quat.angleBetween(f, quat.identity())));
  return m;
}
