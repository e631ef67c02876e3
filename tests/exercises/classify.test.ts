// The classifier of answers (src/exercises/classify.ts): each mistake kind made from the right
// answer, by that kind's own transformation computed here from the problem's numbers, is named as
// that kind, on many seeded problems of every card; the marks agree with the verdict; bad input
// never crashes nor shows NaN.
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { EXERCISES, type ExerciseId } from '../../src/exercises/catalog';
import { CLOSE_FACTOR, TOLERANCE, TOLERANCE_DEG, TOLERANCE_RAD, angleDiffDeg, type AnswerGroup } from '../../src/exercises/check';
import { KIND_LABELS, classify, plainText, type AnswerKind, type GroupCheck } from '../../src/exercises/classify';
import { makeProblem, type Problem } from '../../src/exercises/problems';
import * as R from './reference';

const IDS = Object.keys(EXERCISES) as ExerciseId[];

// ---------------------------------------------------------------------------------------------
// The slips, made here from each problem's numbers

/** A slip as the classifier tries it: its answer, whether its −q counts too, how it is compared. */
interface Entry {
  readonly kind: AnswerKind;
  readonly values: readonly number[];
  /** Its −q is the same slip (a rotation's own slips and sign errors). */
  readonly bothSigns?: boolean;
  /** Compared modulo 360° (an angle left unreduced). */
  readonly modulo?: boolean;
  /** Typed in radians: compared with this tolerance. */
  readonly tolerance?: number;
  /** The component a sign error flips. */
  readonly field?: number;
}

/** What a student types for one slip. */
interface Made {
  readonly kind: AnswerKind;
  readonly inputs: readonly string[];
  /** The expected verdict when it is not `kind` (a slip that gives the same numbers as one tried before it). */
  expected?: AnswerKind;
  readonly field?: number;
}

const neg = (xs: readonly number[]) => xs.map((x) => -x);
const typed = (xs: readonly number[], digits: number) => xs.map((x) => x.toFixed(digits));

/** The rotation slips of one turn (θ in degrees about `axis`), in the order the card lists them. */
function turnSlips(axis: readonly number[], theta: number): Entry[] {
  const u = R.unit(axis);
  const h = theta / 2;
  return [
    { kind: 'half-angle', values: R.halfTurn(R.rad(theta), u) },
    { kind: 'unnormalized-axis', values: R.halfTurn(R.rad(h), axis) },
    { kind: 'degrees-radians', values: R.halfTurn(h, u) }, // cos(45) on a calculator in radian mode
    { kind: 'degrees-radians', values: R.halfTurn(R.rad(R.rad(h)), u) }, // cos(0.785) in degree mode
  ];
}

/** The group's own slips (from the problem's data, not from its answer groups), in the card's order. */
function ownSlips(p: Problem, g: AnswerGroup): Entry[] {
  const d = p.data;
  switch (d.id) {
    case 'quat-basics': {
      const q: R.Q = [d.q.w, d.q.x, d.q.y, d.q.z];
      const n = R.len(q);
      if (g.id === 'norm') return [{ kind: 'squared-norm', values: [n * n] }];
      if (g.id === 'inverse') return [{ kind: 'not-normalized', values: R.conj(q).map((x) => x / (n * n)) }];
      return [];
    }
    case 'quat-rotate-vector': {
      if (g.id === 'q') return turnSlips(d.axis, d.angleDeg);
      const q = R.axisAngle(d.axis, d.angleDeg);
      const [w, ...v] = q;
      const vp = R.dot(v, d.p),
        vxp = R.cross(v, d.p);
      const printed = [0, 1, 2].map((i) => (1 - w * w) * d.p[i] + 2 * vp * v[i] + 2 * w * vxp[i]);
      return [
        { kind: 'printed-formula', values: printed },
        { kind: 'conjugate', values: R.sandwich(R.conj(q), d.p) },
      ];
    }
    case 'quat-from-axis-angle': {
      const t = d.items[Number(g.id.slice(1)) - 1];
      return turnSlips(t.axis, t.angleDeg);
    }
    case 'quat-compose': {
      const q1 = R.axisAngle(d.first.axis, d.first.angleDeg),
        q2 = R.axisAngle(d.second.axis, d.second.angleDeg);
      if (g.id === 'first') return turnSlips(d.first.axis, d.first.angleDeg);
      if (g.id === 'second') return turnSlips(d.second.axis, d.second.angleDeg);
      // World axes: q2 q1; the box's own: q1 q2. Each is the other's "other order".
      return [{ kind: 'other-order', values: g.id === 'world' ? R.ham(q1, q2) : R.ham(q2, q1) }];
    }
    case 'angle-lerp': {
      const naive = (1 - d.t) * d.thetaDeg + d.t * d.phiDeg;
      if (g.id === 'naive') return [{ kind: 'wrapped', values: [(1 - d.t) * d.thetaDeg + d.t * R.wrap360(d.phiDeg)] }];
      if (g.id === 'right') return [{ kind: 'unreduced', values: [naive] }];
      return [];
    }
    case 'quat-two-vectors': {
      const u1 = R.unit(d.v1),
        u2 = R.unit(d.v2);
      const theta = R.deg(Math.acos(Math.max(-1, Math.min(1, R.dot(u1, u2)))));
      const raw = R.cross(d.v1, d.v2),
        r = R.cross(u1, u2);
      if (g.id === 'cos') return [{ kind: 'not-normalized', values: [R.dot(d.v1, d.v2)] }];
      if (g.id === 'axis') {
        return [
          { kind: 'cross-order', values: neg(R.unit(raw)) },
          { kind: 'unnormalized-axis', values: raw },
          { kind: 'unnormalized-axis', values: r },
        ];
      }
      if (g.id === 'q') {
        const s = Math.sqrt(2 * (1 + R.dot(u1, u2)));
        return [
          { kind: 'printed-formula', values: [2 * s, r[0] / s, r[1] / s, r[2] / s] },
          { kind: 'unnormalized-axis', values: R.halfTurn(R.rad(theta / 2), r) },
          ...turnSlips(raw, theta),
        ];
      }
      return [];
    }
  }
}

/** Every slip the classifier tries for `g`, in its documented order (see classify.ts). */
function entries(p: Problem, g: AnswerGroup): Entry[] {
  const e = g.expected;
  const rotation = g.signFree === true;
  const out: Entry[] = ownSlips(p, g).map((x) => ({ ...x, bothSigns: rotation }));
  if (g.kind === 'quat') {
    const [w, x, y, z] = e;
    if (!rotation) out.push({ kind: 'negated', values: neg(e) });
    out.push({ kind: 'conjugate', values: [w, -x, -y, -z] });
    out.push({ kind: 'negated-conjugate', values: [-w, x, y, z] });
    out.push({ kind: 'scalar-last', values: [x, y, z, w] });
    out.push({ kind: 'negated-scalar-last', values: [-x, -y, -z, -w] });
  }
  if (g.kind === 'angle') {
    out.push({ kind: 'degrees-radians', values: [R.rad(e[0])], tolerance: TOLERANCE_RAD });
    if (!g.periodic) out.push({ kind: 'unreduced', values: [e[0]], modulo: true });
  }
  e.forEach((v, i) => {
    if (Math.abs(v) > g.tolerance * CLOSE_FACTOR)
      out.push({ kind: 'sign-error', values: e.map((u, j) => (j === i ? -u : u)), bothSigns: rotation, field: i });
  });
  return out;
}

/** Whether `values` is `entry`'s answer (or its −q where that counts), within `tol`. */
function isEntry(g: AnswerGroup, entry: Entry, values: readonly number[], tol = entry.tolerance ?? g.tolerance): boolean {
  const d = (a: number, b: number) =>
    entry.modulo || (g.kind === 'angle' && g.periodic && entry.tolerance === undefined) ? Math.abs(angleDiffDeg(a, b)) : Math.abs(a - b);
  const at = (s: number) => values.every((v, i) => d(v, s * entry.values[i]) <= tol);
  return at(1) || (entry.bothSigns === true && at(-1));
}

const rightEntries = (g: AnswerGroup): Entry[] => [
  { kind: 'right', values: g.expected },
  ...(g.signFree ? [{ kind: 'negated' as const, values: neg(g.expected) }] : []),
];

/** The answer up to rounding (the classifier leaves such a slip out: it cannot be told from rounding). */
const isAnswerRounded = (g: AnswerGroup, values: readonly number[]) =>
  rightEntries(g).some((r) => isEntry(g, { ...r, modulo: false }, values, g.tolerance * CLOSE_FACTOR));

/** The slips a student makes from `g`'s right answer, each typed to `digits` decimals. */
function made(p: Problem, g: AnswerGroup, digits: number): Made[] {
  const e = g.expected;
  const list = entries(p, g).filter((x) => !isAnswerRounded(g, x.values) || x.modulo || x.tolerance !== undefined);
  const tried = [...rightEntries(g), ...list];
  const out: Made[] = [];
  /** The first slip tried whose answer `values` is — as typed, then as a rotation slip's −q: the verdict to expect. */
  const firstOf = (values: readonly number[]) =>
    (tried.find((t) => isEntry(g, { ...t, bothSigns: false }, values)) ?? tried.find((t) => isEntry(g, t, values)))?.kind;

  for (const x of list) {
    if (rightEntries(g).some((r) => isEntry(g, r, x.values))) continue; // the answer itself (0 flipped, …)
    out.push({ kind: x.kind, inputs: typed(x.values, digits), expected: firstOf(x.values), field: x.field });
    if (x.bothSigns && x.kind !== 'sign-error')
      out.push({ kind: x.kind, inputs: typed(neg(x.values), digits), expected: firstOf(neg(x.values)) });
  }
  // The answer itself, and −q: for a rotation, right too.
  out.push({ kind: 'right', inputs: typed(e, digits) });
  if (g.signFree) out.push({ kind: 'negated', inputs: typed(neg(e), digits) });
  // Rounding: two decimals (right if that is within the tolerance); for an angle, 0.3° off.
  const rounded = g.kind === 'angle' ? [e[0] + 0.3] : e.map((x) => Math.round(x * 100) / 100);
  const roundedRight = rightEntries(g).find((r) => isEntry(g, r, rounded));
  out.push({ kind: 'rounding', inputs: rounded.map((x) => String(x)), expected: roundedRight?.kind ?? 'rounding' });
  if (g.kind === 'quat' && g.unit) {
    // The direction with another length: 1.5 q, and for q′ = q / |q| the q it came from.
    const longer = e.map((x) => 1.5 * x);
    out.push({ kind: 'not-unit', inputs: typed(longer, digits), expected: firstOf(longer) ?? 'not-unit' });
    if (p.data.id === 'quat-basics' && g.id === 'normalized') {
      const q = [p.data.q.w, p.data.q.x, p.data.q.y, p.data.q.z];
      out.push({ kind: 'not-unit', inputs: typed(q, 0), expected: firstOf(q) ?? 'not-unit' });
    }
  }
  // An angle typed in radians (two decimals), or left unreduced.
  if (g.kind === 'angle') {
    const r = R.rad(e[0]);
    if (Math.abs(r - e[0]) > g.tolerance * CLOSE_FACTOR) out.push({ kind: 'degrees-radians', inputs: [r.toFixed(2)] });
    if (!g.periodic) for (const k of [-360, 360, 720]) out.push({ kind: 'unreduced', inputs: [String(e[0] + k)] });
  }
  // cos(0.785) typed meaning radians, where the field reads degrees: a turn's quaternion.
  const turn = turnOf(p, g);
  if (turn) {
    const h = R.rad(turn.theta / 2).toFixed(4);
    const u = R.unit(turn.axis);
    const inputs = [`cos(${h})`, ...u.map((c) => (Math.abs(c) < 1e-12 ? '0' : `sin(${h})*${c.toFixed(6)}`))];
    out.push({ kind: 'degrees-radians', inputs });
  }
  return out;
}

/** The turn whose quaternion `g` asks for, if it is one. */
function turnOf(p: Problem, g: AnswerGroup): { axis: readonly number[]; theta: number } | null {
  const d = p.data;
  if (d.id === 'quat-rotate-vector' && g.id === 'q') return { axis: d.axis, theta: d.angleDeg };
  if (d.id === 'quat-from-axis-angle') {
    const t = d.items[Number(g.id.slice(1)) - 1];
    return { axis: t.axis, theta: t.angleDeg };
  }
  if (d.id === 'quat-compose' && (g.id === 'first' || g.id === 'second')) {
    const t = g.id === 'first' ? d.first : d.second;
    return { axis: t.axis, theta: t.angleDeg };
  }
  return null;
}

// ---------------------------------------------------------------------------------------------
// What a verdict must look like

/** Words each kind's line uses (its own or the group's), so a line says what went wrong. */
const LINE: Partial<Record<AnswerKind, RegExp>> = {
  right: /^정답입니다$/,
  negated: /부호|같은 회전/,
  rounding: /반올림/,
  conjugate: /켤레|반대|부호가 바뀝니다/,
  'negated-conjugate': /w 의 부호/,
  'scalar-last': /\(x, y, z, w\) 순서/,
  'negated-scalar-last': /\(x, y, z, w\) 순서/,
  'half-angle': /반각/,
  'degrees-radians': /라디안/,
  'unnormalized-axis': /정규화/,
  'not-unit': /단위 사원수가 아닙니다 \(\|q\| ≈ [0-9.]+\)/,
  'other-order': /해석의 답/,
  'sign-error': /부호가 반대/,
  unreduced: /360°/,
  wrapped: /\(3\) 올바른 보간/,
  'squared-norm': /제곱근/,
  'not-normalized': /정규화/,
  'cross-order': /외적 순서/,
  'printed-formula': /인쇄된/,
};

function agrees(g: AnswerGroup, r: GroupCheck, m: Made): void {
  const where = `${g.id} ${m.kind} [${m.inputs.join(', ')}] → ${r.kind}: ${r.message}`;
  const wrong = r.fields.flatMap((f, i) => (f.status === 'wrong' ? [i] : []));
  expect(r.message, where).not.toMatch(/NaN|undefined|Infinity/);
  expect(r.message.length, where).toBeGreaterThan(0);
  const line = LINE[r.kind];
  if (line) expect(plainText(r.message), where).toMatch(line);
  if (r.kind === 'right' || (r.kind === 'negated' && g.signFree)) {
    expect(r.status, where).toBe('correct');
    expect(
      r.fields.every((f) => f.status === 'correct'),
      where,
    ).toBe(true);
    return;
  }
  expect(r.status, where).toBe('wrong');
  if (r.kind === 'rounding') {
    expect(wrong, where).toEqual([]);
    expect(
      r.fields.some((f) => f.status === 'close'),
      where,
    ).toBe(true);
    return;
  }
  expect(wrong.length, where).toBeGreaterThan(0); // the line names a mistake: some field is marked wrong
  if (r.kind === 'conjugate' && g.kind === 'quat') expect(wrong, where).not.toContain(0); // w is right: x, y, z are wrong
  if (r.kind === 'negated-conjugate') expect(wrong, where).toEqual([0]); // only w's sign
  if (r.kind === 'sign-error') {
    // One field is wrong, and the line names it (for a rotation, flipping one sign of q is flipping the other three of −q).
    expect(wrong.length, where).toBe(1);
    if (g.labels[0]) expect(r.message, where).toMatch(new RegExp(`^${g.labels[wrong[0]]} 의 부호가 반대`));
    if (!g.signFree && m.field !== undefined) expect(wrong, where).toEqual([m.field]);
  }
  if (g.labels.length === 1) expect(r.fields[0].message, where).toBe(r.message); // a lone field says the group's line
}

// ---------------------------------------------------------------------------------------------

const seen = new Map<string, number>();
const count = (id: ExerciseId, kind: AnswerKind) => seen.set(`${id} ${kind}`, (seen.get(`${id} ${kind}`) ?? 0) + 1);

function checkProblem(p: Problem, digits: number): void {
  for (const g of p.groups) {
    for (const m of made(p, g, digits)) {
      const r = classify(g, m.inputs);
      expect(r.kind, `${p.id}/${p.seed}/${g.id} ${m.kind} [${m.inputs.join(', ')}]: ${r.message}`).toBe(m.expected ?? m.kind);
      agrees(g, r, m);
      count(p.id, r.kind);
    }
  }
}

/** Kinds each card must have shown at least once over the seeded problems. */
const KINDS: Record<ExerciseId, AnswerKind[]> = {
  'quat-basics': [
    'right',
    'negated',
    'conjugate',
    'negated-conjugate',
    'scalar-last',
    'negated-scalar-last',
    'not-unit',
    'rounding',
    'sign-error',
    'squared-norm',
    'not-normalized',
  ],
  'quat-rotate-vector': [
    'right',
    'negated',
    'conjugate',
    'negated-conjugate',
    'scalar-last',
    'negated-scalar-last',
    'half-angle',
    'degrees-radians',
    'unnormalized-axis',
    'not-unit',
    'rounding',
    'sign-error',
    'printed-formula',
  ],
  'quat-from-axis-angle': [
    'right',
    'negated',
    'conjugate',
    'negated-conjugate',
    'scalar-last',
    'negated-scalar-last',
    'half-angle',
    'degrees-radians',
    'unnormalized-axis',
    'not-unit',
    'rounding',
    'sign-error',
  ],
  'quat-compose': [
    'right',
    'negated',
    'conjugate',
    'negated-conjugate',
    'scalar-last',
    'negated-scalar-last',
    'half-angle',
    'degrees-radians',
    'other-order',
    'not-unit',
    'rounding',
    'sign-error',
  ],
  'angle-lerp': ['right', 'rounding', 'degrees-radians', 'unreduced', 'wrapped', 'sign-error'],
  'quat-two-vectors': [
    'right',
    'negated',
    'conjugate',
    'scalar-last',
    'half-angle',
    'degrees-radians',
    'unnormalized-axis',
    'not-unit',
    'rounding',
    'sign-error',
    'not-normalized',
    'cross-order',
    'printed-formula',
    'unreduced',
  ],
};

const RUNS = 300;

describe('classify: every kind, made from the right answer, is named as itself', () => {
  it.each(IDS)('%s: the slide problem', (id) => {
    checkProblem(makeProblem(id, 0), 4);
  });

  it(`property: ${RUNS} seeded problems of every card, typed to 3–6 decimals`, () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 0xffffffff }), fc.integer({ min: 3, max: 6 }), (seed, digits) => {
        for (const id of IDS) checkProblem(makeProblem(id, seed), digits);
      }),
      { numRuns: RUNS },
    );
  }, 120_000); // a few seconds alone; more on a busy shared machine

  afterAll(() => {
    // Every card showed each of its kinds, many times over.
    for (const id of IDS) for (const kind of KINDS[id]) expect(seen.get(`${id} ${kind}`) ?? 0, `${id} ${kind}`).toBeGreaterThan(5);
  });
});

// ---------------------------------------------------------------------------------------------
// The audit's inputs, one by one

const group = (id: ExerciseId, gid: string, seed = 0): AnswerGroup => {
  const g = makeProblem(id, seed).groups.find((x) => x.id === gid);
  if (!g) throw new Error(`no group ${gid}`);
  return g;
};
const statuses = (r: GroupCheck) => r.fields.map((f) => f.status);

describe('classify: the audit of the six cards', () => {
  it('the conjugate of q (quat-rotate-vector) is the reverse rotation, and w stays marked right', () => {
    const r = classify(group('quat-rotate-vector', 'q'), ['0.866', '-0.354', '0', '0.354']);
    expect(r.kind).toBe('conjugate');
    expect(r.message).toBe('벡터 부분 (x, y, z) 의 부호가 반대입니다: 그것은 켤레 q* = q⁻¹, 곧 반대 방향으로 도는 회전입니다');
    expect(statuses(r)).toEqual(['correct', 'wrong', 'correct', 'wrong']);
    expect(r.negated).toBe(false);
  });

  it('scalar-last order (x, y, z, w) is named', () => {
    const r = classify(group('quat-rotate-vector', 'q'), ['0.354', '0', '-0.354', '0.866']);
    expect(r.kind).toBe('scalar-last');
    expect(r.message).toBe('(x, y, z, w) 순서로 썼습니다: 여기서는 (w, x, y, z) 순서이므로 스칼라 w 를 첫 칸에 쓰세요');
    expect(statuses(r)).toEqual(['wrong', 'wrong', 'wrong', 'wrong']);
    const minus = classify(group('quat-rotate-vector', 'q'), ['-0.354', '0', '0.354', '-0.866']);
    expect(minus.kind).toBe('negated-scalar-last');
  });

  it('two decimals are rounding, also when |q| is then 1.004, not "not a unit quaternion"', () => {
    const r = classify(group('quat-from-axis-angle', 'q1'), ['0.71', '0', '0', '0.71']);
    expect(r.kind).toBe('rounding');
    expect(r.message).toBe(
      '거의 맞습니다: 반올림 오차입니다 (|q| ≈ 1.004 인 것도 반올림 때문입니다). 소수 셋째 자리까지 정확히, 또는 √ 같은 식으로 입력하세요',
    );
    expect(statuses(r)).toEqual(['close', 'correct', 'correct', 'close']);
    // A real length error is still said.
    const long = classify(group('quat-from-axis-angle', 'q1'), ['1', '0', '0', '1']);
    expect(long.kind).toBe('not-unit');
    expect(long.message).toBe('방향은 맞지만 단위 사원수가 아닙니다 (|q| ≈ 1.414): 크기로 나누어 |q| = 1 로 만드세요');
  });

  it('radians typed for degrees: 3.665, 3.67 and 0.52 alike (angle-lerp)', () => {
    for (const [gid, s] of [
      ['naive', '3.665'],
      ['naive', '3.67'],
      ['naive', '-2.62'],
      ['right', '0.52'],
      ['wrapped', '0.524'],
    ]) {
      const r = classify(group('angle-lerp', gid), [s]);
      expect(r.kind, s).toBe('degrees-radians');
      expect(r.message, s).toBe('라디안 값 같습니다: 도(°) 단위로 입력하세요 (π 를 쓰면 라디안으로 읽습니다)');
      expect(r.fields[0].message).toBe(r.message);
    }
    // Degrees are still degrees, and a wrong number of degrees is not called radians.
    expect(classify(group('angle-lerp', 'naive'), ['210']).kind).toBe('right');
    expect(classify(group('angle-lerp', 'naive'), ['3']).kind).toBe('unknown');
  });

  it('cos(0.785) typed where degrees are read: inside trig functions too', () => {
    const g = group('quat-from-axis-angle', 'q1'); // 90° about z: (cos 45°, 0, 0, sin 45°)
    const r = classify(g, ['cos(0.785)', '0', '0', 'sin(0.785)']);
    expect(r.kind).toBe('degrees-radians');
    expect(r.message).toBe('삼각함수 안의 숫자는 도(°)로 읽습니다: 라디안이면 cos(π/4) 처럼 π 를 넣어 쓰거나, cos(45) 처럼 도로 쓰세요');
    expect(statuses(r)).toEqual(['wrong', 'correct', 'correct', 'wrong']);
    // Said as soon as the first field is typed.
    expect(classify(g, ['cos(0.785)', '', '', '']).kind).toBe('degrees-radians');
    // And a calculator in radian mode: cos(45 rad) ≈ 0.525.
    const calc = classify(g, ['0.525', '0', '0', '0.851']);
    expect(calc.kind).toBe('degrees-radians');
    expect(calc.message).toBe(
      '도와 라디안이 섞였습니다: 반각 45° 는 0.7854 라디안입니다. 계산기가 도(DEG) 모드인지 라디안(RAD) 모드인지 확인하세요',
    );
    // cos(π/4) and cos(45) are right.
    expect(classify(g, ['cos(π/4)', '0', '0', 'sin(45)']).kind).toBe('right');
  });

  it('quat-two-vectors: the unnormalized axis (0, −1, 1) in q gets its hint', () => {
    const r = classify(group('quat-two-vectors', 'q'), ['0.707', '0', '-0.707', '0.707']);
    expect(r.kind).toBe('unnormalized-axis');
    expect(r.message).toBe('정규화하지 않은 외적을 축으로 썼습니다: v = sin(θ/2) r̂ 이어야 합니다 (r̂ = r / |r|)');
    expect(statuses(r)).toEqual(['correct', 'correct', 'wrong', 'wrong']);
    expect(classify(group('quat-two-vectors', 'axis'), ['0', '-1', '1']).kind).toBe('unnormalized-axis');
  });

  it('angle-lerp: a lone field says one line; (1) with (3)’s answer, and (3) with (1)’s, are named', () => {
    const unreduced = classify(group('angle-lerp', 'wrapped'), ['390']);
    expect(unreduced.kind).toBe('unreduced');
    expect(unreduced.fields[0].message).toBe('같은 각이지만 0° 이상 360° 미만으로 줄이세요');
    expect(unreduced.message).toBe(unreduced.fields[0].message);
    const wrapped = classify(group('angle-lerp', 'naive'), ['30']);
    expect(wrapped.kind).toBe('wrapped');
    expect(wrapped.message).toBe('그것은 (3) 올바른 보간의 값입니다: (1) 은 φ 를 줄이지 않고 (1 − t)θ + tφ 를 그대로 계산합니다');
    const naive = classify(group('angle-lerp', 'right'), ['210']);
    expect(naive.kind).toBe('unreduced');
    expect(naive.message).toBe('그것은 (1) 단순 선형 보간의 값입니다: 먼저 φ 를 [0°, 360°) 로 줄인 뒤 보간하세요');
  });

  it('−q is right and says why; the other composition order is named', () => {
    const r = classify(group('quat-rotate-vector', 'q'), ['-√3/2', '-√2/4', '0', '√2/4']);
    expect(r.kind).toBe('negated');
    expect(r.status).toBe('correct');
    expect(r.negated).toBe(true);
    expect(r.message).toMatch(/^정답입니다\. −q 도 정답입니다: q 와 −q 는 같은 회전입니다/);
    const world = classify(group('quat-compose', 'world'), ['0.653', '0.653', '0.271', '-0.271']);
    expect(world.kind).toBe('other-order');
    expect(plainText(world.message)).toBe(
      '그것은 (b) 로컬 축 해석의 답 q y q x 입니다: 고정된 월드 축으로 나중에 도는 회전은 왼쪽에 곱합니다, q = q x q y',
    );
    expect(statuses(world)).toEqual(['correct', 'correct', 'correct', 'wrong']);
  });

  it('one sign wrong is named with its component', () => {
    const r = classify(group('quat-rotate-vector', 'q'), ['0.866', '0.354', '0', '0.354']);
    expect(r.kind).toBe('sign-error');
    expect(r.message).toBe('z 의 부호가 반대입니다: 그 칸만 다시 확인하세요');
    expect(statuses(r)).toEqual(['correct', 'correct', 'correct', 'wrong']);
  });

  it('quat-basics: the groups that are not rotations name −q, the conjugate and the length in their own words', () => {
    expect(classify(group('quat-basics', 'normalized'), ['-2/3', '-2/3', '0', '-1/3']).message).toBe(
      '−q′ 는 같은 회전이지만, 여기서는 q / |q| 그 자체를 구합니다: 부호를 그대로 두세요',
    );
    const conj = classify(group('quat-basics', 'conjugate'), ['2/3', '2/3', '0', '1/3']);
    expect(conj.kind).toBe('conjugate');
    expect(conj.message).toBe('켤레는 벡터 부분의 부호를 바꿉니다: q* = (w, −v)');
    expect(statuses(conj)).toEqual(['correct', 'wrong', 'correct', 'wrong']);
    expect(classify(group('quat-basics', 'inverse'), ['2/9', '-2/9', '0', '-1/9']).kind).toBe('not-normalized');
    expect(classify(group('quat-basics', 'normalized'), ['2', '2', '0', '1']).kind).toBe('not-unit');
    expect(classify(group('quat-basics', 'norm'), ['9']).kind).toBe('squared-norm');
  });
});

describe('classify: any input', () => {
  it('never throws, never says NaN, and its marks are one per field', () => {
    const groups = IDS.flatMap((id) => makeProblem(id, 0).groups);
    const piece = fc.oneof(
      fc.string({ maxLength: 12 }),
      fc.double({ min: -10, max: 10, noNaN: true }).map((x) => x.toFixed(3)),
      fc.constantFrom('', 'x', 'cos π/6', '1/2√3', '\u200b0.5', 'cos(0.785)', '1e999', '√-1', '0/0', 'NaN', 'Infinity', '1'.repeat(10_000)),
    );
    fc.assert(
      fc.property(fc.constantFrom(...groups), fc.array(piece, { minLength: 0, maxLength: 5 }), (g, inputs) => {
        const r = classify(g, inputs);
        expect(r.fields).toHaveLength(g.expected.length);
        // No NaN of its own (a name the student typed may be quoted back).
        for (const word of ['NaN', 'undefined', 'Infinity'])
          for (const m of [r.message, ...r.fields.map((f) => f.message)]) if (m.includes(word)) expect(inputs.join(' ')).toContain(word);
        for (const f of r.fields) if (f.value !== undefined) expect(Number.isFinite(f.value)).toBe(true);
        expect(KIND_LABELS[r.kind]).toBeTruthy();
      }),
      { numRuns: 2000 },
    );
  });

  it('names what it sees: empty, invalid, incomplete', () => {
    const g = group('quat-rotate-vector', 'q');
    expect(classify(g, []).kind).toBe('empty');
    expect(classify(g, ['0.866', 'abc', '', '']).kind).toBe('invalid');
    const partial = classify(g, ['-0.866', '', '', '']);
    expect(partial.kind).toBe('incomplete');
    expect(partial.message).toBe('지금까지 맞습니다 (−q 로 확인 중)');
    expect(classify({ ...g, tolerance: TOLERANCE }, ['0.866', '0.354', '0', '-0.354']).kind).toBe('right');
    expect(classify(group('angle-lerp', 'naive'), ['210.04']).kind).toBe('right'); // within TOLERANCE_DEG
    expect(TOLERANCE_DEG).toBe(0.05);
  });
});
