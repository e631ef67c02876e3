// What `euler-gimbal` shows, in words (SceneParts.describe): the order and kind, the three angles,
// the airplane's rotation as axis and angle, the gimbal-lock state (which rings' axes coincide)
// and, in the ghost demos, whether the ghost is the same orientation. Pure; numbers from logic.ts.
import { fmt, fmtAngle } from '../kit/format';
import { rotationWords } from '../kit/words';
import { quat } from '../../math';
import type { GimbalModel, GimbalState } from './logic';
import { angleText, kindName } from './text';

/** Decimals of the matrix entries and of the rotation's axis (as the readout's R). */
const DIGITS = 3;
const AXIS_NAMES = ['x', 'y', 'z'];
const SUB = ['₀', '₁', '₂'];

const deg = (x: number) => `${angleText(x)}°`;
const triple = (v: readonly number[]) => `(${v.map(deg).join(', ')})`;

/** Which rings' axes coincide (or nearly), and what is lost. */
function lockWords(m: GimbalModel): string {
  if (m.lock === 'free') return 'gimbal lock 아님.';
  const [outer, , inner] = m.rings;
  const rings = `바깥 링(${AXIS_NAMES[outer.axis]})과 안쪽 링(${AXIS_NAMES[inner.axis]})의 축이`;
  if (m.lock === 'near') return `gimbal lock에 가까움: ${rings} ${fmtAngle(m.outerInnerAngle)} 차이로 거의 겹침.`;
  const a = `a${SUB[outer.slider]}`,
    b = `a${SUB[inner.slider]}`;
  return `gimbal lock: ${rings} 겹쳐 자유도 하나를 잃음 (${a} ${m.lockSign > 0 ? '+' : '−'} ${b} 만 의미).`;
}

export function describeGimbal(s: GimbalState, m: GimbalModel): string {
  const kind = s.kind === 'euler' ? 'Euler (움직이는 축)' : 'Fixed (고정 축)';
  const angles = s.angles.map((x, i) => `a${SUB[i]} = ${deg(x)}`).join(', ');
  const turn = rotationWords(quat.fromMat3(m.R), DIGITS);
  let text = `${s.order} ${kind}, ${angles}: 비행기는 ${turn === '회전 없음' ? '회전하지 않음' : turn}. ${lockWords(m)}`;
  const g = m.ghost;
  if (g) {
    const verdict = g.same ? '같은 orientation' : `다른 orientation (행렬의 최대 차이 ${fmt(g.difference, DIGITS)})`;
    text += ` ghost ${g.order} ${kindName(g.kind)} ${triple(g.angles)}: ${verdict}.`;
  }
  return text;
}
