// Building blocks of the exercise generators: answer groups, the axis-angle steps and mistakes
// every quaternion exercise shares, and small text helpers for prompts and solutions.
import { quat, toRadians, vec, type Quat, type Vec3 } from '../math';
import { TOLERANCE, TOLERANCE_DEG, type AnswerGroup, type Mistake } from './check';
import type { AnswerKind } from './classify';
import { decimal, eq, eqQuat, eqVec, quatValues, tex, texInts } from './format';
import type { Step, Turn } from './problem-types';
import { tr } from '../i18n/text';

export const QUAT_LABELS = ['w', 'x', 'y', 'z'] as const;
export const VEC_LABELS = ['x', 'y', 'z'] as const;
export const ANGLES = [30, 45, 60, 90, 120, 180] as const;
export const AXIS_NAMES = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] } as const satisfies Record<string, Vec3>;

export const SIGN_NOTE_SHORT = tr(
  '사원수 답은 부호를 바꾼 −q 도 정답으로 받습니다: −q 는 반대 축 −r̂ 으로 360° − θ 만큼 도는 같은 회전이고, q p q⁻¹ 에서 부호가 두 번 곱해져 사라지기 때문입니다.',
  '−q (every sign flipped) is accepted too: it turns by 360° − θ about −r̂, the same rotation, as its sign appears twice in q p q⁻¹ and cancels.',
);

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

/** "z축" (or "Z축") for a named axis, else "축 $(1, 1, 0)$" (prompt text with inline KaTeX); in English "the z axis", "the axis $(1, 1, 0)$". */
export function axisText(t: Turn, upper = false): string {
  if (t.name) {
    const n = upper ? t.name.toUpperCase() : t.name;
    return tr(`${n}축`, `the ${n} axis`);
  }
  return tr(`축 $${texInts(t.axis)}$`, `the axis $${texInts(t.axis)}$`);
}

/** Plain-text axis name: "z축" or "축 (1, 1, 0)" ("z axis", "axis (1, 1, 0)"). */
export function axisPlain(t: Turn): string {
  return t.name ? tr(`${t.name}축`, `${t.name} axis`) : tr(`축 ${plain3(t.axis)}`, `axis ${plain3(t.axis)}`);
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
      text: tr('회전축을 먼저 정규화합니다.', 'First normalize the rotation axis.'),
      tex: `\\hat{\\mathbf r} = \\frac{${texInts(t.axis)}}{${tex(len)}} ${eqVec(rhat)}`,
    });
  } else {
    steps.push({
      text: tr('회전축은 이미 단위 벡터입니다.', 'The rotation axis is already a unit vector.'),
      tex: `\\hat{\\mathbf r} = ${texInts(t.axis)}`,
    });
  }
  steps.push({
    text: tr(`반각 θ/2 = ${decimal(half)}° 를 씁니다.`, `Use the half-angle θ/2 = ${decimal(half)}°.`),
    tex: `w = \\cos(${texDeg(half)}) ${eq(q.w)},\\quad \\mathbf v = \\sin(${texDeg(half)})\\,\\hat{\\mathbf r} ${eqVec([q.x, q.y, q.z])}`,
  });
  steps.push({ text: tr('따라서', 'So'), tex: `${sym} ${eqQuat(q)}` });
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
  const halfDeg = minus(decimal(half));
  const halfRad = minus(decimal(toRadians(half), 4));
  const mixed = tr(
    `도와 라디안이 섞였습니다: 반각 ${halfDeg}° 는 ${halfRad} 라디안입니다. 계산기가 도(DEG) 모드인지 라디안(RAD) 모드인지 확인하세요`,
    `Degrees and radians are mixed up: the half-angle ${halfDeg}° is ${halfRad} radians. Check whether your calculator is in degree (DEG) or radian (RAD) mode`,
  );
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
