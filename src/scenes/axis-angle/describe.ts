// What `axis-angle` shows, in words (SceneParts.describe): the rotation (axis and θ), p and p′, and
// Rodrigues' split of p into the part along the axis (stays) and the part across it (turns on a
// circle). Pure; the readout's numbers and DIGITS.
import { vec } from '../../math';
import { capital, num, tuple, turnWords } from '../kit/words';
import type { AxisAngleModel } from './logic';
import { DIGITS } from './text';
import { tr } from '../../i18n/text';

export function describeAxisAngle(m: AxisAngleModel, thetaDeg: number): string {
  const p = tuple(m.p, DIGITS);
  if (m.zeroAxis) return tr(`축의 길이가 0이라 회전 없음: p′ = p = ${p}.`, `The axis has length 0, so no rotation: p′ = p = ${p}.`);
  const turn = turnWords(m.r, thetaDeg, DIGITS);
  const moved = `${capital(turn)}: p = ${p} → p′ = ${tuple(m.pRot, DIGITS)}.`;
  if (vec.length(m.p) === 0) return tr(`${moved} 원점은 어떤 축으로 돌려도 그대로.`, `${moved} The origin stays put about any axis.`);
  if (m.radius < 1e-9 * vec.length(m.p))
    return tr(`${moved} p가 축과 평행해 (b = 0) 돌려도 그대로.`, `${moved} p is parallel to the axis (b = 0), so it stays put.`);
  return tr(
    `${moved} 그대로 남는 축 방향 성분 a = ${tuple(m.a, DIGITS)}, 반지름 ${num(m.radius, DIGITS)}인 원을 따라 도는 수직 성분 b = ${tuple(m.b, DIGITS)}.`,
    `${moved} The part along the axis, a = ${tuple(m.a, DIGITS)}, stays; the perpendicular part, b = ${tuple(m.b, DIGITS)}, goes round a circle of radius ${num(m.radius, DIGITS)}.`,
  );
}
