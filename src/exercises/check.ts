// Reads and judges one typed field against one expected number, within a tolerance. The answer
// groups' types live here too; what a whole group's answer is (right, −q, the conjugate, rounding…)
// is classify.ts's job. Pure: no DOM.
import { evaluate, type EvaluateOptions } from './expr';
import type { AnswerKind } from './classify';
import { tr } from '../i18n/text';

/** Absolute tolerance for answers computed directly (what a hand calculation to 3 decimals gives). */
export const TOLERANCE = 2e-3;
/** Absolute tolerance for answers reached through several rounded intermediate steps. */
export const TOLERANCE_DERIVED = 5e-3;
/** Tolerance for angles, in degrees. */
export const TOLERANCE_DEG = 0.05;
/** A wrong value within this many tolerances is "almost": a rounding problem. */
export const CLOSE_FACTOR = 10;
/** How far a number typed in radians may be from the answer in radians: rounding to two decimals, and a little. */
export const TOLERANCE_RAD = 6e-3;

/**
 * A slip a problem knows how to make from its own numbers (the classifier adds the generic ones:
 * −q, the conjugate, the (x, y, z, w) order, one sign, rounding). `message` is the line
 * the group shows when the typed answer is this one; without it, the kind's usual line.
 */
export interface Mistake {
  readonly kind: AnswerKind;
  readonly values: readonly number[];
  readonly message?: string;
}

/** One answer of a problem: a scalar, an angle (degrees), a vector or a quaternion. */
export interface AnswerGroup {
  readonly id: string;
  /** Legend, e.g. "q′ = q / |q| (정규화)" (`$…$` marks inline TeX). */
  readonly legend: string;
  readonly kind: 'scalar' | 'angle' | 'vector' | 'quat';
  /** One label per input field: 'w', 'x', 'y', 'z' for a quaternion, '' for a lone scalar. */
  readonly labels: readonly string[];
  readonly expected: readonly number[];
  /** Absolute tolerance per component (degrees for angles). */
  readonly tolerance: number;
  /** Quaternion answers that stand for a rotation: −q is accepted too. */
  readonly signFree?: boolean;
  /** The expected quaternion is a unit one: a right direction with the wrong length gets a hint. */
  readonly unit?: boolean;
  /** Angles equal modulo 360° are accepted. */
  readonly periodic?: boolean;
  readonly mistakes?: readonly Mistake[];
  /** This group's own line for a kind, in place of the usual one (e.g. the conjugate typed where q′ is asked). */
  readonly messages?: Partial<Record<AnswerKind, string>>;
}

export type FieldStatus = 'empty' | 'invalid' | 'correct' | 'close' | 'wrong';

export interface FieldCheck {
  readonly status: FieldStatus;
  /** Message for the field (empty when there is nothing to say). */
  readonly message: string;
  /** The parsed value (degrees for angle fields), when the input parsed. */
  readonly value?: number;
  /** Where a parse error is, 0-based. */
  readonly position?: number;
}

export const SIGN_NOTE = tr(
  '−q 도 정답입니다: q 와 −q 는 같은 회전입니다. −q 는 반대 축 −r̂ 으로 360° − θ 만큼 도는 회전이고, q p q⁻¹ 에서 부호가 두 번 곱해져 사라집니다.',
  '−q is right too: q and −q are the same rotation. −q turns by 360° − θ about the opposite axis −r̂, and in q p q⁻¹ its sign appears twice and cancels.',
);

export const MSG_FIELD_CORRECT = tr('정답', 'Correct');
export const MSG_CLOSE = tr(
  '거의 맞습니다: 소수 셋째 자리까지 정확히, 또는 √ 같은 식으로 입력하세요',
  'Almost: give three exact decimal places, or an expression such as √3/2',
);
export const MSG_WRONG = tr('다시 계산해 보세요', 'Check your calculation again');
export const MSG_RADIANS = tr(
  '라디안 값 같습니다: 도(°) 단위로 입력하세요 (π 를 쓰면 라디안으로 읽습니다)',
  'That looks like radians: enter degrees (°) (an expression with π is read as radians)',
);

/** Signed difference a − b of two angles in degrees, in (−180, 180]. */
export function angleDiffDeg(a: number, b: number): number {
  const d = (((a - b) % 360) + 360) % 360;
  return d > 180 ? d - 360 : d;
}

export type FieldRead = { ok: true; value: number } | { ok: false; empty: boolean; message: string; position: number };

/** Reads one field: the expression's value, in degrees for angle groups ("pi/3" reads as 60°). */
export function readField(input: string, kind: AnswerGroup['kind'], options?: EvaluateOptions): FieldRead {
  if (input.trim() === '') return { ok: false, empty: true, message: '', position: 0 };
  const r = evaluate(input, options);
  if (!r.ok) return { ok: false, empty: false, message: r.message, position: r.position };
  const value = kind === 'angle' && r.angleUnit === 'rad' ? (r.value * 180) / Math.PI : r.value;
  return { ok: true, value };
}

/** How far `value` is from `expected` in the group's units (modulo 360° for periodic angles). */
export function distance(group: AnswerGroup, value: number, expected: number): number {
  return group.kind === 'angle' && group.periodic ? Math.abs(angleDiffDeg(value, expected)) : Math.abs(value - expected);
}

/** The mark of one already-read value against one expected component: correct, close (rounding) or wrong. */
export function judgeValue(group: AnswerGroup, value: number, expected: number): FieldCheck {
  const d = distance(group, value, expected);
  if (d <= group.tolerance) return { status: 'correct', message: MSG_FIELD_CORRECT, value };
  if (d <= group.tolerance * CLOSE_FACTOR) return { status: 'close', message: MSG_CLOSE, value };
  return { status: 'wrong', message: MSG_WRONG, value };
}
