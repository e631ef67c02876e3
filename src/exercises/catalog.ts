// Exercise ids, shared by the build step (validates `::: exercise` directives) and the runtime.
// Each names its slide problem in both languages (a `Text`: a missing English fails to compile).
import type { Text } from '../i18n/text';

export const EXERCISES = {
  'quat-basics': { ko: 'q = (2, 2, 0, 1): 크기, 정규화, 켤레, 역', en: 'q = (2, 2, 0, 1): norm, normalization, conjugate, inverse' },
  'quat-rotate-vector': { ko: 'p = (1, 1, 1) 을 축 (1, 0, −1) 로 60° 회전', en: 'Rotate p = (1, 1, 1) by 60° about the axis (1, 0, −1)' },
  'quat-from-axis-angle': { ko: 'z축 90°, y축 60°, y축 45° 사원수', en: 'Quaternions for 90° about z, 60° about y, 45° about y' },
  'quat-compose': { ko: 'Y축 45° 후 X축 90° 결합', en: '45° about Y then 90° about X, composed' },
  'angle-lerp': { ko: 'θ = 30°, φ = 390° 보간', en: 'Interpolating θ = 30° and φ = 390°' },
  'quat-two-vectors': { ko: '벡터 v₁ 을 v₂ 방향으로 돌리는 사원수', en: 'The quaternion turning v₁ toward v₂' },
} as const satisfies Record<string, Text>;

export type ExerciseId = keyof typeof EXERCISES;

/** True if `id` names an exercise. */
export function isExerciseId(id: string): id is ExerciseId {
  return Object.prototype.hasOwnProperty.call(EXERCISES, id);
}
