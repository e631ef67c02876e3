// What `spline-paths` shows, in words (SceneParts.describe): the curve and the orientation method,
// where the box is at t, how fast it moves and turns there, and its orientation. Pure; the
// readout's numbers and DIGITS.
import { fmt } from '../kit/format';
import { rotationWords, tuple } from '../kit/words';
import type { CurveKind, OrientKind, Pose } from './logic';
import { DIGITS } from './text';

const CURVE_NAMES: Readonly<Record<CurveKind, string>> = {
  linear: '직선 (linear)',
  hermite: 'Hermite',
  bezier: 'Bézier',
  bspline: '균일 3차 B-spline',
  'catmull-rom': 'Catmull-Rom',
};

export function describeSpline(curve: CurveKind, orient: OrientKind, pose: Pose): string {
  const how = orient === 'slerp' ? '구간별 slerp' : 'squad';
  const turn = rotationWords(pose.orientation, DIGITS);
  return (
    `${CURVE_NAMES[curve]} 곡선, ${how}, t = ${fmt(pose.t, DIGITS)}: 박스는 ${tuple(pose.position, DIGITS)}에서 ` +
    `속력 ${fmt(pose.speed, DIGITS)}, 각속도 ${fmt(pose.angularSpeed, 0)}°/t, ${turn === '회전 없음' ? '회전하지 않은 자세' : `자세는 ${turn}`}.`
  );
}
