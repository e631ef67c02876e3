// What `rotate-about-point` shows, in words (SceneParts.describe): the box turned about y by θ in the
// way(s) the mode shows — R·T about the origin (its corner edge stays on the y axis), T·R about its
// own centre (which stays at d) — with where each box's centre lands. Pure; numbers from logic.ts.
import { fmtAngle } from '../kit/format';
import { tuple } from '../kit/words';
import type { RotateAboutPointModel } from './logic';

/** Decimals of the scene's numbers (readout and description alike). */
export const DIGITS = 2;

export function describeRotateAboutPoint(m: RotateAboutPointModel, mode: 'composed' | 'at-once' | 'both'): string {
  const head = `y축 회전 θ = ${fmtAngle(m.angleDeg)}`;
  const composed = `R·T는 원점을 지나는 축 둘레로 돌림, 박스 중심 ${tuple(m.centerGhost, DIGITS)} → ${tuple(m.centerComposed, DIGITS)}`;
  const atOnce = `T·R은 박스 중심 둘레로 돌림, 중심은 d = ${tuple(m.centerAtOnce, DIGITS)} 그대로`;
  if (mode === 'composed') return `${head}: ${composed}.`;
  if (mode === 'at-once') return `${head}: ${atOnce}.`;
  return `${head}: ${composed}; ${atOnce}. ${m.same ? '회전이 없어 두 결과가 같음.' : '회전 부분은 같고 위치만 다름.'}`;
}
