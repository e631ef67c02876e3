// The words and formulas of the `spline-paths` readout (numbers from logic.ts).
import { fmt } from '../kit/format';
import type { Vec3 } from '../../math';
import { angularSpeedJumps, interpolates, kinks, KEY_QUATS, type CurveKind, type OrientKind, type Pose } from './logic';
import { tr } from '../../i18n/text';

/** Decimals of speeds and positions (readout, note and plot legend alike); angular speeds in whole degrees per t. */
export const DIGITS = 2;

/** Each curve's caption (prose, `$…$` inline TeX). */
export const CAPTIONS: Record<CurveKind, string> = {
  linear: tr(
    'linear: 키프레임을 직선으로 잇기 ($B = C\\,t + A(1 - t)$ 를 구간마다)',
    'linear: join the keyframes with straight lines ($B = C\\,t + A(1 - t)$ on each segment)',
  ),
  hermite: tr(
    'Hermite: 위치와 접선 $m_i$ 로 (보라색 화살표 끝을 드래그)',
    'Hermite: from positions and tangents $m_i$ (drag the tips of the purple arrows)',
  ),
  bezier: tr(
    'Bézier (de Casteljau): 양 끝만 지나고 안쪽 제어점은 끌어당기기만',
    'Bézier (de Casteljau): passes through the two ends only; the inner control points just pull',
  ),
  bspline: tr(
    '균일 3차 B-spline: 제어점을 지나지 않지만 $C^2$ 로 매끄러움',
    'Uniform cubic B-spline: misses the control points but is $C^2$ smooth',
  ),
  'catmull-rom': tr(
    'Catmull-Rom: 이웃 점으로 접선을 자동으로 정한 Hermite (키프레임을 지남)',
    'Catmull–Rom: Hermite with the tangents taken from the neighbors (passes through the keyframes)',
  ),
};

export const FORMULAS: Record<CurveKind, string> = {
  linear: 'p(t) = (1-u)\\,p_i + u\\,p_{i+1}',
  hermite: 'p = h_{00}\\,p_i + h_{10}\\,m_i + h_{01}\\,p_{i+1} + h_{11}\\,m_{i+1}',
  bezier: 'p(t) = \\textstyle\\sum_{k=0}^{4} \\binom{4}{k}(1-t)^{4-k}t^k\\,p_k',
  bspline: 'p(u) = \\tfrac16\\big[(1-u)^3p_i + \\dots + u^3p_{i+3}\\big]',
  'catmull-rom': 'm_i = \\tfrac12(p_{i+1} - p_{i-1})',
};

/** The live numbers at the box's pose (TeX). */
export function texValues(pose: Pose): string {
  // At a key of piecewise slerp |ω| has two values, and at a kink of the polyline |dp/dt|: before → after.
  const sides = (before: string, after: string) => (before === after ? after : `${before} \\to ${after}`);
  const w = (x: number) => `${fmt(x, 0)}^\\circ/t`;
  const omega = sides(w(pose.angularSpeedBefore), w(pose.angularSpeed));
  const speed = sides(fmt(pose.speedBefore, DIGITS), fmt(pose.speed, DIGITS));
  return `t = ${fmt(pose.t, DIGITS)}:\\ p = (${pose.position.map((c) => fmt(c, DIGITS)).join(',\\ ')}) \\\\ |\\tfrac{dp}{dt}| = ${speed},\\ \\ |\\omega| = ${omega}`;
}

/** The note: where the position curve kinks or jumps at its joints, and what the orientation does at the keys. */
export function seamNote(curve: CurveKind, orient: OrientKind, points: readonly Vec3[], tangents: readonly Vec3[]): string {
  const ks = kinks(curve, points, tangents);
  const maxTurn = Math.max(0, ...ks.map((k) => k.turnDeg));
  const maxJump = Math.max(0, ...ks.map((k) => Math.abs(k.speedJump)));
  const aj = Math.max(0, ...angularSpeedJumps(orient, KEY_QUATS).map(Math.abs));
  const posText =
    curve === 'bezier'
      ? tr('Bézier 는 한 조각이라 이음매가 없음.', 'Bézier is a single piece: no joints.')
      : maxTurn > 0.5 || maxJump > 0.01
        ? tr(
            `키프레임에서 진행 방향이 최대 ${fmt(maxTurn, 1)}° 꺾이고 속도가 ${fmt(maxJump, DIGITS)} 만큼 튐.`,
            `At the keyframes the direction kinks by up to ${fmt(maxTurn, 1)}° and the speed jumps by ${fmt(maxJump, DIGITS)}.`,
          )
        : interpolates(curve)
          ? tr(
              '이음매에서 방향·속도 연속 (키프레임을 지남).',
              'Direction and speed continuous at the joints (passes through the keyframes).',
            )
          : tr(
              '이음매에서 방향·속도 연속 (키프레임을 지나지 않음).',
              'Direction and speed continuous at the joints (misses the keyframes).',
            );
  const oriText =
    orient === 'slerp'
      ? tr(
          ` 구간별 slerp: 키에서 각속도가 최대 ${fmt(aj, 0)}°/$t$ 튐 → squad 로 바꿔 보세요.`,
          ` Piecewise slerp: the angular speed jumps by up to ${fmt(aj, 0)}°/$t$ at the keys → try squad.`,
        )
      : tr(' squad: 각속도도 연속.', ' squad: the angular speed is continuous too.');
  return posText + oriText;
}
