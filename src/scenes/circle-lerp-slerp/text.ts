// What the "slerp 단계" readout of `circle-lerp-slerp` says (@slide slerp-three-steps): the three
// lines and the note, as strings. Pure, tested without a browser; every number from logic.ts.
import { fmt, fmtAngle, fmtShort, texAngle, texMatrix } from '../kit/format';
import type { CircleModel } from './logic';

export interface StepsText {
  readonly lines: readonly [caption: string, tex: string][];
  readonly note: string;
}

/** ① M = M₁M₀⁻¹, ② θ = atan2(M₁₀, M₀₀), ③ M_tθ M₀ with t as given (up to four decimals: a play's step), and the note. */
export function stepsText(m: CircleModel, t: number): StepsText {
  const lines: [string, string][] = [
    ['① 곱셈 M = M₁M₀⁻¹ (M₀⁻¹ = M₀ᵀ)', `M = M_1 M_0^T = ${texMatrix(m.diff, 2, 3)}`],
    ['② 각도 θ = atan2(M₁₀, M₀₀)', `\\theta = \\operatorname{atan2}(${fmt(m.diff[2], 3)}, ${fmt(m.diff[0], 3)}) = ${texAngle(m.theta)}`],
    [`③ t = ${fmtShort(t, 4)}: M_tθ M₀`, `M_{${texAngle(t * m.theta)}}M_0 = ${texMatrix(m.result, 2, 3)}`],
  ];
  return { lines, note: printedNote(m) };
}

/** What the printed atan2(M₀₁, M₀₀) gives instead: −θ, the opposite turn — except where −θ is θ itself (0° and 180°). */
export function printedNote(m: CircleModel): string {
  if (m.opposite)
    return 'θ = 180°: 두 방향이 똑같이 짧습니다. M₁₀ 이 0 (반올림 오차 ±1e−16 도 0) 이라 atan2(0, −1) = +180°, 반시계 방향으로 돕니다.';
  if (Math.abs(m.theta) < 1e-9) return '두 프레임이 같아 θ = 0°: 인쇄된 atan2(M01, M00) 도 0° 입니다 (M01 = −sin θ = 0, 돌 각도가 없음).';
  return `인쇄된 atan2(M01, M00) 는 ${fmtAngle(m.thetaPrinted)}, 곧 −θ (반대 방향): M01 = −sin θ.`;
}
