// What `rotation-converter` shows, in words (SceneParts.describe): which form was typed, the rotation
// it reads as (axis and angle, the quaternion), or that it was not read and the identity is shown;
// on a slide about Euler angles, the angles in the chosen order too. Pure; numbers from src/math.
import { num, quatTuple, rotationWords } from '../kit/words';
import { forms } from '../../math';
import { settingsOf, type ConverterModel, type ConverterState } from './logic';
import { FORM_NAMES } from './messages';

/** Decimals of the description's numbers (the fields keep six: too many to listen to). */
export const DIGITS = 3;

export function describeConverter(s: ConverterState & { readonly focus: string }, m: ConverterModel): string {
  if (!m.ok) return `${FORM_NAMES[s.form]} 칸을 읽지 못해 항등 회전을 보여 줌.`;
  const turn = rotationWords(m.q, DIGITS);
  const text = `${FORM_NAMES[s.form]} 입력: 박스는 ${turn === '회전 없음' ? '회전하지 않음' : turn}, q = ${quatTuple(m.q, DIGITS)}.`;
  if (s.focus !== 'euler') return text;
  const unit = s.unit === 'deg' ? '°' : ' rad';
  const angles = forms.write(m.q, 'euler', settingsOf(s)).map((x) => `${num(x, DIGITS)}${unit}`);
  return `${text} ${s.order} ${s.kind === 'euler' ? 'Euler' : 'Fixed'} 각 (${angles.join(', ')}).`;
}
