// What `sphere-paths` shows, in words (SceneParts.describe): the keys and t, the body's rotation at t
// (slerp's), how far slerp turns in all, and how far each other method shown is from slerp at t.
// Pure; the readout's numbers (its table's digits).
import { fmt } from '../kit/format';
import { rotationWords } from '../kit/words';
import type { Quat } from '../../math';
import { METHODS, matrixDefect, readings, slerpTurn, type Method, type PathsInput } from './logic';
import { detText, METHOD_NAMES } from './text';
import { tr } from '../../i18n/text';

/** Decimals of the axis in the description (the table's: one). */
const AXIS_DIGITS = 1;

export function describeSpherePaths(
  s: PathsInput & { readonly t: number } & Readonly<Record<Method, boolean>>,
  keys: readonly Quat[],
): string {
  const rs = readings(keys, s.order, s.long, s.t);
  const slerp = rs.find((r) => r.method === 'slerp')!;
  const turn = `${fmt(slerpTurn(keys, s.long), 1)}°${s.long ? tr(' (먼 길)', ' (the long way)') : ''}`;
  const body = rotationWords(slerp.q!, AXIS_DIGITS);
  const head = tr(
    `키 ${keys.length}개, t = ${fmt(s.t, 2)}: 물체는 ${body} (slerp, 전체 ${turn}).`,
    `${keys.length} keys, t = ${fmt(s.t, 2)}. Body: ${body} (slerp, ${turn} in all).`,
  );
  const others = METHODS.filter((m) => m !== 'slerp' && s[m]).map((m) => {
    const r = rs.find((x) => x.method === m)!;
    if (r.q && r.toSlerp !== null) return `${METHOD_NAMES[m]} ${fmt(r.toSlerp, 1)}°`;
    return m === 'matrix'
      ? tr(`${METHOD_NAMES[m]} 회전 아님`, `${METHOD_NAMES[m]} not a rotation`) + ` (det ${detText(matrixDefect(keys, s.t).det)})`
      : tr(`${METHOD_NAMES[m]} 특이 행렬`, `${METHOD_NAMES[m]} singular matrix`);
  });
  return others.length ? tr(`${head} slerp 와의 차이: ${others.join(', ')}.`, `${head} Off slerp by: ${others.join(', ')}.`) : head;
}
