// The words the scenes' descriptions share (SceneParts.describe, each scene's describe.ts): numbers
// as kit/format writes them (a scene's DIGITS, no trailing zeros, a true minus, never NaN), tuples,
// axes by name and a rotation as its axis and angle, in this window's language. Pure: tested
// without a browser.
import { quat, toDegrees, type Quat, type Vec3 } from '../../math';
import { fmtAngle, fmtShort, SUPERSCRIPT } from './format';
import { tr } from '../../i18n/text';

/** A number with at most `digits` decimals: "0.707", "1", "−0.5". */
export const num = (x: number, digits: number): string => fmtShort(x, digits);

/** As num, but a huge number (from 10⁴ up: a point projected from near −1) as "1.23×10⁵". */
export function big(x: number, digits: number): string {
  if (!(Math.abs(x) >= 1e4) || !Number.isFinite(x)) return num(x, digits);
  const [m, e] = x.toExponential(2).split('e');
  return `${m.replace('-', '−')}×10${[...e].map((c) => SUPERSCRIPT[c] ?? (c === '+' ? '' : c)).join('')}`;
}

/** "(0.707, 0, −0.707)"; `bigs`: huge entries as powers of ten (big). */
export const tuple = (v: readonly number[], digits: number, bigs = false): string =>
  `(${v.map((x) => (bigs ? big(x, digits) : num(x, digits))).join(', ')})`;

/** A quaternion as (w, x, y, z). */
export const quatTuple = (q: Quat, digits: number): string => tuple([q.w, q.x, q.y, q.z], digits);

const AXES = ['x', 'y', 'z'] as const;

/** True when `axis` shows as the zero vector with `digits` decimals. */
const noAxis = (axis: Vec3, digits: number): boolean => axis.every((c) => num(c, digits) === '0');

/**
 * An axis as a student reads it: "y축", "−x축" for a world axis (as written with `digits`), else
 * "(0.577, 0.577, 0.577) 축". A zero vector is "축 없음". In English: "the y axis", "the −x axis",
 * "the axis (0.577, 0.577, 0.577)", "no axis".
 */
export function axisName(axis: Vec3, digits: number): string {
  const shown = axis.map((c) => num(c, digits));
  if (noAxis(axis, digits)) return tr('축 없음', 'no axis');
  const one = shown.findIndex((c) => c === '1' || c === '−1');
  if (one >= 0 && shown.every((c, i) => i === one || c === '0')) {
    const name = `${shown[one] === '−1' ? '−' : ''}${AXES[one]}`;
    return tr(`${name}축`, `the ${name} axis`);
  }
  return tr(`${tuple(axis, digits)} 축`, `the axis ${tuple(axis, digits)}`);
}

/** A rotation by axis and angle (degrees): "y축으로 90° 회전" ("90° about the y axis"); "회전 없음" ("no rotation") for 0° or no axis. */
export function turnWords(axis: Vec3, deg: number, digits: number): string {
  if (fmtAngle(deg) === '0°' || noAxis(axis, digits)) return tr('회전 없음', 'no rotation');
  const name = axisName(axis, digits);
  return tr(`${name}으로 ${fmtAngle(deg)} 회전`, `${fmtAngle(deg)} about ${name}`);
}

/**
 * The rotation of unit quaternion `q` as its axis and angle in [0°, 180°] (q and −q alike):
 * "(…) 축으로 120° 회전" ("120° about the axis (…)").
 */
export function rotationWords(q: Quat, digits: number): string {
  const c = q.w < 0 ? quat.negate(q) : q; // the short way: the same rotation, angle ≤ 180°
  const { axis, angle } = quat.toAxisAngle(c);
  return turnWords(axis, toDegrees(angle), digits);
}

/** `s` with its first letter a capital (an English sentence that starts with a phrase above); Korean is unchanged. */
export const capital = (s: string): string => s.charAt(0).toUpperCase() + s.slice(1);
