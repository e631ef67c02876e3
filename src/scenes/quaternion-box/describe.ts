// What `quaternion-box` shows, in words (SceneParts.describe): the box's rotation (axis and angle),
// the quaternion in use (q or −q) and where p lands. Pure; the readout's numbers and DIGITS.
import { fmtAngle } from '../kit/format';
import { quatTuple, tuple, turnWords } from '../kit/words';
import type { QuaternionBoxModel, QuaternionBoxState } from './logic';
import { DIGITS } from './text';
import { tr } from '../../i18n/text';

export function describeBox(m: QuaternionBoxModel, s: QuaternionBoxState): string {
  const name = s.negate ? '−q' : 'q';
  const q = `${name} = ${quatTuple(m.shown, DIGITS)}`;
  const p = `p′ = ${s.negate ? '(−q) p (−q)⁻¹' : 'q p q⁻¹'} = ${tuple(m.pRot, DIGITS)}.`;
  if (m.zeroAxis)
    return tr(`축의 길이가 0이라 상자는 회전하지 않음, ${q}. ${p}`, `The axis has length 0, so the box does not turn; ${q}. ${p}`);
  const turn = turnWords(m.rHat, s.angle, DIGITS);
  const same = s.negate
    ? tr(` (q와 같은 회전: −r̂ 축으로 ${fmtAngle(m.negAngle)})`, ` (the same rotation as q: ${fmtAngle(m.negAngle)} about −r̂)`)
    : '';
  // English: words.ts's phrase as it is ("no rotation" included); Korean says the box does not turn.
  return tr(`상자는 ${turn === '회전 없음' ? '회전하지 않음' : turn}, ${q}${same}. ${p}`, `Box: ${turn}, ${q}${same}. ${p}`);
}
