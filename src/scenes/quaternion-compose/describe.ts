// What `quaternion-compose` shows, in words (SceneParts.describe): at step 0, 1 or 2, each box's
// turns so far with its quaternion, and how far apart the two boxes are. Pure; numbers from logic.ts.
import { fmtDeg } from '../kit/format';
import { quatTuple } from '../kit/words';
import type { ComposeModel, ComposeSide } from './logic';

/** Decimals of the quaternions (as the readout's). */
export const DIGITS = 3;

/** "Y축 45° 다음 X축 90° 회전" for the factors applied so far. */
function turns(s: ComposeSide): string {
  const f = (axis: string, deg: number) => `${axis.toUpperCase()}축 ${fmtDeg(deg, deg % 1 ? 1 : 0)}`;
  if (s.first.deg === 0) return '회전 없음';
  if (s.second.deg === 0) return `${f(s.first.axis, s.first.deg)} 회전`;
  return `${f(s.first.axis, s.first.deg)} 다음 ${f(s.second.axis, s.second.deg)} 회전`;
}

export function describeCompose(m: ComposeModel): string {
  const step = `단계 ${Math.floor(m.progress)}`;
  const side = (name: string, s: ComposeSide) => `${name} 박스는 ${turns(s)}, q = ${quatTuple(s.q, DIGITS)}`;
  if (m.progress === 0) return `${step}: 두 박스 모두 회전 없음, q = (1, 0, 0, 0).`;
  const apart = m.same ? '두 박스가 같은 자세' : `두 박스 사이 ${fmtDeg(m.differenceDeg)}`;
  return `${step}: ${side('왼쪽', m.yThenX)}; ${side('오른쪽', m.xThenY)}. ${apart}.`;
}
