// What `spline-paths` shows, in words (SceneParts.describe): the curve and the orientation method,
// where the box is at t, how fast it moves and turns there, and its orientation. Pure; the
// readout's numbers and DIGITS.
import { fmt } from '../kit/format';
import { rotationWords, tuple } from '../kit/words';
import type { CurveKind, OrientKind, Pose } from './logic';
import { DIGITS } from './text';
import { tr } from '../../i18n/text';

const CURVE_NAMES: Readonly<Record<CurveKind, string>> = {
  linear: tr('직선 (linear)', 'Linear'),
  hermite: 'Hermite',
  bezier: 'Bézier',
  bspline: tr('균일 3차 B-spline', 'Uniform cubic B-spline'),
  'catmull-rom': 'Catmull-Rom',
};

export function describeSpline(curve: CurveKind, orient: OrientKind, pose: Pose): string {
  const how = orient === 'slerp' ? tr('구간별 slerp', 'piecewise slerp') : 'squad';
  const turn = rotationWords(pose.orientation, DIGITS);
  const at = tuple(pose.position, DIGITS);
  const speed = fmt(pose.speed, DIGITS);
  const omega = `${fmt(pose.angularSpeed, 0)}°/t`;
  return tr(
    `${CURVE_NAMES[curve]} 곡선, ${how}, t = ${fmt(pose.t, DIGITS)}: 박스는 ${at}에서 ` +
      `속력 ${speed}, 각속도 ${omega}, ${turn === '회전 없음' ? '회전하지 않은 자세' : `자세는 ${turn}`}.`,
    `${CURVE_NAMES[curve]} curve, ${how}, t = ${fmt(pose.t, DIGITS)}: the box is at ${at}, ` +
      `speed ${speed}, angular speed ${omega}. Orientation: ${turn}.`,
  );
}
