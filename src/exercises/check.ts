// Checks typed answers against expected values: within a tolerance, per component, and for
// rotation quaternions up to sign (q and −q are one rotation). Pure: no DOM.
import { evaluate } from './expr';

/** Absolute tolerance for answers computed directly (what a hand calculation to 3 decimals gives). */
export const TOLERANCE = 2e-3;
/** Absolute tolerance for answers reached through several rounded intermediate steps. */
export const TOLERANCE_DERIVED = 5e-3;
/** Tolerance for angles, in degrees. */
export const TOLERANCE_DEG = 0.05;
/** A wrong value within this many tolerances is reported as "almost": a rounding problem. */
const CLOSE_FACTOR = 10;

/** A typical mistake: when every component matches it, the group's message says what went wrong. */
export interface Mistake {
  readonly values: readonly number[];
  readonly message: string;
}

/** One answer of a problem: a scalar, an angle (degrees), a vector or a quaternion. */
export interface AnswerGroup {
  readonly id: string;
  /** Plain-text Korean legend, e.g. "정규화 q′ = q / |q|". */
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
}

export type FieldStatus = 'empty' | 'invalid' | 'correct' | 'close' | 'wrong';

export interface FieldCheck {
  readonly status: FieldStatus;
  /** Korean message for the field (empty when there is nothing to say). */
  readonly message: string;
  /** The parsed value (degrees for angle fields), when the input parsed. */
  readonly value?: number;
  /** Where a parse error is, 0-based. */
  readonly position?: number;
}

export type GroupStatus = 'empty' | 'partial' | 'invalid' | 'correct' | 'wrong';

export interface GroupCheck {
  readonly status: GroupStatus;
  readonly fields: readonly FieldCheck[];
  /** Korean summary for the group (shown under it and announced). */
  readonly message: string;
  /** True when the answer was accepted as −q. */
  readonly negated: boolean;
}

export const SIGN_NOTE =
  '−q 도 정답입니다: q 와 −q 는 같은 회전입니다. −q 는 반대 축 −r̂ 으로 360° − θ 만큼 도는 회전이고, q p q⁻¹ 에서 부호가 두 번 곱해져 사라집니다.';

const MSG_CORRECT = '정답';
const MSG_CLOSE = '거의 맞습니다: 소수 셋째 자리까지 정확히, 또는 √ 같은 식으로 입력하세요';
const MSG_WRONG = '다시 계산해 보세요';
const MSG_RADIANS = '라디안 값 같습니다: 도(°) 단위로 입력하세요 (π 를 쓰면 라디안으로 읽습니다)';

/** Signed difference a − b of two angles in degrees, in (−180, 180]. */
export function angleDiffDeg(a: number, b: number): number {
  const d = (((a - b) % 360) + 360) % 360;
  return d > 180 ? d - 360 : d;
}

/** Reads one field: the expression's value, in degrees for angle groups ("pi/3" reads as 60°). */
export function readField(
  input: string,
  kind: AnswerGroup['kind'],
): { ok: true; value: number } | { ok: false; empty: boolean; message: string; position: number } {
  if (input.trim() === '') return { ok: false, empty: true, message: '', position: 0 };
  const r = evaluate(input);
  if (!r.ok) return { ok: false, empty: false, message: r.message, position: r.position };
  const value = kind === 'angle' && r.angleUnit === 'rad' ? (r.value * 180) / Math.PI : r.value;
  return { ok: true, value };
}

function distance(group: AnswerGroup, value: number, expected: number): number {
  return group.kind === 'angle' && group.periodic ? Math.abs(angleDiffDeg(value, expected)) : Math.abs(value - expected);
}

/** Checks one already-read value against one expected component. */
function judge(group: AnswerGroup, value: number, expected: number): FieldCheck {
  const d = distance(group, value, expected);
  if (d <= group.tolerance) return { status: 'correct', message: MSG_CORRECT, value };
  if (d <= group.tolerance * CLOSE_FACTOR) return { status: 'close', message: MSG_CLOSE, value };
  if (group.kind === 'angle' && Math.abs(distance(group, (value * 180) / Math.PI, expected)) <= group.tolerance) {
    return { status: 'wrong', message: MSG_RADIANS, value };
  }
  return { status: 'wrong', message: MSG_WRONG, value };
}

/** Checks a single typed answer against one expected number (tolerance in the group's units). */
export function checkField(group: AnswerGroup, input: string, expected: number): FieldCheck {
  const r = readField(input, group.kind);
  if (!r.ok) return r.empty ? { status: 'empty', message: '' } : { status: 'invalid', message: r.message, position: r.position };
  return judge(group, r.value, expected);
}

function matchesAll(group: AnswerGroup, values: readonly (number | undefined)[], target: readonly number[]): boolean {
  return target.every((t, i) => values[i] !== undefined && distance(group, values[i] as number, t) <= group.tolerance);
}

/**
 * Checks the inputs of one answer group. For a sign-free quaternion the sign is chosen to agree
 * with most of the fields typed so far, so a student who started with −q is judged against −q.
 */
export function checkGroup(group: AnswerGroup, inputs: readonly string[]): GroupCheck {
  const n = group.expected.length;
  const reads = group.expected.map((_, i) => readField(inputs[i] ?? '', group.kind));
  const values = reads.map((r) => (r.ok ? r.value : undefined));

  let sign = 1;
  if (group.signFree) {
    const score = (s: number) =>
      group.expected.reduce((acc, e, i) => {
        const v = values[i];
        return acc + (v !== undefined && distance(group, v, s * e) <= group.tolerance * CLOSE_FACTOR ? 1 : 0);
      }, 0);
    if (score(-1) > score(1)) sign = -1;
  }
  const target = group.expected.map((e) => sign * e);

  const fields: FieldCheck[] = reads.map((r, i) => {
    if (!r.ok) return r.empty ? { status: 'empty', message: '' } : { status: 'invalid', message: r.message, position: r.position };
    return judge(group, r.value, target[i]);
  });

  const negated = sign < 0 && target.some((t) => Math.abs(t) > group.tolerance);
  const count = (s: FieldStatus) => fields.filter((f) => f.status === s).length;
  if (count('invalid') > 0) {
    const first = fields.find((f) => f.status === 'invalid') as FieldCheck;
    return { status: 'invalid', fields, message: first.message, negated };
  }
  if (count('empty') === n) return { status: 'empty', fields, message: '', negated: false };
  if (count('correct') === n) {
    return { status: 'correct', fields, message: negated ? `정답입니다. ${SIGN_NOTE}` : '정답입니다', negated };
  }
  if (count('wrong') === 0 && count('close') === 0) {
    return { status: 'partial', fields, message: negated ? '지금까지 맞습니다 (−q 로 확인 중)' : '지금까지 맞습니다', negated };
  }
  return { status: 'wrong', fields, message: diagnose(group, values, fields), negated };
}

/** The group-level message for a wrong answer: a known mistake, an unnormalized quaternion, or a generic hint. */
function diagnose(group: AnswerGroup, values: readonly (number | undefined)[], fields: readonly FieldCheck[]): string {
  const complete = values.every((v) => v !== undefined);
  if (complete) {
    for (const m of group.mistakes ?? []) {
      if (
        matchesAll(group, values, m.values) ||
        (group.signFree &&
          matchesAll(
            group,
            values,
            m.values.map((x) => -x),
          ))
      )
        return m.message;
    }
    if (group.unit && group.kind === 'quat') {
      const v = values as number[];
      const len = Math.hypot(...v);
      if (len > 1e-9 && Math.abs(len - 1) > group.tolerance) {
        const scaled = v.map((x) => x / len);
        if (
          matchesAll(group, scaled, group.expected) ||
          (group.signFree &&
            matchesAll(
              group,
              scaled,
              group.expected.map((x) => -x),
            ))
        ) {
          return `방향은 맞지만 단위 사원수가 아닙니다 (|q| ≈ ${len.toFixed(3)}): 크기로 나누어 |q| = 1 로 만드세요`;
        }
      }
    }
  }
  if (fields.some((f) => f.status === 'close') && !fields.some((f) => f.status === 'wrong')) return MSG_CLOSE;
  const radians = fields.find((f) => f.message === MSG_RADIANS);
  if (radians) return MSG_RADIANS;
  if (group.expected.length === 1) return MSG_WRONG;
  return complete ? '틀린 성분이 있습니다: 표시된 칸을 다시 계산해 보세요' : '표시된 칸을 다시 계산해 보세요';
}
