// What `rotate-about-point` shows, in words (SceneParts.describe): the box turned about y by θ in the
// way(s) the mode shows — R·T about the origin (its corner edge stays on the y axis), T·R about its
// own centre (which stays at d) — with where each box's centre lands. Pure; numbers from logic.ts.
import { fmtAngle } from '../kit/format';
import { tuple } from '../kit/words';
import type { RotateAboutPointModel } from './logic';
import { tr } from '../../i18n/text';

/** Decimals of the scene's numbers (readout and description alike). */
export const DIGITS = 2;

export function describeRotateAboutPoint(m: RotateAboutPointModel, mode: 'composed' | 'at-once' | 'both'): string {
  const head = tr(`y축 회전 θ = ${fmtAngle(m.angleDeg)}`, `Rotation about y, θ = ${fmtAngle(m.angleDeg)}`);
  const from = tuple(m.centerGhost, DIGITS);
  const to = tuple(m.centerComposed, DIGITS);
  const composed = tr(
    `R·T는 원점을 지나는 축 둘레로 돌림, 박스 중심 ${from} → ${to}`,
    `R·T turns the box about an axis through the origin, its center ${from} → ${to}`,
  );
  const d = tuple(m.centerAtOnce, DIGITS);
  const atOnce = tr(`T·R은 박스 중심 둘레로 돌림, 중심은 d = ${d} 그대로`, `T·R turns it about its own center, which stays at d = ${d}`);
  if (mode === 'composed') return `${head}: ${composed}.`;
  if (mode === 'at-once') return `${head}: ${atOnce}.`;
  const same = m.same
    ? tr('회전이 없어 두 결과가 같음.', 'With no rotation the two results are the same.')
    : tr('회전 부분은 같고 위치만 다름.', 'The rotation parts are the same; only the positions differ.');
  return `${head}: ${composed}; ${atOnce}. ${same}`;
}
