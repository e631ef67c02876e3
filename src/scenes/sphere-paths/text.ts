// What `sphere-paths` says: each method's name and colour, the readout's rows (HTML numbers: they
// change on every frame of a drag; a formula among them inline TeX, `$…$`) and its summary line.
// Numbers never NaN on screen (kit/format).
import { quat, toDegrees, type Quat } from '../../math';
import { fmt } from '../kit/format';
import { ACCENT, GREY, OCHRE, PINK, PURPLE, TEAL } from '../kit/constants';
import type { Method, MethodReading } from './logic';

/** One colour per method (paths, dots, plot lines and the readout's swatches). */
export const METHOD_COLORS: Readonly<Record<Method, string>> = {
  euler: ACCENT,
  matrix: GREY,
  ortho: OCHRE,
  nlerp: PURPLE,
  slerp: TEAL,
  squad: PINK,
};

/** Each method's name in the readout (the catalog's toggle labels say the same, longer). */
export const METHOD_NAMES: Readonly<Record<Method, string>> = {
  euler: 'Euler lerp',
  matrix: '행렬 lerp',
  ortho: '행렬 + 직교화',
  nlerp: 'nlerp',
  slerp: 'slerp',
  squad: 'squad',
};

/** A rotation as its angle and axis: "73.4° (0.6, 0.6, 0.6)" (the axis to one decimal: the table fits the panel at 16 px). */
export function rotationText(q: Quat): string {
  const { axis, angle } = quat.toAxisAngle(q);
  const deg = toDegrees(angle);
  if (deg < 0.05) return '0° (회전 없음)';
  return `${fmt(deg, 1)}° (${axis.map((c) => fmt(c, 1)).join(', ')})`;
}

/** det M of a matrix lerp that is no rotation (det < 1): with the digits it takes to differ from 1 (never "det 1.000"). */
export function detText(det: number): string {
  for (let d = 3; d < 12; d++) if (fmt(det, d) !== fmt(1, d)) return fmt(det, d);
  return fmt(det, 12);
}

/** The table's heading of the rotation column. */
export const ROTATION_HEADING = '$t$ 의 회전 (각, 축)';

/** The line above the table: t, slerp's whole turn, and the plot's highest |ω| (degrees per unit t). */
export function summaryText(t: number, turnDeg: number, long: boolean, topSpeed: number): string {
  return `$t = ${fmt(t, 2)}$ · slerp 가 도는 각 ${fmt(turnDeg, 1)}°${long ? ' (먼 길)' : ''} · 그래프: $|\\omega|$, 최대 ${fmt(topSpeed, 0)}°/$t$`;
}

/**
 * The readout cells of one method at t: its rotation, and its angle to slerp's. The matrix lerp is a
 * rotation only at a key or between equal keys (then shown as one); elsewhere it shows its det and "회전 아님".
 */
export function readingCells(r: MethodReading, det: number): [string, string] {
  // Its det where the rotation would be, and "회전 아님" where the angle to slerp would be: one line each at 16 px.
  if (r.method === 'matrix' && !r.q) return [`$\\det M = ${detText(det)}$`, '회전 아님'];
  if (!r.q || r.toSlerp === null) return ['특이 행렬: 직교화 불가', '—'];
  return [rotationText(r.q), r.method === 'slerp' ? '기준' : `${fmt(r.toSlerp, 1)}°`];
}
