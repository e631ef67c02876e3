// What `circle-lerp-slerp` shows, in words (SceneParts.describe), per view: the matrix lerp's shrunken
// basis, the chord's and the arc's n parts with the frame at t, and the three slerp steps. Pure;
// the readout's numbers and DIGITS.
import { fmt, fmtAngle } from '../kit/format';
import { runsOf, type CircleModel, type CircleState } from './logic';
import { DIGITS, weight } from './text';
import { tr } from '../../i18n/text';

/** "M₀ −45°, M₁ 90°, t = 0.5". */
const frames = (s: CircleState) => `M₀ ${fmtAngle(s.a0)}, M₁ ${fmtAngle(s.a1)}, t = ${weight(s.t)}`;

/** Equal parts in a row said once with their count: "33.75° 4개". */
const parts = (a: readonly number[]) =>
  runsOf(a)
    .map(([d, k]) => (k > 1 ? tr(`${fmtAngle(d)} ${k}개`, `${fmtAngle(d)} × ${k}`) : fmtAngle(d)))
    .join(', ');

export function describeLerp(s: CircleState, m: CircleModel): string {
  if (m.collapsed)
    return tr(
      `${frames(s)}: 행렬 lerp가 영행렬, 두 축이 사라짐 (정반대 프레임의 중간).`,
      `${frames(s)}: the matrix lerp is the zero matrix, both axes vanish (halfway between opposite frames).`,
    );
  const rotation = m.lenX < 1 - 1e-9 ? tr('회전 행렬이 아님', 'not a rotation matrix') : tr('회전 행렬', 'a rotation matrix');
  return tr(
    `${frames(s)}: 행렬 lerp의 두 축은 길이 ${fmt(m.lenX, DIGITS)} (${rotation}), x축 방향 ${fmtAngle(m.dirX)}.`,
    `${frames(s)}: the matrix lerp's two axes have length ${fmt(m.lenX, DIGITS)} (${rotation}), the x axis points at ${fmtAngle(m.dirX)}.`,
  );
}

export function describeParts(s: CircleState, m: CircleModel, chord: boolean): string {
  const n = Math.round(s.n);
  const cut = chord
    ? tr(`현을 ${n} 등분한 조각의 각도 ${parts(m.chordParts)}`, `the chord cut into ${n} equal parts gives angles ${parts(m.chordParts)}`)
    : tr(`호를 slerp로 ${n} 등분한 각도 ${parts(m.arcParts)}`, `the arc cut into ${n} by slerp gives angles ${parts(m.arcParts)}`);
  const turn = chord ? m.chordTurn : m.slerpTurn;
  return tr(
    `${frames(s)}: ${cut}. t의 프레임은 M₀에서 ${fmtAngle(turn)} 돈 방향.`,
    `${frames(s)}: ${cut}. The frame at t is turned ${fmtAngle(turn)} from M₀.`,
  );
}

export function describeSteps(s: CircleState & { readonly printed: boolean }, m: CircleModel): string {
  const printed = s.printed
    ? tr(
        ` 인쇄된 atan2(M₀₁, M₀₀) 로는 ${fmtAngle(m.thetaPrinted)} (반대 방향).`,
        ` The printed atan2(M₀₁, M₀₀) gives ${fmtAngle(m.thetaPrinted)} (the opposite turn).`,
      )
    : '';
  return tr(
    `${frames(s)}: M = M₁M₀ᵀ의 각 θ = ${fmtAngle(m.theta)}, 결과 프레임 Mₜθ M₀는 M₀에서 ${fmtAngle(s.t * m.theta)} 돈 방향.${printed}`,
    `${frames(s)}: the angle of M = M₁M₀ᵀ is θ = ${fmtAngle(m.theta)}; the resulting frame Mₜθ M₀ is turned ${fmtAngle(s.t * m.theta)} from M₀.${printed}`,
  );
}
