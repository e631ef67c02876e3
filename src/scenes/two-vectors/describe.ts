// What `two-vectors` shows, in words (SceneParts.describe): the two directions and the angle between
// them, the chosen formula's q as a rotation, and how far q v₁ q⁻¹ lands from v₂ (where the formulas
// differ), with the special cases named. Pure; the readout's numbers.
import { fmtSci, fmtShort } from '../kit/format';
import { quatTuple, rotationWords, tuple } from '../kit/words';
import { quat } from '../../math';
import type { TwoVectorsCase, TwoVectorsFormula, TwoVectorsModel } from './logic';

/** Decimals of the directions (the readout's); q with one more, as its line. */
export const DIGITS = 3;

const CASES: Readonly<Record<TwoVectorsCase, string>> = {
  zero: '',
  parallel: '같은 방향',
  'near-parallel': '거의 평행',
  antiparallel: '정반대 방향',
  'near-antiparallel': '거의 반대 방향',
  general: '',
};

export function describeTwoVectors(m: TwoVectorsModel, f: TwoVectorsFormula): string {
  const q = `q = ${quatTuple(m.q, DIGITS + 1)}`;
  if (m.case === 'zero') return `길이가 0인 벡터는 방향이 없어 회전 없음, ${q}.`;
  const between = `v₁ = ${tuple(m.u1, DIGITS)}, v₂ = ${tuple(m.u2, DIGITS)}, 사이 각 ${fmtShort(m.thetaDeg, 4)}°`;
  const named = CASES[m.case] ? ` (${CASES[m.case]})` : '';
  const turn = rotationWords(quat.normalize(m.q), DIGITS);
  return `${between}${named}: ${f} 공식의 ${q}, ${turn}. q v₁ q⁻¹와 v₂의 차이 ${fmtSci(m.chosen.error)}.`;
}
