// What the `angle-2d` readout says, as strings (TeX lines and the note): pure, tested without a
// browser. Every number comes from logic.ts; the substituted values are shown with the digits it
// takes for the equation to add up (or an "≈" where the shown value is rounded).
import { fmtAngle, fmtShort, operand, texAngle } from '../kit/format';
import { ACCENT, PURPLE, TEAL } from '../kit/constants';
import type { Angle2DModel, Angle2DState } from './logic';
import { tr } from '../../i18n/text';

/** The "결합" lines: θ + φ (with its value in [0°, 360°) when that is another number) and φ + θ. */
export function concatLines(s: Pick<Angle2DState, 'theta' | 'phi'>, m: Angle2DModel): [string, string] {
  const sum = texAngle(m.thetaThenPhi);
  const wrapped = texAngle(m.concatWrapped);
  // −720° ≡ 0°, 450° ≡ 90°, and 359.99999999999994° (shown as 360°) ≡ 0°: the range is [0°, 360°).
  const wrapNote = wrapped !== sum ? ` \\equiv ${wrapped}` : '';
  return [
    `\\theta + \\phi = ${texAngle(s.theta)} + ${operand(texAngle(s.phi))} = ${sum}${wrapNote}`,
    `\\phi + \\theta = ${texAngle(s.phi)} + ${operand(texAngle(s.theta))} = ${texAngle(m.phiThenTheta)}`,
  ];
}

/** A lerp weight as shown: up to four decimals (a play moves t in steps of 10⁻⁴), no trailing zeros. */
export const weight = (x: number): string => fmtShort(x, 4);

/**
 * "(1−t)θ + tφ = 0.885·30° + 0.115·240° = 54.15°": the weights with the digits that make the sum
 * add up; "≈" where the result shown (two decimals) is rounded.
 */
export function naiveLine(s: Pick<Angle2DState, 'theta' | 'phi' | 't'>, m: Angle2DModel): string {
  const exact = Math.abs(Math.round(m.naive * 100) / 100 - m.naive) < 1e-9;
  return `(1-t)\\theta + t\\phi = ${weight(1 - s.t)}\\cdot ${operand(texAngle(s.theta))} + ${weight(s.t)}\\cdot ${operand(texAngle(s.phi))} ${exact ? '=' : '\\approx'} \\color{${ACCENT}}{${texAngle(m.naive)}}`;
}

/** The "보간" lines: the naive lerp, the lerp of the wrapped angles, and (when shown) the shortest way. */
export function lerpLines(s: Angle2DState, m: Angle2DModel): [string, string, string | null] {
  return [
    naiveLine(s, m),
    m.wrapChanges
      ? `[0^\\circ, 360^\\circ)\\text{: } ${texAngle(m.wrapFrom)} \\to ${texAngle(m.wrapTo)},\\ \\text{lerp} = \\color{${PURPLE}}{${texAngle(m.wrapped)}}`
      : `\\theta, \\phi \\in [0^\\circ, 360^\\circ) \\Rightarrow \\text{wrap} = \\text{lerp} = ${texAngle(m.wrapped)}`,
    s.shortest
      ? `\\theta + t\\Delta,\\ \\Delta = ${texAngle(m.delta)} \\in (-180^\\circ, 180^\\circ] \\Rightarrow \\color{${TEAL}}{${texAngle(m.shortest)}}`
      : null,
  ];
}

/** The "보간" view's note. */
export function lerpNote(s: Angle2DState, m: Angle2DModel): string {
  if (m.sameOrientation && Math.abs(s.phi - s.theta) > 1e-9)
    return tr(
      `${fmtAngle(s.theta)} 와 ${fmtAngle(s.phi)} 는 같은 orientation 인데, lerp 는 ${fmtAngle(Math.abs(s.phi - s.theta))} 를 돕니다 (재생해 보세요).`,
      `${fmtAngle(s.theta)} and ${fmtAngle(s.phi)} are the same orientation, yet lerp turns through ${fmtAngle(Math.abs(s.phi - s.theta))} (press play).`,
    );
  if (Math.abs(m.wrapTo - m.wrapFrom) > 180)
    return tr(
      `$[0^\\circ, 360^\\circ)$ 로 감싸도 먼 쪽(${fmtAngle(Math.abs(m.wrapTo - m.wrapFrom))})으로 돕니다. 차이를 $(-180^\\circ, 180^\\circ]$ 로 맞추면 짧은 쪽 ${fmtAngle(Math.abs(m.delta))}.`,
      `Wrapped into $[0^\\circ, 360^\\circ)$, it still turns the long way (${fmtAngle(Math.abs(m.wrapTo - m.wrapFrom))}). With the difference brought into $(-180^\\circ, 180^\\circ]$: the short way, ${fmtAngle(Math.abs(m.delta))}.`,
    );
  return tr(
    '$t$ 를 끌거나 재생: 프레임이 $\\theta$ 에서 $\\phi$ 로 돕니다. 손잡이로 $\\theta$, $\\phi$ 를 바꿀 수 있습니다.',
    'Drag $t$ or press play: the frame turns from $\\theta$ to $\\phi$. The handles change $\\theta$ and $\\phi$.',
  );
}

/** The "결합" view's note ($…$: inline TeX). */
export function concatNote(phi: number): string {
  return phi === 0
    ? tr(
        '좌표계 전체가 기준(회색)에서 $\\theta$ 만큼 돌아갑니다. 원 위의 손잡이를 끌어 $\\theta$ 를 바꿔 보세요.',
        'The whole frame turns by $\\theta$ from the reference (grey). Drag the handle on the circle to change $\\theta$.',
      )
    : tr(
        '안쪽 호: $\\theta$ 다음 $\\phi$, 바깥 호: $\\phi$ 다음 $\\theta$. 두 순서가 같은 자리에 옵니다 (2D 회전은 교환 법칙 성립). 손잡이: $\\theta$(주황), $\\phi$(보라), 끝 프레임(빨강).',
        'Inner arc: $\\theta$ then $\\phi$; outer arc: $\\phi$ then $\\theta$. Both orders end in the same place (2D rotations commute). Handles: $\\theta$ (orange), $\\phi$ (purple), the end frame (red).',
      );
}
