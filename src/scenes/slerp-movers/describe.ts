// What `slerp-movers` shows, in words (SceneParts.describe): where B is between A and C at v, its
// orientation (the quaternion, how far it has turned from A) or, for the matrix lerp, why it is no
// rotation, and the comparison the mode is about. Pure; the readout's numbers and DIGITS.
import { fmt, fmtDeg, fmtShort } from '../kit/format';
import { quatTuple, tuple } from '../kit/words';
import type { SlerpMoversModel, SlerpState } from './logic';
import { DIGITS } from './text';
import { tr } from '../../i18n/text';

const MODE_NAMES: Readonly<Record<SlerpState['mode'], string>> = {
  slerp: 'slerp',
  nlerp: 'nlerp',
  'matrix-lerp': tr('행렬 lerp', 'Matrix lerp'),
  'euler-lerp': tr('Euler 각 lerp', 'Euler angle lerp'),
};

export function describeSlerpMovers(s: SlerpState, m: SlerpMoversModel): string {
  const pos = tuple(m.bPos, DIGITS);
  const where = tr(
    `${MODE_NAMES[s.mode]}, v = ${fmtShort(m.t, DIGITS)}: B는 위치 ${pos}`,
    `${MODE_NAMES[s.mode]}, v = ${fmtShort(m.t, DIGITS)}: B at ${pos}`,
  );
  if (s.mode === 'matrix-lerp') {
    const lengths = tuple(m.columnLengths, DIGITS);
    const shape = m.isRotation
      ? tr('양 끝이라 회전 행렬 (박스 모양 그대로).', 'a rotation matrix at either end (the box keeps its shape).')
      : tr(
          `회전 행렬이 아님: det = ${fmt(m.det, DIGITS)}, 축 길이 ${lengths}, 박스가 줄고 찌그러짐.`,
          `not a rotation matrix: det = ${fmt(m.det, DIGITS)}, axis lengths ${lengths}; the box shrinks and skews.`,
        );
    return `${where}, ${shape}`;
  }
  const q = tr(`B의 사원수 ${quatTuple(m.bQuat!, DIGITS)}`, `B's quaternion ${quatTuple(m.bQuat!, DIGITS)}`);
  const path = tr(
    `A에서 ${fmtDeg(m.travelledDeg)} 돌았음 (전체 ${fmtDeg(m.pathDeg)}${m.longWay ? ', 먼 길' : ''})`,
    `turned ${fmtDeg(m.travelledDeg)} from A (of ${fmtDeg(m.pathDeg)}${m.longWay ? ', the long way' : ''})`,
  );
  const vs = fmtDeg(m.vsSlerpDeg);
  if (s.mode === 'euler-lerp') return tr(`${where}, ${q}: slerp의 B와 ${vs} 차이.`, `${where}, ${q}: ${vs} from slerp's B.`);
  if (s.mode === 'nlerp') return tr(`${where}, ${q}, ${path}: slerp와 ${vs} 차이.`, `${where}, ${q}, ${path}: ${vs} from slerp.`);
  return `${where}, ${q}, ${path}.`;
}
