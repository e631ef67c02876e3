// What `quaternion-compose` shows, in words (SceneParts.describe): at step 0, 1 or 2, each box's
// turns so far with its quaternion, and how far apart the two boxes are. Pure; numbers from logic.ts.
import { fmtDeg } from '../kit/format';
import { quatTuple } from '../kit/words';
import type { ComposeModel, ComposeSide } from './logic';
import { tr } from '../../i18n/text';

/** Decimals of the quaternions (as the readout's). */
export const DIGITS = 3;

/** "Y축 45° 다음 X축 90° 회전" ("Y 45°, then X 90°") for the factors applied so far. */
function turns(s: ComposeSide): string {
  const f = (axis: string, deg: number) =>
    tr(`${axis.toUpperCase()}축 ${fmtDeg(deg, deg % 1 ? 1 : 0)}`, `${axis.toUpperCase()} ${fmtDeg(deg, deg % 1 ? 1 : 0)}`);
  if (s.first.deg === 0) return tr('회전 없음', 'not rotated');
  if (s.second.deg === 0) return tr(`${f(s.first.axis, s.first.deg)} 회전`, `turned ${f(s.first.axis, s.first.deg)}`);
  return tr(
    `${f(s.first.axis, s.first.deg)} 다음 ${f(s.second.axis, s.second.deg)} 회전`,
    `turned ${f(s.first.axis, s.first.deg)}, then ${f(s.second.axis, s.second.deg)}`,
  );
}

export function describeCompose(m: ComposeModel): string {
  const step = tr(`단계 ${Math.floor(m.progress)}`, `Step ${Math.floor(m.progress)}`);
  const side = (name: string, s: ComposeSide) =>
    tr(`${name} 박스는 ${turns(s)}, q = ${quatTuple(s.q, DIGITS)}`, `the ${name} box is ${turns(s)}, q = ${quatTuple(s.q, DIGITS)}`);
  if (m.progress === 0)
    return tr(`${step}: 두 박스 모두 회전 없음, q = (1, 0, 0, 0).`, `${step}: neither box is rotated, q = (1, 0, 0, 0).`);
  const apart = m.same
    ? tr('두 박스가 같은 자세', 'The two boxes have the same orientation')
    : tr(`두 박스 사이 ${fmtDeg(m.differenceDeg)}`, `The boxes are ${fmtDeg(m.differenceDeg)} apart`);
  return `${step}: ${side(tr('왼쪽', 'left'), m.yThenX)}; ${side(tr('오른쪽', 'right'), m.xThenY)}. ${apart}.`;
}
