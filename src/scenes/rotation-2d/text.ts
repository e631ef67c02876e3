// What the `rotation-2d` readout's note says (pure, tested without a browser): R p as the sum of
// the turned basis, x·x′ + y·y′, with a negative operand in parentheses as everywhere else.
import { fmt, operand } from '../kit/format';
import type { Rotation2DModel, Rotation2DState } from './logic';
import { tr } from '../../i18n/text';

/** Decimals of every number the scene shows: its labels, matrices and note alike. */
export const DIGITS = 2;

/** A point for a label: "(0.87, 0.50)". */
export const xy = (v: readonly number[]): string => `(${fmt(v[0], DIGITS)}, ${fmt(v[1], DIGITS)})`;

/** The note under the matrices ($…$: inline TeX). */
export function rotation2dNote(s: Rotation2DState, m: Rotation2DModel): string {
  if (m.atOrigin)
    return tr(
      '$p$ 가 원점이면 어떤 $\\theta$ 로 돌려도 그대로 원점입니다.',
      'If $p$ is the origin, it stays at the origin for any $\\theta$.',
    );
  const sum = `$Rp = ${fmt(s.x, DIGITS)}\\,x' + ${operand(fmt(s.y, DIGITS))}\\,y'$`;
  return tr(
    `열(column) = 돌아간 basis: 1열 $x'$ (빨강), 2열 $y'$ (초록). ${sum} (점선). 점·축 끝을 끌어 보세요.`,
    `Columns = the rotated basis: column 1 $x'$ (red), column 2 $y'$ (green). ${sum} (dashed). Drag the point or an axis tip.`,
  );
}
