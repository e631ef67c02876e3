// What the readouts of `circle-lerp-slerp` say, as strings: the "slerp 단계" lines (@slide
// slerp-three-steps) and the notes of every view, formulas as TeX (`$…$` inline in prose). Pure,
// tested without a browser; every number from logic.ts, at DIGITS decimals in labels and readout alike.
import { fmt, fmtAngle, fmtShort, texAngle, texMatrix } from '../kit/format';
import type { CircleModel } from './logic';
import { tr } from '../../i18n/text';

/** Decimals of the lengths and matrix entries the scene shows (labels and readout alike). */
export const DIGITS = 3;

/** t as shown: up to four decimals (a play's step), no trailing zeros. */
export const weight = (t: number): string => fmtShort(t, 4);

export interface StepsText {
  readonly lines: readonly [caption: string, tex: string][];
  readonly note: string;
}

/** ① M = M₁M₀⁻¹, ② θ = atan2(M₁₀, M₀₀), ③ M_tθ M₀ with t as given, and the note. */
export function stepsText(m: CircleModel, t: number): StepsText {
  const lines: [string, string][] = [
    [
      tr('① 곱셈 $M = M_1 M_0^{-1}$ $(M_0^{-1} = M_0^T)$', '① Multiply: $M = M_1 M_0^{-1}$ $(M_0^{-1} = M_0^T)$'),
      `M = M_1 M_0^T = ${texMatrix(m.diff, 2, DIGITS)}`,
    ],
    [
      tr('② 각도 $\\theta = \\operatorname{atan2}(M_{10}, M_{00})$', '② Angle: $\\theta = \\operatorname{atan2}(M_{10}, M_{00})$'),
      `\\theta = \\operatorname{atan2}(${fmt(m.diff[2], DIGITS)}, ${fmt(m.diff[0], DIGITS)}) = ${texAngle(m.theta)}`,
    ],
    [`③ $t = ${weight(t)}$: $M_{t\\theta} M_0$`, `M_{${texAngle(t * m.theta)}}M_0 = ${texMatrix(m.result, 2, DIGITS)}`],
  ];
  return { lines, note: printedNote(m) };
}

/** What the printed atan2(M₀₁, M₀₀) gives instead: −θ, the opposite turn — except where −θ is θ itself (0° and 180°). */
export function printedNote(m: CircleModel): string {
  if (m.opposite)
    return tr(
      '$\\theta = 180^\\circ$: 두 방향이 똑같이 짧습니다. $M_{10}$ 이 0 (반올림 오차 $\\pm 10^{-16}$ 도 0) 이라 $\\operatorname{atan2}(0, -1) = +180^\\circ$, 반시계 방향으로 돕니다.',
      '$\\theta = 180^\\circ$: both ways are equally short. $M_{10}$ is 0 (a rounding error of $\\pm 10^{-16}$ counts as 0 too), so $\\operatorname{atan2}(0, -1) = +180^\\circ$: it turns counterclockwise.',
    );
  if (Math.abs(m.theta) < 1e-9)
    return tr(
      '두 프레임이 같아 $\\theta = 0^\\circ$: 인쇄된 $\\operatorname{atan2}(M_{01}, M_{00})$ 도 0° 입니다 ($M_{01} = -\\sin\\theta = 0$, 돌 각도가 없음).',
      'The two frames are the same, so $\\theta = 0^\\circ$: the printed $\\operatorname{atan2}(M_{01}, M_{00})$ is 0° too ($M_{01} = -\\sin\\theta = 0$, nothing to turn).',
    );
  return tr(
    `인쇄된 $\\operatorname{atan2}(M_{01}, M_{00})$ 는 ${fmtAngle(m.thetaPrinted)}, 곧 $-\\theta$ (반대 방향): $M_{01} = -\\sin\\theta$.`,
    `The printed $\\operatorname{atan2}(M_{01}, M_{00})$ gives ${fmtAngle(m.thetaPrinted)}, that is $-\\theta$ (the opposite turn): $M_{01} = -\\sin\\theta$.`,
  );
}

/** The "행렬 lerp" view's note: the shrunken basis at DIGITS decimals, as its label shows it. */
export function lerpNote(m: CircleModel): string {
  if (m.collapsed)
    return tr(
      '$M_t = 0$: 정반대 프레임의 중간에서 축이 사라집니다 (회전 행렬이 아님).',
      '$M_t = 0$: halfway between opposite frames the axes vanish (not a rotation matrix).',
    );
  if (m.lenX < 1 - 1e-9)
    return tr(
      `basis 가 ${fmt(m.lenX, DIGITS)} 로 짧아져 회전 행렬이 아닙니다. 2D 에서는 두 축이 계속 직각(회전 × 크기)이고 길이만 줄어듭니다.`,
      `The basis shrinks to ${fmt(m.lenX, DIGITS)}: not a rotation matrix. In 2D the two axes stay perpendicular (rotation × scale); only their length shrinks.`,
    );
  if (Math.abs(m.theta) < 1e-9) return tr('두 프레임이 같습니다.', 'The two frames are the same.');
  return tr('$t = 0$ 또는 $1$: 원래 프레임. $t$ 를 끌거나 재생해 보세요.', '$t = 0$ or $1$: the original frames. Drag $t$ or press play.');
}

/** Readout line 2 of "행렬 lerp": the lengths of x_t, y_t and the angle between them — which M_t = 0 does not have: said so. */
export function lengthsLine(m: CircleModel): { caption: string; tex: string } {
  if (m.angleXY === null)
    return {
      caption: tr(
        '$M_t = 0$: $x_t, y_t$ 가 영벡터라 두 축 사이의 각 $\\angle(x_t, y_t)$ 는 정의되지 않습니다.',
        '$M_t = 0$: $x_t, y_t$ are zero vectors, so the angle between the axes $\\angle(x_t, y_t)$ is undefined.',
      ),
      tex: '|x_t| = |y_t| = 0',
    };
  return { caption: '', tex: `|x_t| = |y_t| = ${fmt(m.lenX, DIGITS)},\\quad \\angle(x_t, y_t) = ${texAngle(m.angleXY)}` };
}

/** A label for a length: "|x_t| = 0.383" (rich text: the t is lowered). */
export const lengthLabel = (name: 'x' | 'y', len: number): string => `|${name}_t| = ${fmt(len, DIGITS)}`;

/** The frame at t's label in the chord and slerp views: "lerp t=0.5". */
export const frameLabel = (kind: 'lerp' | 'slerp', t: number): string => `${kind} t = ${weight(t)}`;

/** The chord and slerp views' note. */
export function partsNote(m: CircleModel, chord: boolean): string {
  if (Math.abs(m.theta) < 1e-9)
    return tr('두 프레임이 같아 나눌 각도가 없습니다.', 'The two frames are the same: there is no angle to divide.');
  if (m.opposite)
    return tr(
      '정반대 프레임: 현이 원점을 지나, 원점을 넘는 조각에서 방향이 180° 뒤집힙니다 (원점에는 방향이 없어 나머지는 0°). slerp 는 두 길이 똑같이 짧아 반시계 방향(+180°)으로 돕니다.',
      'Opposite frames: the chord passes through the origin, and the direction flips by 180° on the piece that crosses it (the origin has no direction, so the rest are 0°). For slerp both ways are equally short: it turns counterclockwise (+180°).',
    );
  return chord
    ? tr(
        '길이는 같게 나눴지만 각도는 가운데가 크고 양 끝이 작습니다. ($n$ 을 바꿔 보세요)',
        'Equal lengths, but the angles are larger in the middle and smaller at the ends. (Try changing $n$.)',
      )
    : tr(
        '호를 나누면 각도가 모두 같습니다: 일정한 각속도. (점선: 현을 나눈 경우)',
        'Dividing the arc gives equal angles: a constant angular velocity. (Dotted: the chord divided.)',
      );
}
