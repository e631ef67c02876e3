// What `rotation-converter` shows, in words (SceneParts.describe): which form was typed, the rotation
// it reads as (axis and angle, the quaternion), or that it was not read and the identity is shown;
// on a slide about Euler angles, the angles in the chosen order too. Pure; numbers from src/math.
import { num, quatTuple, rotationWords } from '../kit/words';
import { forms } from '../../math';
import { settingsOf, type ConverterModel, type ConverterState } from './logic';
import { FORM_NAMES } from './messages';
import { tr } from '../../i18n/text';

/** Decimals of the description's numbers (the fields keep six: too many to listen to). */
export const DIGITS = 3;

export function describeConverter(s: ConverterState & { readonly focus: string }, m: ConverterModel): string {
  const name = FORM_NAMES[s.form];
  if (!m.ok) return tr(`${name} 칸을 읽지 못해 항등 회전을 보여 줌.`, `The ${name} field could not be read, so the identity is shown.`);
  const turn = rotationWords(m.q, DIGITS);
  const q = quatTuple(m.q, DIGITS);
  // English: words.ts's phrase as it is ("no rotation" included); Korean says the box does not turn.
  const text = tr(
    `${name} 입력: 박스는 ${turn === '회전 없음' ? '회전하지 않음' : turn}, q = ${q}.`,
    `Typed as ${name}. Box: ${turn}, q = ${q}.`,
  );
  if (s.focus !== 'euler') return text;
  const unit = s.unit === 'deg' ? '°' : ' rad';
  const angles = forms.write(m.q, 'euler', settingsOf(s)).map((x) => `${num(x, DIGITS)}${unit}`);
  const kind = s.kind === 'euler' ? 'Euler' : 'Fixed';
  return tr(`${text} ${s.order} ${kind} 각 (${angles.join(', ')}).`, `${text} ${s.order} ${kind} angles (${angles.join(', ')}).`);
}
