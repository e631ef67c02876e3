// What `sphere-paths` says: each method's name and colour, the readout's rows (HTML numbers: they
// change on every frame of a drag; a formula among them inline TeX, `$…$`) and its summary line.
// Numbers never NaN on screen (kit/format).
import { quat, toDegrees, type Quat } from '../../math';
import { fmt } from '../kit/format';
import { ACCENT, GREY, OCHRE, PINK, PURPLE, TEAL } from '../kit/constants';
import type { Method, MethodReading } from './logic';
import { tr } from '../../i18n/text';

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
  matrix: tr('행렬 lerp', 'matrix lerp'),
  ortho: tr('행렬 + 직교화', 'matrix + orthonormalize'),
  nlerp: 'nlerp',
  slerp: 'slerp',
  squad: 'squad',
};

/**
 * The table's row names: METHOD_NAMES, but the English without "lerp" where the column would
 * push the angle to slerp out of the panel (the header says "Method"; the plot's legend names them in full).
 */
export const ROW_NAMES: Readonly<Record<Method, string>> = {
  ...METHOD_NAMES,
  euler: tr(METHOD_NAMES.euler, 'Euler'),
  matrix: tr(METHOD_NAMES.matrix, 'matrix'),
  ortho: tr(METHOD_NAMES.ortho, 'matrix + ortho'),
};

/** A rotation as its angle and axis: "73.4° (0.6, 0.6, 0.6)" (the axis to one decimal: the table fits the panel at 16 px). */
export function rotationText(q: Quat): string {
  const { axis, angle } = quat.toAxisAngle(q);
  const deg = toDegrees(angle);
  if (deg < 0.05) return tr('0° (회전 없음)', '0° (no rotation)');
  return `${fmt(deg, 1)}° (${axis.map((c) => fmt(c, 1)).join(', ')})`;
}

/** det M of a matrix lerp that is no rotation (det < 1): with the digits it takes to differ from 1 (never "det 1.000"). */
export function detText(det: number): string {
  for (let d = 3; d < 12; d++) if (fmt(det, d) !== fmt(1, d)) return fmt(det, d);
  return fmt(det, 12);
}

/** The table's heading of the rotation column. */
export const ROTATION_HEADING = tr('$t$ 의 회전 (각, 축)', 'At $t$ (angle, axis)');

/** The line above the table: t, slerp's whole turn, and the plot's highest |ω| (degrees per unit t). */
export function summaryText(t: number, turnDeg: number, long: boolean, topSpeed: number): string {
  const turn = `${fmt(turnDeg, 1)}°${long ? tr(' (먼 길)', ' (the long way)') : ''}`;
  const top = `${fmt(topSpeed, 0)}°/$t$`;
  return tr(
    `$t = ${fmt(t, 2)}$ · slerp 가 도는 각 ${turn} · 그래프: $|\\omega|$, 최대 ${top}`,
    `$t = ${fmt(t, 2)}$ · slerp turns ${turn} · plot: $|\\omega|$, at most ${top}`,
  );
}

/**
 * The readout cells of one method at t: its rotation, and its angle to slerp's. The matrix lerp is a
 * rotation only at a key or between equal keys (then shown as one); elsewhere it shows its det and "회전 아님".
 */
export function readingCells(r: MethodReading, det: number): [string, string] {
  // Its det where the rotation would be, and "회전 아님" where the angle to slerp would be: one line each at 16 px.
  if (r.method === 'matrix' && !r.q) return [`$\\det M = ${detText(det)}$`, tr('회전 아님', 'Not a rotation')];
  if (!r.q || r.toSlerp === null) return [tr('특이 행렬: 직교화 불가', 'Singular: cannot orthonormalize'), '—'];
  return [rotationText(r.q), r.method === 'slerp' ? tr('기준', 'ref.') : `${fmt(r.toSlerp, 1)}°`];
}
