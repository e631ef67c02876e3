// Exercise ids, shared by the build step (validates `::: exercise` directives) and the runtime.

export const EXERCISES = {
  'quat-basics': 'q = (2, 2, 0, 1): 크기, 정규화, 켤레, 역',
  'quat-rotate-vector': 'p = (1, 1, 1) 을 축 (1, 0, −1) 로 60° 회전',
  'quat-from-axis-angle': 'z축 90°, y축 60°, y축 45° 사원수',
  'quat-compose': 'Y축 45° 후 X축 90° 결합',
  'angle-lerp': 'θ = 30°, φ = 390° 보간',
  'quat-two-vectors': '벡터 v₁ 을 v₂ 방향으로 돌리는 사원수',
} as const;

export type ExerciseId = keyof typeof EXERCISES;

/** True if `id` names an exercise. */
export function isExerciseId(id: string): id is ExerciseId {
  return Object.prototype.hasOwnProperty.call(EXERCISES, id);
}
