// What `two-vectors` shows, in words (SceneParts.describe): the two directions and the angle between
// them, the chosen formula's q as a rotation, and how far q v₁ q⁻¹ lands from v₂ (where the formulas
// differ), with the special cases named. Pure; the readout's numbers.
import { fmtSci, fmtShort } from '../kit/format';
import { quatTuple, rotationWords, tuple } from '../kit/words';
import { quat } from '../../math';
import type { TwoVectorsCase, TwoVectorsFormula, TwoVectorsModel } from './logic';
import { tr } from '../../i18n/text';

/** Decimals of the directions (the readout's); q with one more, as its line. */
export const DIGITS = 3;

const CASES: Readonly<Record<TwoVectorsCase, string>> = {
  zero: '',
  parallel: tr('같은 방향', 'the same direction'),
  'near-parallel': tr('거의 평행', 'nearly parallel'),
  antiparallel: tr('정반대 방향', 'exactly opposite'),
  'near-antiparallel': tr('거의 반대 방향', 'nearly opposite'),
  general: '',
};

export function describeTwoVectors(m: TwoVectorsModel, f: TwoVectorsFormula): string {
  const q = `q = ${quatTuple(m.q, DIGITS + 1)}`;
  if (m.case === 'zero')
    return tr(`길이가 0인 벡터는 방향이 없어 회전 없음, ${q}.`, `A vector of length 0 has no direction, so no rotation; ${q}.`);
  const v = `v₁ = ${tuple(m.u1, DIGITS)}, v₂ = ${tuple(m.u2, DIGITS)}`;
  const between = tr(`${v}, 사이 각 ${fmtShort(m.thetaDeg, 4)}°`, `${v}, ${fmtShort(m.thetaDeg, 4)}° apart`);
  const named = CASES[m.case] ? ` (${CASES[m.case]})` : '';
  const turn = rotationWords(quat.normalize(m.q), DIGITS);
  const error = fmtSci(m.chosen.error);
  return tr(
    `${between}${named}: ${f} 공식의 ${q}, ${turn}. q v₁ q⁻¹와 v₂의 차이 ${error}.`,
    `${between}${named}. The ${f} formula's ${q}: ${turn}. q v₁ q⁻¹ is ${error} from v₂.`,
  );
}
