// The one classifier of answers: a group's typed answer in → what it is (right, −q, the
// conjugate, the (x, y, z, w) order, rounding, a known slip…), one Korean line for the group,
// and a mark per field that agrees with that line. The cards show it; a class poll can bin the
// class's answers by `kind` (KIND_LABELS names each bin). Pure: no DOM.
//
//   classify(group, inputs) → { status, kind, message, fields, negated }
//
// How an answer is matched, first match wins (so when two slips give the same numbers, the one
// higher in this list names it):
//   1. right: every field within the tolerance of the answer (or of −q, for a rotation: 'negated').
//   2. 'degrees-radians': right once a plain number inside cos/sin/tan is read as radians
//      (cos(0.785) typed where the field reads degrees).
//   3. the group's own slips (`group.mistakes`, each with its kind), then, for a quaternion,
//      −q (where −q is not accepted), the conjugate, −conjugate, the (x, y, z, w) order and its
//      −q; for an angle, the answer in radians and the same angle unreduced; then one component's
//      sign. All as typed first; then, for a rotation, its own slips and sign errors as their −q.
//   4. 'rounding': every field within CLOSE_FACTOR tolerances of the answer (also when |q| is
//      then off by a rounding's worth: that is not "not a unit quaternion").
//   5. 'not-unit': a unit quaternion's direction with another length.
//   6. a slip of step 3 typed with rounding (within CLOSE_FACTOR tolerances, the nearest one),
//      if some field is then clearly wrong.
//   7. 'unknown'.
// An answer with empty fields is judged on the fields typed ('incomplete' while they are right).
//
// The marks: each field is judged against the answer with the sign the verdict names — the
// conjugate against +q (w right, x y z wrong), −conjugate (−w, x, y, z) against +q (w wrong),
// −q against −q — so the fields marked wrong are the ones the message says to fix.
import {
  CLOSE_FACTOR,
  MSG_RADIANS,
  MSG_WRONG,
  SIGN_NOTE,
  TOLERANCE_RAD,
  angleDiffDeg,
  distance,
  judgeValue,
  readField,
  type AnswerGroup,
  type FieldCheck,
  type FieldRead,
  type FieldStatus,
} from './check';
import { decimal } from './format';
import { tr } from '../i18n/text';

/** What an answer is. The classifier's output; a class poll bins by it. */
export type AnswerKind =
  /** Nothing typed. */
  | 'empty'
  /** A field does not parse (the message is the parser's). */
  | 'invalid'
  /** Some fields typed, all right so far. */
  | 'incomplete'
  | 'right'
  /** −q: right for a rotation (the same rotation), a mistake where q itself is asked. */
  | 'negated'
  /** The answer up to rounding: typed to too few decimals. */
  | 'rounding'
  /** q* (= q⁻¹ for a unit q): the reverse rotation; for a vector, turned the other way. */
  | 'conjugate'
  /** −q* = (−w, x, y, z). */
  | 'negated-conjugate'
  /** (x, y, z, w) typed into the (w, x, y, z) fields. */
  | 'scalar-last'
  /** −q in (x, y, z, w) order. */
  | 'negated-scalar-last'
  /** θ where θ/2 belongs. */
  | 'half-angle'
  /** Degrees taken for radians or back: a calculator in the other mode, an angle typed in radians, cos(0.785) read as degrees. */
  | 'degrees-radians'
  /** The rotation axis used without normalizing it. */
  | 'unnormalized-axis'
  /** A unit quaternion's direction with another length. */
  | 'not-unit'
  /** The other composition order (world axes vs the box's own). */
  | 'other-order'
  /** One component's sign. */
  | 'sign-error'
  /** An angle, or an interpolation, left unreduced: φ not brought into [0°, 360°). */
  | 'unreduced'
  /** φ reduced where the plain interpolation of the numbers is asked. */
  | 'wrapped'
  /** |q|² for |q|. */
  | 'squared-norm'
  /** Inputs not normalized first (v₁ · v₂ for cos θ, the inverse of q for that of q′). */
  | 'not-normalized'
  /** v₂ × v₁ for v₁ × v₂. */
  | 'cross-order'
  /** The slide's misprinted formula. */
  | 'printed-formula'
  /** Wrong, and none of the above. */
  | 'unknown';

/** A short name per kind (a poll's bins). */
export const KIND_LABELS: { readonly [K in AnswerKind]: string } = {
  empty: tr('입력 없음', 'Nothing typed'),
  invalid: tr('식 오류', 'Invalid expression'),
  incomplete: tr('입력 중', 'Still typing'),
  right: tr('정답', 'Correct'),
  negated: '−q',
  rounding: tr('반올림', 'Rounding'),
  conjugate: tr('켤레 (반대 회전)', 'Conjugate (reverse rotation)'),
  'negated-conjugate': tr('−켤레', '−conjugate'),
  'scalar-last': tr('(x, y, z, w) 순서', '(x, y, z, w) order'),
  'negated-scalar-last': tr('(x, y, z, w) 순서의 −q', '−q in (x, y, z, w) order'),
  'half-angle': tr('반각 대신 전체 각', 'Full angle for half'),
  'degrees-radians': tr('도와 라디안 혼동', 'Degrees/radians mixed up'),
  'unnormalized-axis': tr('축 정규화 안 함', 'Axis not normalized'),
  'not-unit': tr('단위 사원수 아님', 'Not a unit quaternion'),
  'other-order': tr('곱의 순서 반대', 'Product in the other order'),
  'sign-error': tr('한 성분의 부호', 'One sign wrong'),
  unreduced: tr('줄이지 않은 각', 'Angle not reduced'),
  wrapped: tr('줄인 φ 로 보간', 'Interpolated the reduced φ'),
  'squared-norm': tr('제곱근 빠짐', 'Square root missing'),
  'not-normalized': tr('정규화 안 함', 'Not normalized'),
  'cross-order': tr('외적 순서 반대', 'Cross product reversed'),
  'printed-formula': tr('인쇄된 식 (오타)', 'Misprinted formula'),
  unknown: tr('기타 오답', 'Other wrong answer'),
};

export type GroupStatus = 'empty' | 'partial' | 'invalid' | 'correct' | 'wrong';

export interface GroupCheck {
  /** 'correct': accepted; 'partial': fields missing, the typed ones right; 'wrong': not accepted. */
  readonly status: GroupStatus;
  readonly kind: AnswerKind;
  /** One mark per field, judged against the answer with the sign the verdict names. */
  readonly fields: readonly FieldCheck[];
  /** The group's line (`$…$` marks inline TeX: render it, or read it through plainText). */
  readonly message: string;
  /** The fields were judged against −q. */
  readonly negated: boolean;
}

// ---------------------------------------------------------------------------------------------
// The kinds' usual lines

export const MSG_TRIG_RADIANS = tr(
  '삼각함수 안의 숫자는 도(°)로 읽습니다: 라디안이면 cos(π/4) 처럼 π 를 넣어 쓰거나, cos(45) 처럼 도로 쓰세요',
  'A number inside a trig function is read in degrees (°): for radians write π in it, as in cos(π/4), or use degrees, as in cos(45)',
);
const MSG_ROUNDING = tr(
  '거의 맞습니다: 반올림 오차입니다. 소수 셋째 자리까지 정확히, 또는 √ 같은 식으로 입력하세요',
  'Almost: a rounding error. Give three exact decimal places, or an expression such as √3/2',
);

/** The usual line of `kind` for `group` (its own `messages` come first). */
function usualMessage(group: AnswerGroup, kind: AnswerKind, field = -1): string {
  const rotation = group.kind === 'quat' && group.signFree === true;
  const label = field >= 0 ? group.labels[field] : '';
  switch (kind) {
    case 'negated':
      return rotation
        ? tr(`정답입니다. ${SIGN_NOTE}`, `Correct. ${SIGN_NOTE}`)
        : tr(
            '부호가 모두 반대입니다: −q 는 같은 회전을 나타내지만, 여기서는 이 사원수 그 자체를 구합니다',
            'Every sign is flipped: −q stands for the same rotation, but here the quaternion itself is asked for',
          );
    case 'conjugate':
      if (group.kind === 'vector') return tr('반대 방향으로 돌렸습니다', 'Turned the other way');
      return rotation
        ? tr(
            '벡터 부분 (x, y, z) 의 부호가 반대입니다: 그것은 켤레 q* = q⁻¹, 곧 반대 방향으로 도는 회전입니다',
            'The vector part (x, y, z) has the wrong sign: that is the conjugate q* = q⁻¹, the rotation the other way',
          )
        : tr(
            '벡터 부분 (x, y, z) 의 부호가 반대입니다: 그것은 켤레입니다',
            'The vector part (x, y, z) has the wrong sign: that is the conjugate',
          );
    case 'negated-conjugate':
      return rotation
        ? tr(
            'w 의 부호가 반대입니다: (−w, x, y, z) 는 −q* 로, 켤레 q* 와 같은 반대 방향 회전입니다',
            'w has the wrong sign: (−w, x, y, z) is −q*, the same reverse rotation as the conjugate q*',
          )
        : tr('w 의 부호가 반대입니다', 'w has the wrong sign');
    case 'scalar-last':
      return tr(
        '(x, y, z, w) 순서로 썼습니다: 여기서는 (w, x, y, z) 순서이므로 스칼라 w 를 첫 칸에 쓰세요',
        'Written in (x, y, z, w) order: here the order is (w, x, y, z), so the scalar w goes in the first field',
      );
    case 'negated-scalar-last':
      return rotation
        ? tr(
            '(x, y, z, w) 순서로, 부호를 모두 바꾼 −q 를 썼습니다: 여기서는 (w, x, y, z) 순서이므로 스칼라 w 를 첫 칸에 쓰세요',
            'Written as −q (every sign flipped) in (x, y, z, w) order: here the order is (w, x, y, z), so the scalar w goes in the first field',
          )
        : tr(
            '(x, y, z, w) 순서로, 부호도 모두 반대로 썼습니다: 스칼라 w 를 첫 칸에 쓰고 부호는 그대로 두세요',
            'Written in (x, y, z, w) order with every sign flipped: put the scalar w in the first field and keep the signs',
          );
    case 'half-angle':
      return tr(
        'θ 가 아니라 반각 θ/2 를 씁니다: w = cos(θ/2), v = sin(θ/2)·r̂',
        'Use the half-angle θ/2, not θ: w = cos(θ/2), v = sin(θ/2)·r̂',
      );
    case 'degrees-radians':
      return group.kind === 'angle'
        ? MSG_RADIANS
        : tr(
            '도와 라디안이 섞였습니다: 계산기가 도(DEG) 모드인지 라디안(RAD) 모드인지 확인하세요',
            'Degrees and radians are mixed up: check whether your calculator is in degree (DEG) or radian (RAD) mode',
          );
    case 'unnormalized-axis':
      return tr('회전축을 먼저 정규화하세요: r̂ = r / |r|', 'Normalize the rotation axis first: r̂ = r / |r|');
    case 'other-order':
      return tr(
        '곱하는 순서가 반대입니다: 월드 축 기준과 박스의 로컬 축 기준은 곱의 순서가 다릅니다',
        "The product is in the other order: turning about a world axis and about the box's local axis multiply in different orders",
      );
    case 'sign-error':
      return label
        ? tr(`${label} 의 부호가 반대입니다: 그 칸만 다시 확인하세요`, `${label} has the wrong sign: check just that field again`)
        : tr('부호가 반대입니다', 'The sign is wrong');
    case 'unreduced':
      return tr('같은 각이지만 0° 이상 360° 미만으로 줄이세요', 'The same angle, but reduce it to at least 0° and below 360°');
    case 'wrapped':
      return tr(
        '그것은 φ 를 [0°, 360°) 로 줄인 뒤의 값입니다: 여기서는 주어진 φ 그대로 계산합니다',
        'That is the value after reducing φ to [0°, 360°): here, compute with φ as given',
      );
    case 'squared-norm':
      return tr('제곱근을 씌우세요', 'Take the square root');
    case 'not-normalized':
      return tr('먼저 정규화하세요', 'Normalize first');
    case 'cross-order':
      return tr('외적 순서가 반대입니다', 'The cross product is in the wrong order');
    case 'printed-formula':
      return tr(
        '슬라이드에 인쇄된 식 (오타) 을 쓴 것 같습니다: 풀이의 정정된 식을 보세요',
        'This looks like the formula printed on the slide (a typo): see the corrected formula in the solution',
      );
    case 'rounding':
      return MSG_ROUNDING;
    case 'right':
      return tr('정답입니다', 'Correct');
    case 'incomplete':
      return tr('지금까지 맞습니다', 'Right so far');
    case 'not-unit':
    case 'empty':
    case 'invalid':
    case 'unknown':
      return '';
  }
}

// ---------------------------------------------------------------------------------------------
// Candidates: the answers a kind stands for

interface Candidate {
  readonly kind: AnswerKind;
  readonly values: readonly number[];
  readonly message?: string;
  /** The sign of the answer its fields are judged against when it is typed as it is. */
  readonly ref: 1 | -1;
  /** Also typed as its −q (a rotation's slips). */
  readonly signFree: boolean;
  /** Its own tolerance (an answer in radians), instead of the group's; then not matched with rounding. */
  readonly tolerance?: number;
  /** Compared modulo 360° (an angle left unreduced). */
  readonly modulo?: boolean;
  /** The component whose sign it flips (a sign error). */
  readonly field?: number;
}

const neg = (xs: readonly number[]): number[] => xs.map((x) => -x);

/** The generic slips of `group` (after its own), in the order they are tried. */
function genericCandidates(group: AnswerGroup): Candidate[] {
  const e = group.expected;
  const out: Candidate[] = [];
  const rotation = group.signFree === true;
  if (group.kind === 'quat') {
    const [w, x, y, z] = e;
    if (!rotation) out.push({ kind: 'negated', values: neg(e), ref: 1, signFree: false });
    out.push({ kind: 'conjugate', values: [w, -x, -y, -z], ref: 1, signFree: false });
    out.push({ kind: 'negated-conjugate', values: [-w, x, y, z], ref: 1, signFree: false });
    out.push({ kind: 'scalar-last', values: [x, y, z, w], ref: 1, signFree: false });
    out.push({ kind: 'negated-scalar-last', values: [-x, -y, -z, -w], ref: -1, signFree: false });
  }
  if (group.kind === 'angle') {
    // Radians typed where degrees are read (3.67 for 210°).
    const rad = (e[0] * Math.PI) / 180;
    const forms = group.periodic
      ? [rad, rad - 2 * Math.PI * Math.floor(rad / (2 * Math.PI)), Math.atan2(Math.sin(rad), Math.cos(rad))]
      : [rad];
    for (const r of forms) out.push({ kind: 'degrees-radians', values: [r], ref: 1, signFree: false, tolerance: TOLERANCE_RAD });
    // The same angle, not reduced (390° for 30°).
    if (!group.periodic) out.push({ kind: 'unreduced', values: [e[0]], ref: 1, signFree: false, modulo: true });
  }
  e.forEach((v, i) => {
    if (Math.abs(v) <= group.tolerance * CLOSE_FACTOR) return;
    const values = e.map((u, j) => (j === i ? -u : u));
    out.push({ kind: 'sign-error', values, ref: 1, signFree: rotation, field: i });
  });
  return out;
}

function candidateDistance(group: AnswerGroup, c: Candidate, values: readonly number[], sign: number): number {
  let worst = 0;
  values.forEach((v, i) => {
    const t = sign * c.values[i];
    const d = c.modulo ? Math.abs(angleDiffDeg(v, t)) : c.tolerance !== undefined ? Math.abs(v - t) : distance(group, v, t);
    worst = Math.max(worst, d);
  });
  return worst;
}

/** Whether two answers are the same within `tol` (modulo 360° for periodic angles). */
function same(group: AnswerGroup, a: readonly number[], b: readonly number[], tol: number): boolean {
  return a.every((x, i) => distance(group, x, b[i]) <= tol);
}

/**
 * The group's candidates in order: its own slips, then the generic ones; a slip that is the answer
 * up to rounding (it could not be told from it), or the numbers of an earlier slip, is left out.
 */
function candidates(group: AnswerGroup): Candidate[] {
  const rotation = group.signFree === true;
  const close = group.tolerance * CLOSE_FACTOR;
  const right = [group.expected, ...(rotation ? [neg(group.expected)] : [])];
  const own: Candidate[] = (group.mistakes ?? [])
    .filter((m) => m.values.length === group.expected.length && m.values.every(Number.isFinite))
    .map((m) => ({ kind: m.kind, values: m.values, message: m.message, ref: 1, signFree: rotation }));
  const out: Candidate[] = [];
  for (const c of [...own, ...genericCandidates(group)]) {
    if (!c.modulo && c.tolerance === undefined && right.some((r) => same(group, c.values, r, close))) continue;
    if (c.tolerance !== undefined && right.some((r) => same(group, c.values, r, group.tolerance))) continue;
    // An earlier slip with the same numbers names them; one that is only its −q does not (the
    // classifier tries every slip as typed before any as its −q).
    const taken = out.some((o) => !o.modulo && same(group, o.values, c.values, group.tolerance));
    if (!taken) out.push(c);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// The classifier

const status = (fields: readonly FieldCheck[], s: FieldStatus): number => fields.filter((f) => f.status === s).length;

/** The fields judged against `sign` × the answer (parse errors and empty fields as they are). */
function marks(group: AnswerGroup, reads: readonly FieldRead[], sign: number): FieldCheck[] {
  return reads.map((r, i) => {
    if (!r.ok) return r.empty ? { status: 'empty', message: '' } : { status: 'invalid', message: r.message, position: r.position };
    return judgeValue(group, r.value, sign * group.expected[i]);
  });
}

/** The sign of the answer most typed fields agree with (+ on a tie). */
function majoritySign(group: AnswerGroup, reads: readonly FieldRead[]): 1 | -1 {
  if (!group.signFree) return 1;
  const wrong = (s: number) => {
    const fields = marks(group, reads, s);
    return status(fields, 'wrong') + status(fields, 'close') / 2;
  };
  return wrong(-1) < wrong(1) ? -1 : 1;
}

/** A field's reading with plain numbers inside cos/sin/tan taken as radians, when that differs from its reading. */
function radianReading(input: string, kind: AnswerGroup['kind'], read: FieldRead): FieldRead | null {
  if (!read.ok || !/(sin|cos|tan)/i.test(input)) return null;
  const alt = readField(input, kind, { trigRadians: true });
  return alt.ok && Math.abs(alt.value - read.value) > 1e-9 ? alt : null;
}

interface Verdict {
  readonly kind: AnswerKind;
  readonly sign: 1 | -1;
  readonly message?: string;
  readonly field?: number;
}

function result(group: AnswerGroup, reads: readonly FieldRead[], v: Verdict, st: GroupStatus): GroupCheck {
  let fields = marks(group, reads, v.sign);
  const message = lineFor(group, v, reads);
  // A lone field shows the group's line itself: one line, never two that disagree.
  if (fields.length === 1 && (st === 'wrong' || st === 'invalid') && fields[0].status !== 'invalid') fields = [{ ...fields[0], message }];
  const negated = v.sign < 0 && group.expected.some((t) => Math.abs(t) > group.tolerance);
  return { status: st, kind: v.kind, fields, message, negated };
}

function lineFor(group: AnswerGroup, v: Verdict, reads: readonly FieldRead[]): string {
  const own = group.messages?.[v.kind];
  if (own) return own;
  if (v.message) return v.message;
  if (v.kind === 'rounding') {
    const values = reads.map((r) => (r.ok ? r.value : NaN));
    const len = Math.hypot(...values);
    if (group.kind === 'quat' && group.unit && values.every(Number.isFinite) && Math.abs(len - 1) > group.tolerance) {
      return tr(
        `거의 맞습니다: 반올림 오차입니다 (|q| ≈ ${len.toFixed(3)} 인 것도 반올림 때문입니다). 소수 셋째 자리까지 정확히, 또는 √ 같은 식으로 입력하세요`,
        `Almost: a rounding error (|q| ≈ ${len.toFixed(3)} is off because of rounding too). Give three exact decimal places, or an expression such as √3/2`,
      );
    }
  }
  if (v.kind === 'incomplete' && v.sign < 0) return tr('지금까지 맞습니다 (−q 로 확인 중)', 'Right so far (checked as −q)');
  if (v.kind === 'unknown') {
    if (group.expected.length === 1) return MSG_WRONG;
    return reads.every((r) => r.ok)
      ? tr('틀린 성분이 있습니다: 표시된 칸을 다시 계산해 보세요', 'Some components are wrong: check the marked fields again')
      : tr('표시된 칸을 다시 계산해 보세요', 'Check the marked fields again');
  }
  return usualMessage(group, v.kind, v.field ?? -1);
}

/**
 * Classifies one group's typed answer (one string per field; numbers may be given as strings).
 * Never throws; bad input is an 'invalid' verdict with the parser's message.
 */
export function classify(group: AnswerGroup, inputs: readonly string[]): GroupCheck {
  const texts = group.expected.map((_, i) => String(inputs[i] ?? ''));
  const reads = texts.map((s) => readField(s, group.kind));
  const signs: (1 | -1)[] = group.signFree ? [1, -1] : [1];

  if (reads.some((r) => !r.ok && !r.empty)) {
    const fields = marks(group, reads, majoritySign(group, reads));
    const first = fields.find((f) => f.status === 'invalid') as FieldCheck;
    return { status: 'invalid', kind: 'invalid', fields, message: first.message, negated: false };
  }
  if (reads.every((r) => !r.ok)) return { status: 'empty', kind: 'empty', fields: marks(group, reads, 1), message: '', negated: false };

  const values = reads.map((r) => (r.ok ? r.value : NaN));
  const typed = values.map((v) => Number.isFinite(v));
  const complete = typed.every(Boolean);
  const close = group.tolerance * CLOSE_FACTOR;
  const within = (vals: readonly number[], target: readonly number[], tol: number) =>
    vals.every((v, i) => !typed[i] || distance(group, v, target[i]) <= tol);
  const answer = (s: number) => group.expected.map((e) => s * e);

  // 1. Right (or −q for a rotation), on the fields typed.
  for (const s of signs) {
    if (!within(values, answer(s), group.tolerance)) continue;
    if (!complete) return result(group, reads, { kind: 'incomplete', sign: s }, 'partial');
    return result(group, reads, { kind: s > 0 ? 'right' : 'negated', sign: s }, 'correct');
  }

  // 2. Right once cos(0.785) is read in radians.
  const alt = texts.map((t, i) => radianReading(t, group.kind, reads[i]));
  if (alt.some(Boolean)) {
    const altValues = values.map((v, i) => {
      const a = alt[i];
      return a && a.ok ? a.value : v;
    });
    for (const s of signs) {
      if (within(altValues, answer(s), close))
        return result(group, reads, { kind: 'degrees-radians', sign: s, message: MSG_TRIG_RADIANS }, 'wrong');
    }
  }

  const list = candidates(group);
  if (complete) {
    // 3. A known slip, exactly: each as it is typed first, then a rotation's slips as their −q (the
    // conjugate of a 120° turn is also −q of its full-angle slip: the literal slip names it).
    for (const s of signs) {
      for (const c of list) {
        if (s < 0 && !c.signFree) continue;
        if (candidateDistance(group, c, values, s) <= (c.tolerance ?? group.tolerance)) {
          return result(group, reads, { kind: c.kind, sign: (s * c.ref) as 1 | -1, message: c.message, field: c.field }, 'wrong');
        }
      }
    }
  }

  // 4. Rounding.
  for (const s of signs) {
    if (within(values, answer(s), close)) return result(group, reads, { kind: 'rounding', sign: s }, 'wrong');
  }
  if (!complete) return result(group, reads, { kind: 'unknown', sign: majoritySign(group, reads) }, 'wrong');

  // 5. The right direction with another length.
  if (group.kind === 'quat' && group.unit) {
    const len = Math.hypot(...values);
    if (len > 1e-9 && Math.abs(len - 1) > group.tolerance) {
      const scaled = values.map((v) => v / len);
      for (const s of signs) {
        if (within(scaled, answer(s), close)) {
          const message = tr(
            `방향은 맞지만 단위 사원수가 아닙니다 (|q| ≈ ${decimal(len, 3)}): 크기로 나누어 |q| = 1 로 만드세요`,
            `The direction is right, but it is not a unit quaternion (|q| ≈ ${decimal(len, 3)}): divide by its norm to make |q| = 1`,
          );
          return result(group, reads, { kind: 'not-unit', sign: s, message }, 'wrong');
        }
      }
    }
  }

  // 6. A known slip typed with rounding: the nearest, if it leaves a field clearly wrong.
  let best: { c: Candidate; s: 1 | -1; d: number } | null = null;
  for (const c of list) {
    if (c.tolerance !== undefined) continue;
    for (const s of c.signFree ? signs : [1 as const]) {
      const d = candidateDistance(group, c, values, s);
      if (d <= close && (!best || d < best.d)) best = { c, s, d };
    }
  }
  if (best) {
    const sign = (best.s * best.c.ref) as 1 | -1;
    if (status(marks(group, reads, sign), 'wrong') > 0) {
      return result(group, reads, { kind: best.c.kind, sign, message: best.c.message, field: best.c.field }, 'wrong');
    }
  }

  return result(group, reads, { kind: 'unknown', sign: majoritySign(group, reads) }, 'wrong');
}

/** A line without its TeX marks, for a screen reader or a plain-text list: "$q_{y}$ 가" → "q y 가". */
export function plainText(s: string): string {
  return s.replace(/\$([^$]+)\$/g, (_, tex: string) =>
    tex
      .replace(/\\(?:[a-zA-Z]+|[,;:! ])\s*/g, ' ')
      .replace(/[_^{}]/g, (c) => (c === '_' || c === '^' ? ' ' : ''))
      .replace(/\s+/g, ' ')
      .trim(),
  );
}
