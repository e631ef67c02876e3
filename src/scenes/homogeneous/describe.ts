// What `homogeneous` shows, in words (SceneParts.describe): M's rotation and translation, the point
// (h = 1) turned and moved, the vector (h = 0) only turned. Pure; numbers from logic.ts.
import { lang } from '../../i18n/lang';
import { tuple, turnWords } from '../kit/words';
import type { HomogeneousModel, HomogeneousState } from './logic';

/** Decimals of the scene's numbers (readout and description alike). */
export const DIGITS = 2;

export function describeHomogeneous(s: HomogeneousState, m: HomogeneousModel): string {
  const turn = turnWords([0, 1, 0], s.angle, DIGITS);
  if (lang() === 'en') {
    const how = turn === 'no rotation' ? 'no rotation, then' : `a rotation of ${turn}, then`;
    return (
      `M is ${how} a translation by d = ${tuple(s.translate, DIGITS)}. ` +
      `Point p (h = 1): ${tuple(m.point, DIGITS)} → Mp = ${tuple(m.pointOut, DIGITS)}; vector v (h = 0): ${tuple(m.vector, DIGITS)} → Mv = ${tuple(m.vectorOut, DIGITS)}, rotated only, not translated.`
    );
  }
  return (
    `M은 ${turn === '회전 없음' ? '회전 없이' : `${turn}한 뒤`} d = ${tuple(s.translate, DIGITS)}만큼 이동. ` +
    `점 p (h = 1): ${tuple(m.point, DIGITS)} → Mp = ${tuple(m.pointOut, DIGITS)}; 벡터 v (h = 0): ${tuple(m.vector, DIGITS)} → Mv = ${tuple(m.vectorOut, DIGITS)}, 이동 없이 회전만.`
  );
}
