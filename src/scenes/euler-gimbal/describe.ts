// What `euler-gimbal` shows, in words (SceneParts.describe): the order and kind, the three angles,
// the airplane's rotation as axis and angle, the gimbal-lock state (which rings' axes coincide)
// and, in the ghost demos, whether the ghost is the same orientation. Pure; numbers from logic.ts.
import { fmt, fmtAngle } from '../kit/format';
import { rotationWords } from '../kit/words';
import { quat } from '../../math';
import type { GimbalModel, GimbalState } from './logic';
import { angleText, kindName } from './text';
import { tr } from '../../i18n/text';

/** Decimals of the matrix entries and of the rotation's axis (as the readout's R). */
const DIGITS = 3;
const AXIS_NAMES = ['x', 'y', 'z'];
const SUB = ['₀', '₁', '₂'];

const deg = (x: number) => `${angleText(x)}°`;
const triple = (v: readonly number[]) => `(${v.map(deg).join(', ')})`;

/** Which rings' axes coincide (or nearly), and what is lost. */
function lockWords(m: GimbalModel): string {
  if (m.lock === 'free') return tr('gimbal lock 아님.', 'No gimbal lock.');
  const [outer, , inner] = m.rings;
  const rings = tr(
    `바깥 링(${AXIS_NAMES[outer.axis]})과 안쪽 링(${AXIS_NAMES[inner.axis]})의 축이`,
    `the axes of the outer ring (${AXIS_NAMES[outer.axis]}) and the inner ring (${AXIS_NAMES[inner.axis]})`,
  );
  if (m.lock === 'near')
    return tr(
      `gimbal lock에 가까움: ${rings} ${fmtAngle(m.outerInnerAngle)} 차이로 거의 겹침.`,
      `Near gimbal lock: ${rings} nearly coincide, ${fmtAngle(m.outerInnerAngle)} apart.`,
    );
  const a = `a${SUB[outer.slider]}`,
    b = `a${SUB[inner.slider]}`;
  const sum = `${a} ${m.lockSign > 0 ? '+' : '−'} ${b}`;
  return tr(
    `gimbal lock: ${rings} 겹쳐 자유도 하나를 잃음 (${sum} 만 의미).`,
    `Gimbal lock: ${rings} coincide, and one degree of freedom is lost (only ${sum} matters).`,
  );
}

export function describeGimbal(s: GimbalState, m: GimbalModel): string {
  const kind = s.kind === 'euler' ? tr('Euler (움직이는 축)', 'Euler (moving axes)') : tr('Fixed (고정 축)', 'Fixed (fixed axes)');
  const angles = s.angles.map((x, i) => `a${SUB[i]} = ${deg(x)}`).join(', ');
  const turn = rotationWords(quat.fromMat3(m.R), DIGITS);
  let text = tr(
    `${s.order} ${kind}, ${angles}: 비행기는 ${turn === '회전 없음' ? '회전하지 않음' : turn}. ${lockWords(m)}`,
    `${s.order} ${kind}, ${angles}: the airplane is ${turn === 'no rotation' ? 'not rotated' : `rotated ${turn}`}. ${lockWords(m)}`,
  );
  const g = m.ghost;
  if (g) {
    const verdict = g.same
      ? tr('같은 orientation', 'the same orientation')
      : tr(
          `다른 orientation (행렬의 최대 차이 ${fmt(g.difference, DIGITS)})`,
          `a different orientation (largest matrix difference ${fmt(g.difference, DIGITS)})`,
        );
    text += ` ghost ${g.order} ${kindName(g.kind)} ${triple(g.angles)}: ${verdict}.`;
  }
  return text;
}
