// State → what the `two-vectors` scene draws (@slide quat-two-vectors, quat-two-vectors-parallel, quat-two-vectors-antiparallel):
// the quaternion that turns v1 onto v2 by the chosen formula, the axis
// r = v1 × v2, the angle θ = acos(v1·v2), and how well q v1 q⁻¹ lands on v2. Pure.
import { quat, toDegrees, vec, type Quat, type Vec3 } from '../../math';
import { tr } from '../../i18n/text';

/** basic: r̂ = v1×v2/|v1×v2|, θ = acos(v1·v2) (slide, fixed); stable: q = (s/2, r/s); robust: quat.fromUnitVectors. */
export type TwoVectorsFormula = 'basic' | 'stable' | 'robust';
export const FORMULAS: readonly TwoVectorsFormula[] = ['basic', 'stable', 'robust'];

export interface TwoVectorsState {
  readonly v1: Vec3;
  readonly v2: Vec3;
  readonly formula: TwoVectorsFormula;
}

export type TwoVectorsCase = 'zero' | 'parallel' | 'near-parallel' | 'antiparallel' | 'near-antiparallel' | 'general';

export interface FormulaResult {
  readonly q: Quat;
  /** |q v1 q⁻¹ − v2| (v's normalized): 0 when q does its job. */
  readonly error: number;
  /** |q| − 1. */
  readonly normError: number;
}

export interface TwoVectorsModel {
  /** Unit v1, v2 ((0, 0, 0) for a zero input). */
  readonly u1: Vec3;
  readonly u2: Vec3;
  /** v1·v2 (unit vectors), v1 × v2 and its length (= sin θ). */
  readonly dot: number;
  readonly cross: Vec3;
  readonly crossLength: number;
  /** r̂ = (v1 × v2)/|v1 × v2| or (0, 0, 0) when the cross product vanishes. */
  readonly rHat: Vec3;
  /** θ = acos(v1·v2) (clamped), degrees. */
  readonly thetaDeg: number;
  /** s = √(2(1 + v1·v2)) of the stable formula. */
  readonly s: number;
  /** The chosen formula's result, and all three for comparison. */
  readonly q: Quat;
  readonly chosen: FormulaResult;
  readonly results: Readonly<Record<TwoVectorsFormula, FormulaResult>>;
  /** q v1 q⁻¹ by the chosen q (where v1 lands). */
  readonly landed: Vec3;
  /** The rotation axis the chosen q actually uses (unit; (0, 0, 0) for no rotation). */
  readonly qAxis: Vec3;
  readonly case: TwoVectorsCase;
  /** Korean notes for the case and the chosen formula ('' when nothing to say). */
  readonly note: string;
}

/** Angle (radians) below which two directions count as "nearly" parallel or antiparallel here: 5°. */
export const NEAR = (5 * Math.PI) / 180;

function evaluate(f: TwoVectorsFormula, u1: Vec3, u2: Vec3): FormulaResult {
  const q =
    f === 'basic' ? quat.fromUnitVectorsBasic(u1, u2) : f === 'stable' ? quat.fromUnitVectorsStable(u1, u2) : quat.fromUnitVectors(u1, u2);
  return { q, error: vec.distance(quat.rotate(q, u1), u2), normError: quat.norm(q) - 1 };
}

export function twoVectorsModel(s: TwoVectorsState): TwoVectorsModel {
  const zero = vec.length(s.v1) === 0 || vec.length(s.v2) === 0;
  const u1: Vec3 = vec.length(s.v1) === 0 ? [0, 0, 0] : vec.normalize(s.v1);
  const u2: Vec3 = vec.length(s.v2) === 0 ? [0, 0, 0] : vec.normalize(s.v2);
  const dot = vec.dot(u1, u2);
  const cross = vec.cross(u1, u2);
  const crossLength = vec.length(cross);
  const rHat: Vec3 = crossLength === 0 ? [0, 0, 0] : vec.normalize(cross);
  const theta = zero ? 0 : Math.acos(Math.min(1, Math.max(-1, dot)));
  const results = {
    basic: evaluate('basic', u1, u2),
    stable: evaluate('stable', u1, u2),
    robust: evaluate('robust', u1, u2),
  };
  const chosen = results[s.formula];
  const q = chosen.q;
  const { axis, angle } = quat.toAxisAngle(quat.normalize(q));
  const qAxis: Vec3 = angle === 0 ? [0, 0, 0] : axis;
  // The angle between the directions, measured stably (atan2), decides the case.
  const between = zero ? 0 : vec.angleBetween(u1, u2);
  const kind: TwoVectorsCase = zero
    ? 'zero'
    : crossLength === 0 && dot > 0
      ? 'parallel'
      : crossLength === 0
        ? 'antiparallel'
        : between < NEAR
          ? 'near-parallel'
          : Math.PI - between < NEAR
            ? 'near-antiparallel'
            : 'general';
  return {
    u1,
    u2,
    dot,
    cross,
    crossLength,
    rHat,
    thetaDeg: toDegrees(theta),
    s: Math.sqrt(Math.max(0, 2 * (1 + dot))),
    q,
    chosen,
    results,
    landed: quat.rotate(q, u1),
    qAxis,
    case: kind,
    note: noteFor(kind, s.formula, chosen),
  };
}

function noteFor(c: TwoVectorsCase, f: TwoVectorsFormula, r: FormulaResult): string {
  const failed = r.error > 1e-6;
  switch (c) {
    case 'zero':
      return tr(
        '길이가 0 인 벡터는 방향이 없습니다: 항등 사원수 (1, 0, 0, 0) 를 씁니다.',
        'A vector of length 0 has no direction: the identity quaternion (1, 0, 0, 0) is used.',
      );
    case 'parallel':
      return tr(
        '두 벡터가 같은 방향: $v_1 \\times v_2 = 0$, 돌릴 필요가 없으므로 항등 사원수입니다.',
        'The two vectors point the same way: $v_1 \\times v_2 = 0$, and with nothing to turn, $q$ is the identity.',
      );
    case 'antiparallel':
      if (f === 'basic')
        return tr(
          '정반대 방향: $v_1 \\times v_2 = 0$ 이라 축을 정규화할 수 없습니다. basic 공식은 항등 사원수를 내놓아 $v_1$ 이 그대로 남습니다 (틀림).',
          'Exactly opposite: $v_1 \\times v_2 = 0$, so the axis cannot be normalized. The basic formula gives the identity and $v_1$ stays where it is (wrong).',
        );
      if (f === 'stable')
        return tr(
          '정반대 방향: $s = 0$ 이라 $r/s$ 를 계산할 수 없어, $v_1$ 에 직각인 축으로 180° 회전 $q = (0, \\hat a)$ 를 고릅니다.',
          'Exactly opposite: $s = 0$, so $r/s$ cannot be computed; it picks the 180° rotation $q = (0, \\hat a)$ about an axis perpendicular to $v_1$.',
        );
      return tr(
        '정반대 방향: 180° 회전축은 $v_1$ 에 직각인 아무 축이나 됩니다. fromUnitVectors 는 그중 하나를 고릅니다.',
        'Exactly opposite: any axis perpendicular to $v_1$ will do for the 180° rotation. fromUnitVectors picks one of them.',
      );
    case 'near-parallel':
      if (f === 'basic')
        return tr(
          '거의 평행: $v_1 \\cdot v_2$ 가 1 에 가까워 $\\arccos$ 가 자릿수를 잃습니다 ($\\theta$ 의 오차 $\\approx$ 반올림 $/ \\sin\\theta$). stable 공식 $(s/2, r/s)$ 은 $\\arccos$ 를 쓰지 않습니다.',
          'Nearly parallel: $v_1 \\cdot v_2$ is close to 1, so $\\arccos$ loses digits (the error in $\\theta$ $\\approx$ rounding $/ \\sin\\theta$). The stable formula $(s/2, r/s)$ does not use $\\arccos$.',
        );
      if (f === 'stable')
        return tr(
          '거의 평행: $s = \\sqrt{2(1 + v_1 \\cdot v_2)} \\approx 2$ 라 나눗셈이 안정적이고, $\\arccos$ 가 필요 없습니다.',
          'Nearly parallel: $s = \\sqrt{2(1 + v_1 \\cdot v_2)} \\approx 2$, so the division is stable, and no $\\arccos$ is needed.',
        );
      return tr(
        '거의 평행: fromUnitVectors 는 $\\cos(\\theta/2) = |v_1 + v_2|/2$, $\\sin(\\theta/2) = |v_1 - v_2|/2$ 를 $\\arccos$ 없이 구하고, 축은 $v_1 \\times (v_2 - v_1)$ 로 정규화합니다: 작은 각도에서도 정확합니다.',
        'Nearly parallel: fromUnitVectors finds $\\cos(\\theta/2) = |v_1 + v_2|/2$ and $\\sin(\\theta/2) = |v_1 - v_2|/2$ without $\\arccos$, and normalizes the axis $v_1 \\times (v_2 - v_1)$: accurate even for small angles.',
      );
    case 'near-antiparallel':
      if (f === 'stable')
        return tr(
          `거의 반대 방향: $s \\to 0$ 이라 $1 + v_1 \\cdot v_2$ 의 뺄셈에서 자릿수를 잃습니다${failed ? ' (결과가 $v_2$ 에서 벗어남)' : ''}. fromUnitVectors 는 $|v_1 - v_2|$, $|v_1 + v_2|$ 로 정확하게 계산합니다.`,
          `Nearly opposite: $s \\to 0$, so the subtraction in $1 + v_1 \\cdot v_2$ loses digits${failed ? ' (the result misses $v_2$)' : ''}. fromUnitVectors computes it accurately from $|v_1 - v_2|$ and $|v_1 + v_2|$.`,
        );
      if (f === 'basic')
        return tr(
          '거의 반대 방향: $v_1 \\cdot v_2 \\approx -1$ 에서 $\\arccos$ 가 자릿수를 잃고, 작은 외적을 정규화합니다.',
          'Nearly opposite: at $v_1 \\cdot v_2 \\approx -1$, $\\arccos$ loses digits, and a tiny cross product is normalized.',
        );
      return tr(
        '거의 반대 방향: fromUnitVectors 는 뺄셈 없이 $\\cos(\\theta/2)$, $\\sin(\\theta/2)$ 를 구해 정확합니다.',
        'Nearly opposite: fromUnitVectors finds $\\cos(\\theta/2)$ and $\\sin(\\theta/2)$ without a subtraction, so it is accurate.',
      );
    case 'general':
      return '';
  }
}
