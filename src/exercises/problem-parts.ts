// Building blocks of the exercise generators: answer groups, the axis-angle steps and mistakes
// every quaternion exercise shares, and small text helpers for prompts and solutions.
import { quat, toRadians, vec, type Quat, type Vec3 } from '../math';
import { TOLERANCE, TOLERANCE_DEG, type AnswerGroup, type Mistake } from './check';
import type { AnswerKind } from './classify';
import { decimal, eq, eqQuat, eqVec, quatValues, tex, texInts } from './format';
import type { Step, Turn } from './problem-types';

export const QUAT_LABELS = ['w', 'x', 'y', 'z'] as const;
export const VEC_LABELS = ['x', 'y', 'z'] as const;
export const ANGLES = [30, 45, 60, 90, 120, 180] as const;
export const AXIS_NAMES = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] } as const satisfies Record<string, Vec3>;

export const SIGN_NOTE_SHORT =
  '사원수 답은 부호를 바꾼 −q 도 정답으로 받습니다: −q 는 반대 축 −r̂ 으로 360° − θ 만큼 도는 같은 회전이고, q p q⁻¹ 에서 부호가 두 번 곱해져 사라지기 때문입니다.';

// ---------------------------------------------------------------------------------------------
// Small helpers

export const P = (v: Vec3): Quat => ({ w: 0, x: v[0], y: v[1], z: v[2] });
export const neg = (xs: readonly number[]): number[] => xs.map((x) => -x);
export const same = (a: readonly number[], b: readonly number[], eps = 1e-9): boolean => a.every((x, i) => Math.abs(x - b[i]) <= eps);

export function quatGroup(
  id: string,
  legend: string,
  q: Quat,
  opts: { signFree: boolean; tolerance?: number; mistakes?: Mistake[]; messages?: Partial<Record<AnswerKind, string>> },
): AnswerGroup {
  return {
    id,
    legend,
    kind: 'quat',
    labels: QUAT_LABELS,
    expected: quatValues(q),
    tolerance: opts.tolerance ?? TOLERANCE,
    signFree: opts.signFree,
    unit: Math.abs(quat.norm(q) - 1) < 1e-9,
    mistakes: opts.mistakes,
    messages: opts.messages,
  };
}

export function vecGroup(id: string, legend: string, v: Vec3, tolerance: number, mistakes?: Mistake[]): AnswerGroup {
  return { id, legend, kind: 'vector', labels: VEC_LABELS, expected: [...v], tolerance, mistakes };
}

export function scalarGroup(id: string, legend: string, x: number, mistakes?: Mistake[]): AnswerGroup {
  return { id, legend, kind: 'scalar', labels: [''], expected: [x], tolerance: TOLERANCE, mistakes };
}

export function angleGroup(id: string, legend: string, deg: number, periodic: boolean, mistakes?: Mistake[]): AnswerGroup {
  return { id, legend, kind: 'angle', labels: [''], expected: [deg], tolerance: TOLERANCE_DEG, periodic, mistakes };
}

/** "z축" (or "Z축") for a named axis, else "축 $(1, 1, 0)$" (prompt text with inline KaTeX). */
export function axisText(t: Turn, upper = false): string {
  return t.name ? `${upper ? t.name.toUpperCase() : t.name}축` : `축 $${texInts(t.axis)}$`;
}

/** Plain-text axis name: "z축" or "축 (1, 1, 0)". */
export function axisPlain(t: Turn): string {
  return t.name ? `${t.name}축` : `축 ${plain3(t.axis)}`;
}

/** KaTeX for an angle in degrees. */
export const texDeg = (deg: number): string => `${decimal(deg)}^\\circ`;
/** texDeg, in parentheses when negative (after a product sign). */
export const texDegP = (deg: number): string => (deg < 0 ? `(${texDeg(deg)})` : texDeg(deg));
/** A plain-text number with a real minus sign. */
export const minus = (s: string): string => s.replace('-', '−');

/** Steps that build q = (cos θ/2, sin θ/2 · r̂) for one turn, with numbers from src/math. */
export function axisAngleSteps(t: Turn, sym: string): Step[] {
  const rhat = vec.normalize(t.axis);
  const q = quat.fromAxisAngle(t.axis, toRadians(t.angleDeg));
  const half = t.angleDeg / 2;
  const steps: Step[] = [];
  const len = vec.length(t.axis);
  if (Math.abs(len - 1) > 1e-12) {
    steps.push({
      text: '회전축을 먼저 정규화합니다.',
      tex: `\\hat{\\mathbf r} = \\frac{${texInts(t.axis)}}{${tex(len)}} ${eqVec(rhat)}`,
    });
  } else {
    steps.push({ text: '회전축은 이미 단위 벡터입니다.', tex: `\\hat{\\mathbf r} = ${texInts(t.axis)}` });
  }
  steps.push({
    text: `반각 θ/2 = ${decimal(half)}° 를 씁니다.`,
    tex: `w = \\cos(${texDeg(half)}) ${eq(q.w)},\\quad \\mathbf v = \\sin(${texDeg(half)})\\,\\hat{\\mathbf r} ${eqVec([q.x, q.y, q.z])}`,
  });
  steps.push({ text: '따라서', tex: `${sym} ${eqQuat(q)}` });
  return steps;
}

/** (cos h, sin h · r̂) for a half-angle of `h` radians about the unit axis `rhat`. */
const halfTurn = (h: number, rhat: Vec3): number[] => [Math.cos(h), Math.sin(h) * rhat[0], Math.sin(h) * rhat[1], Math.sin(h) * rhat[2]];

/**
 * Slips in "the quaternion of this turn": the full angle for the half, the axis not normalized,
 * and degrees and radians mixed up — the half-angle's degrees given to a calculator in radian
 * mode (cos(45) as 45 rad), or its radians to one in degree mode (cos(0.785) as 0.785°).
 */
export function axisAngleMistakes(t: Turn): Mistake[] {
  const rad = toRadians(t.angleDeg);
  const rhat = vec.normalize(t.axis);
  const s = Math.sin(rad / 2);
  const half = t.angleDeg / 2;
  const mixed = `도와 라디안이 섞였습니다: 반각 ${minus(decimal(half))}° 는 ${minus(decimal(toRadians(half), 4))} 라디안입니다. 계산기가 도(DEG) 모드인지 라디안(RAD) 모드인지 확인하세요`;
  return [
    { kind: 'half-angle', values: halfTurn(rad, rhat) },
    { kind: 'unnormalized-axis', values: [Math.cos(rad / 2), s * t.axis[0], s * t.axis[1], s * t.axis[2]] },
    { kind: 'degrees-radians', values: halfTurn(half, rhat), message: mixed },
    { kind: 'degrees-radians', values: halfTurn(toRadians(toRadians(half)), rhat), message: mixed },
  ];
}

/** A short plain-text tuple for sentences and legends: "(1.112, −0.725, 1.112)". */
export function plain3(v: readonly number[]): string {
  return `(${v.map((x) => decimal(x, 3).replace('-', '−')).join(', ')})`;
}
