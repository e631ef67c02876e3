// What `slerp-movers` shows, in words (SceneParts.describe): where B is between A and C at v, its
// orientation (the quaternion, how far it has turned from A) or, for the matrix lerp, why it is no
// rotation, and the comparison the mode is about. Pure; the readout's numbers and DIGITS.
import { fmt, fmtDeg, fmtShort } from '../kit/format';
import { quatTuple, tuple } from '../kit/words';
import type { SlerpMoversModel, SlerpState } from './logic';
import { DIGITS } from './text';

const MODE_NAMES: Readonly<Record<SlerpState['mode'], string>> = {
  slerp: 'slerp',
  nlerp: 'nlerp',
  'matrix-lerp': '행렬 lerp',
  'euler-lerp': 'Euler 각 lerp',
};

export function describeSlerpMovers(s: SlerpState, m: SlerpMoversModel): string {
  const where = `${MODE_NAMES[s.mode]}, v = ${fmtShort(m.t, DIGITS)}: B는 위치 ${tuple(m.bPos, DIGITS)}`;
  if (s.mode === 'matrix-lerp') {
    const shape = m.isRotation
      ? '양 끝이라 회전 행렬 (박스 모양 그대로).'
      : `회전 행렬이 아님: det = ${fmt(m.det, DIGITS)}, 축 길이 ${tuple(m.columnLengths, DIGITS)}, 박스가 줄고 찌그러짐.`;
    return `${where}, ${shape}`;
  }
  const q = `B의 사원수 ${quatTuple(m.bQuat!, DIGITS)}`;
  const path = `A에서 ${fmtDeg(m.travelledDeg)} 돌았음 (전체 ${fmtDeg(m.pathDeg)}${m.longWay ? ', 먼 길' : ''})`;
  if (s.mode === 'euler-lerp') return `${where}, ${q}: slerp의 B와 ${fmtDeg(m.vsSlerpDeg)} 차이.`;
  if (s.mode === 'nlerp') return `${where}, ${q}, ${path}: slerp와 ${fmtDeg(m.vsSlerpDeg)} 차이.`;
  return `${where}, ${q}, ${path}.`;
}
