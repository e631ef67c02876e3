// The class poll (src/exercises/poll.ts): each part's right answer and its real slips, computed
// here from the problem's own numbers (tests/exercises/reference.ts), land in their bins on every
// card at two seeds; a mixed class tallies to exact counts; what a card cannot send is not
// counted; and no input makes the tally throw.
import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import { EXERCISES, type ExerciseId } from '../../src/exercises/catalog';
import { CLOSE_FACTOR, TOLERANCE_RAD, type AnswerGroup } from '../../src/exercises/check';
import { NEGATED_MISTAKE, POLL_BINS, binOf, pollBins, tally, type PollBinId, type PollTally } from '../../src/exercises/poll';
import { makeProblem, type Problem } from '../../src/exercises/problems';
import * as R from './reference';

// makeProblem itself, counted: tally builds one problem per seed.
vi.mock('../../src/exercises/problems', async (importOriginal) => {
  const m = await importOriginal<typeof import('../../src/exercises/problems')>();
  return { ...m, makeProblem: vi.fn(m.makeProblem) };
});

const IDS = Object.keys(EXERCISES) as ExerciseId[];
const SEEDS = [0, 7];

const neg = (xs: readonly number[]) => xs.map((x) => -x);
/** What a student types: six decimals. */
const typed = (xs: readonly number[]) => xs.map((x) => x.toFixed(6));

// ---------------------------------------------------------------------------------------------
// Each part's answer and slips, from the problem's numbers

/** The right answer of every part, in the card's order, from `p.data`. */
function answersOf(p: Problem): number[][] {
  const d = p.data;
  switch (d.id) {
    case 'quat-basics': {
      const q: R.Q = [d.q.w, d.q.x, d.q.y, d.q.z];
      const n = R.len(q);
      const qn = q.map((x) => x / n) as R.Q;
      return [[n], qn, R.conj(qn), R.conj(qn), R.ham(qn, R.conj(qn))];
    }
    case 'quat-rotate-vector': {
      const q = R.axisAngle(d.axis, d.angleDeg);
      return [q, R.sandwich(q, d.p)];
    }
    case 'quat-from-axis-angle':
      return d.items.map((t) => R.axisAngle(t.axis, t.angleDeg));
    case 'quat-compose': {
      const q1 = R.axisAngle(d.first.axis, d.first.angleDeg),
        q2 = R.axisAngle(d.second.axis, d.second.angleDeg);
      return [q1, q2, R.ham(q2, q1), R.ham(q1, q2)];
    }
    case 'angle-lerp': {
      const wrapped = R.wrap360(d.phiDeg);
      const diff = ((((wrapped - d.thetaDeg) % 360) + 540) % 360) - 180; // the short way round
      return [[(1 - d.t) * d.thetaDeg + d.t * d.phiDeg], [wrapped], [d.thetaDeg + d.t * diff]];
    }
    case 'quat-two-vectors': {
      const u1 = R.unit(d.v1),
        u2 = R.unit(d.v2);
      const cos = R.dot(u1, u2);
      const theta = R.deg(Math.acos(cos));
      const axis = R.unit(R.cross(d.v1, d.v2));
      return [[cos], [theta], axis, R.halfTurn(R.rad(theta) / 2, axis)];
    }
  }
}

/** A real wrong answer and the bin it belongs in. */
interface Slip {
  readonly name: string;
  readonly bin: PollBinId;
  readonly values: readonly number[];
  /** The part's own slip (the classifier tries a rotation's own slips as their −q too). */
  readonly own?: boolean;
}

/** The slips of one turn's quaternion (θ in degrees about `axis`). */
function turnSlips(axis: readonly number[], theta: number): Slip[] {
  const u = R.unit(axis);
  const h = theta / 2;
  return [
    { name: 'half-angle', bin: 'half-angle', values: R.halfTurn(R.rad(theta), u) },
    { name: 'unnormalized-axis', bin: 'other', values: R.halfTurn(R.rad(h), axis) },
    { name: 'degrees-radians', bin: 'degrees-radians', values: R.halfTurn(h, u) }, // cos(45) in radian mode
    { name: 'degrees-radians', bin: 'degrees-radians', values: R.halfTurn(R.rad(R.rad(h)), u) }, // cos(0.785) in degree mode
  ];
}

/** The turn whose quaternion part `gi` of `p` asks for, if it is one. */
function turnOf(p: Problem, gi: number): { axis: readonly number[]; theta: number } | null {
  const d = p.data;
  if (d.id === 'quat-rotate-vector' && gi === 0) return { axis: d.axis, theta: d.angleDeg };
  if (d.id === 'quat-from-axis-angle') return { axis: d.items[gi].axis, theta: d.items[gi].angleDeg };
  if (d.id === 'quat-compose' && gi < 2) {
    const t = gi === 0 ? d.first : d.second;
    return { axis: t.axis, theta: t.angleDeg };
  }
  return null;
}

/** The part's own slips (from the problem's data). */
function ownSlips(p: Problem, gi: number, e: readonly number[]): Slip[] {
  const d = p.data;
  const turn = turnOf(p, gi);
  if (turn) return turnSlips(turn.axis, turn.theta);
  switch (d.id) {
    case 'quat-basics': {
      const q: R.Q = [d.q.w, d.q.x, d.q.y, d.q.z];
      const n = R.len(q);
      if (gi === 0) return [{ name: 'squared-norm', bin: 'other', values: [n * n] }];
      if (gi === 1) return [{ name: 'not-unit', bin: 'other', values: q }]; // q itself for q / |q|
      if (gi === 3) return [{ name: 'not-normalized', bin: 'other', values: R.conj(q).map((x) => x / (n * n)) }];
      return [];
    }
    case 'quat-rotate-vector': {
      const q = R.axisAngle(d.axis, d.angleDeg);
      const [w, ...v] = q;
      const vp = R.dot(v, d.p),
        vxp = R.cross(v, d.p);
      const printed = [0, 1, 2].map((i) => (1 - w * w) * d.p[i] + 2 * vp * v[i] + 2 * w * vxp[i]);
      return [
        { name: 'printed-formula', bin: 'other', values: printed },
        { name: 'conjugate', bin: 'conjugate', values: R.sandwich(R.conj(q), d.p) }, // q⁻¹ p q: turned back
      ];
    }
    case 'quat-from-axis-angle':
      return []; // every part is a turn
    case 'quat-compose': {
      const q1 = R.axisAngle(d.first.axis, d.first.angleDeg),
        q2 = R.axisAngle(d.second.axis, d.second.angleDeg);
      // World axes: q2 q1; the box's own: q1 q2. Each is the other's "other order".
      return [{ name: 'other-order', bin: 'other-order', values: gi === 2 ? R.ham(q1, q2) : R.ham(q2, q1) }];
    }
    case 'angle-lerp': {
      if (gi === 0) return [{ name: 'wrapped', bin: 'other', values: [(1 - d.t) * d.thetaDeg + d.t * R.wrap360(d.phiDeg)] }];
      if (gi === 1) return [{ name: 'unreduced', bin: 'other', values: [e[0] + 360] }];
      return [{ name: 'unreduced', bin: 'other', values: [(1 - d.t) * d.thetaDeg + d.t * d.phiDeg] }];
    }
    case 'quat-two-vectors': {
      const u1 = R.unit(d.v1),
        u2 = R.unit(d.v2);
      const raw = R.cross(d.v1, d.v2),
        r = R.cross(u1, u2);
      if (gi === 0) return [{ name: 'not-normalized', bin: 'other', values: [R.dot(d.v1, d.v2)] }];
      if (gi === 2) {
        return [
          { name: 'cross-order', bin: 'other', values: neg(R.unit(raw)) },
          { name: 'unnormalized-axis', bin: 'other', values: raw },
        ];
      }
      if (gi === 3) {
        const theta = R.deg(Math.acos(R.dot(u1, u2)));
        const s = Math.sqrt(2 * (1 + R.dot(u1, u2)));
        return [{ name: 'printed-formula', bin: 'other', values: [2 * s, r[0] / s, r[1] / s, r[2] / s] }, ...turnSlips(raw, theta)];
      }
      return [];
    }
  }
}

/** Every slip of part `gi` whose answer is `e`: its own, then the generic ones. */
function slipsOf(p: Problem, gi: number, e: readonly number[]): Slip[] {
  const g = p.groups[gi];
  const out: Slip[] = ownSlips(p, gi, e).map((x) => ({ ...x, own: true }));
  if (g.kind === 'quat') {
    const [w, x, y, z] = e;
    // −q: the same rotation where the part is one; a mistake where q itself is asked. Its bin is 'negated' either way.
    if (!g.signFree) out.push({ name: 'negated', bin: 'negated', values: neg(e) });
    out.push({ name: 'conjugate', bin: 'conjugate', values: [w, -x, -y, -z] });
    out.push({ name: 'negated-conjugate', bin: 'conjugate', values: [-w, x, y, z] });
    out.push({ name: 'scalar-last', bin: 'scalar-last', values: [x, y, z, w] });
    out.push({ name: 'negated-scalar-last', bin: 'scalar-last', values: [-x, -y, -z, -w] });
    if (g.unit) out.push({ name: 'not-unit', bin: 'other', values: e.map((c) => 1.5 * c) });
  }
  if (g.kind === 'angle') out.push({ name: 'degrees-radians', bin: 'degrees-radians', values: [R.rad(e[0])] }); // typed in radians
  e.forEach((v, i) => {
    if (Math.abs(v) > g.tolerance * CLOSE_FACTOR)
      out.push({ name: 'sign-error', bin: 'sign-error', values: e.map((u, j) => (j === i ? -u : u)) });
  });
  return out;
}

/** How far apart two answers are (modulo 360° for an angle: unreduced angles are told apart by the classifier's own rule). */
function gap(g: AnswerGroup, a: readonly number[], b: readonly number[]): number {
  return Math.max(
    ...a.map((x, i) => {
      const d = Math.abs(x - b[i]);
      return g.kind === 'angle' && g.periodic ? Math.min(d % 360, 360 - (d % 360)) : d;
    }),
  );
}

/** Whether slip `x` is compared modulo 360° (an angle left unreduced where the field reads [0°, 360°)). */
const modulo = (g: AnswerGroup, x: Slip) => x.name === 'unreduced' && g.kind === 'angle' && !g.periodic;
/** Radians typed for an angle: compared with the radians' own tolerance. */
const inRadians = (g: AnswerGroup, x: Slip) => x.name === 'degrees-radians' && g.kind === 'angle';

function slipGap(g: AnswerGroup, x: Slip, v: readonly number[], sign: number): number {
  const t = x.values.map((c) => sign * c);
  if (modulo(g, x)) return gap({ ...g, periodic: true }, v, t);
  if (inRadians(g, x)) return Math.max(...v.map((c, i) => Math.abs(c - t[i])));
  return gap(g, v, t);
}

/** The slips the classifier tries (classify.ts): those that are not the answer up to rounding (nor its −q for a rotation). */
function tried(g: AnswerGroup, e: readonly number[], slips: readonly Slip[]): Slip[] {
  const signs = g.signFree ? [1, -1] : [1];
  const close = g.tolerance * CLOSE_FACTOR;
  return slips.filter((x) => {
    if (x.name === 'not-unit') return false; // a length, not a slip's numbers: step 5
    if (modulo(g, x)) return true;
    const tol = inRadians(g, x) ? g.tolerance : close;
    return !signs.some(
      (s) =>
        gap(
          g,
          x.values,
          e.map((c) => s * c),
        ) <= tol,
    );
  });
}

/**
 * The bin of `v` typed exactly, by the classifier's documented order (classify.ts): right (or −q
 * for a rotation); then every slip as typed, in order; then a rotation's own slips and sign
 * errors as their −q. Null when it is none of them.
 */
function expectedBin(g: AnswerGroup, e: readonly number[], slips: readonly Slip[], v: readonly number[]): PollBinId | null {
  if (gap(g, v, e) <= g.tolerance) return 'right';
  if (g.signFree && gap(g, v, neg(e)) <= g.tolerance) return 'negated';
  const list = tried(g, e, slips);
  const tol = (x: Slip) => (inRadians(g, x) ? TOLERANCE_RAD : g.tolerance);
  const typedAs = list.find((x) => slipGap(g, x, v, 1) <= tol(x));
  if (typedAs) return typedAs.bin;
  const asNegated = g.signFree ? list.find((x) => (x.own || x.name === 'sign-error') && slipGap(g, x, v, -1) <= tol(x)) : undefined;
  return asNegated?.bin ?? null;
}

/** A rounding slip: two decimals (for an angle, 0.3° off), nudged 3 tolerances off where two decimals are still right. */
function rounded(g: AnswerGroup, e: readonly number[]): number[] {
  if (g.kind === 'angle') return [e[0] + 0.3];
  const r = e.map((x) => Math.round(x * 100) / 100);
  if (gap(g, r, e) <= g.tolerance) {
    const i = e.reduce((best, x, j) => (Math.abs(x) > Math.abs(e[best]) ? j : best), 0);
    r[i] = e[i] + 3 * g.tolerance * (e[i] < 0 ? -1 : 1);
  }
  return r;
}

// ---------------------------------------------------------------------------------------------

describe('poll: the bins', () => {
  it('are in display order, right first and other last, each label short', () => {
    expect(POLL_BINS.map((b) => b.id)).toEqual([
      'right',
      'negated',
      'conjugate',
      'scalar-last',
      'degrees-radians',
      'other-order',
      'half-angle',
      'sign-error',
      'rounding',
      'other',
    ]);
    for (const b of [...POLL_BINS, NEGATED_MISTAKE]) {
      expect([...b.label].length, b.label).toBeLessThanOrEqual(14);
      expect(b.label.length, b.label).toBeGreaterThan(0);
    }
    expect(POLL_BINS.filter((b) => b.right).map((b) => b.id)).toEqual(['right', 'negated']);
    expect(POLL_BINS.find((b) => b.id === 'rounding')?.label).toMatch(/반올림.*거의/);
  });

  it('−q is right for a rotation part and a mistake where q itself is asked; which a part is holds for every seed', () => {
    for (const id of IDS) {
      const base = makeProblem(id, 0).groups;
      for (const seed of [1, 7, 42, 0xffffffff]) {
        expect(
          makeProblem(id, seed).groups.map((g) => g.signFree === true),
          `${id}/${seed}`,
        ).toEqual(base.map((g) => g.signFree === true));
      }
      for (const g of base) {
        const negated = pollBins(g).find((b) => b.id === 'negated');
        expect(negated, `${id}/${g.id}`).toEqual(g.signFree ? POLL_BINS[1] : NEGATED_MISTAKE);
      }
    }
    expect(NEGATED_MISTAKE.right).toBe(false);
    expect(POLL_BINS[1].label).toBe('정답 (−q, 같은 회전)');
  });
});

/** Slips each card must have put in their bins over the two seeds (each: some part, some seed). */
const COVERED: Record<ExerciseId, string[]> = {
  'quat-basics': [
    'negated',
    'conjugate',
    'negated-conjugate',
    'scalar-last',
    'negated-scalar-last',
    'sign-error',
    'squared-norm',
    'not-normalized',
    'not-unit',
  ],
  'quat-rotate-vector': [
    'negated (rotation)',
    'conjugate',
    'negated-conjugate',
    'scalar-last',
    'negated-scalar-last',
    'degrees-radians',
    'sign-error',
    'half-angle',
    'unnormalized-axis',
    'printed-formula',
    'not-unit',
  ],
  'quat-from-axis-angle': [
    'negated (rotation)',
    'conjugate',
    'negated-conjugate',
    'scalar-last',
    'negated-scalar-last',
    'degrees-radians',
    'sign-error',
    'half-angle',
    'unnormalized-axis',
    'not-unit',
  ],
  'quat-compose': [
    'negated (rotation)',
    'conjugate',
    'negated-conjugate',
    'scalar-last',
    'negated-scalar-last',
    'degrees-radians',
    'other-order',
    'sign-error',
    'half-angle',
    'not-unit',
  ],
  'angle-lerp': ['degrees-radians', 'sign-error', 'wrapped', 'unreduced'],
  // cos θ = 0 at both seeds: v₁ · v₂ not normalized is then the answer itself.
  'quat-two-vectors': [
    'negated (rotation)',
    'conjugate',
    'negated-conjugate',
    'scalar-last',
    'negated-scalar-last',
    'degrees-radians',
    'sign-error',
    'cross-order',
    'unnormalized-axis',
    'printed-formula',
    'half-angle',
    'not-unit',
  ],
};

describe('poll: every part of every card, at seed 0 and seed 7', () => {
  it.each(IDS)('%s', (id) => {
    const covered = new Set<string>();
    for (const seed of SEEDS) {
      const p = makeProblem(id, seed);
      const answers = answersOf(p);
      expect(answers).toHaveLength(p.groups.length);
      p.groups.forEach((g, gi) => {
        const e = answers[gi];
        const where = `${id}/${seed}/${g.id}`;
        // The reference answer is the card's.
        expect(gap(g, e, g.expected), where).toBeLessThan(1e-9);
        const bin = (xs: readonly string[]) => binOf(p, gi, xs);

        expect(bin(typed(e)), `${where} right`).toBe('right');
        if (g.signFree) {
          expect(bin(typed(neg(e))), `${where} −q`).toBe('negated');
          covered.add('negated (rotation)');
        }
        // Each slip is put where the classifier's name for it goes; a slip that gives the numbers of
        // one tried before it is named as that one (its bin is checked, not counted as covered).
        const slips = slipsOf(p, gi, e);
        for (const s of tried(g, e, slips)) {
          const inputs = typed(s.values);
          const expected = expectedBin(g, e, slips, s.values);
          expect(expected, `${where} ${s.name}: a slip the classifier tries`).not.toBeNull();
          expect(bin(inputs), `${where} ${s.name} [${inputs.join(', ')}]`).toBe(expected);
          if (expected === s.bin) covered.add(s.name);
        }
        // The right direction with another length (step 5, after the slips): other.
        for (const s of slips.filter((x) => x.name === 'not-unit')) {
          expect(bin(typed(s.values)), `${where} not-unit`).toBe(expectedBin(g, e, slips, s.values) ?? 'other');
          covered.add(s.name);
        }
        const r = rounded(g, e);
        expect(bin(r.map(String)), `${where} rounding [${r.join(', ')}]`).toBe('rounding');

        // Garbage is "other"; nothing typed, or not every field, is not counted.
        const rest = typed(e).slice(1);
        expect(bin(['<script>alert(1)</script>', ...rest]), `${where} <script>`).toBe('other');
        expect(bin(['1'.repeat(10_240), ...rest]), `${where} 10 KB`).toBe('other');
        expect(bin(e.map(() => 'abc')), `${where} abc`).toBe('other');
        expect(bin(e.map(() => '')), `${where} empty`).toBeNull();
        expect(bin(e.map(() => '   ')), `${where} blank`).toBeNull();
        if (e.length > 1) expect(bin([typed(e)[0], ...rest.map(() => '')]), `${where} incomplete`).toBeNull();
      });
    }
    for (const name of COVERED[id]) expect(covered.has(name), `${id}: ${name} put in its bin`).toBe(true);
  });

  it('cos(0.785) typed where the field reads degrees is degrees-radians', () => {
    const p = makeProblem('quat-from-axis-angle', 0);
    const t = p.data.id === 'quat-from-axis-angle' ? p.data.items[0] : null;
    if (!t) throw new Error('no turn');
    const h = R.rad(t.angleDeg / 2).toFixed(4);
    const inputs = [`cos(${h})`, ...R.unit(t.axis).map((c) => (c === 0 ? '0' : `sin(${h})*${c}`))];
    expect(binOf(p, 0, inputs)).toBe('degrees-radians');
    expect(binOf(p, 0, [`cos(${h})`, '', '', ''])).toBeNull(); // not finished: not counted
  });

  it('what a card cannot send is not counted', () => {
    const p = makeProblem('quat-rotate-vector', 0);
    const q = typed(answersOf(p)[0]);
    expect(binOf(p, 0, q)).toBe('right');
    for (const part of [-1, 2, 1.5, NaN, Infinity]) expect(binOf(p, part, q), String(part)).toBeNull();
    expect(binOf(p, 0, q.slice(0, 3))).toBeNull();
    expect(binOf(p, 0, [...q, '0'])).toBeNull();
    expect(binOf(p, 0, [1, 0, 0, 0] as unknown as string[])).toBeNull();
    expect(binOf(p, 0, null as unknown as string[])).toBeNull();
    expect(binOf(p, 0, 'abcd' as unknown as string[])).toBeNull();
  });
});

// ---------------------------------------------------------------------------------------------

const entry = (t: PollTally, id: PollBinId) => t.bins.find((b) => b.id === id);

describe('poll: tally', () => {
  it('a mixed class of 13 on two seeds: exact counts, the unfinished one left out', () => {
    const at = (seed: number) => {
      const p = makeProblem('quat-rotate-vector', seed);
      if (p.data.id !== 'quat-rotate-vector') throw new Error('wrong problem');
      return { q: R.axisAngle(p.data.axis, p.data.angleDeg), d: p.data };
    };
    const a = at(0),
      b = at(7);
    const [w, x, y, z] = a.q;
    const h = a.d.angleDeg / 2;
    const v = b.q;
    const answer = (seed: number, q: readonly string[]) => ({ seed, fields: [q, ['', '', '']] });
    const answers = [
      answer(0, typed(a.q)), // right
      answer(0, ['√3/2', '√2/4', '0', '-√2/4']), // right, as a formula
      answer(7, typed(v)), // right at the other seed
      answer(0, typed(neg(a.q))), // −q: the same rotation
      answer(7, typed(neg(v))),
      answer(0, typed([w, -x, -y, -z])), // conjugate
      answer(7, typed([v[1], v[2], v[3], v[0]])), // (x, y, z, w)
      answer(0, typed(R.halfTurn(h, R.unit(a.d.axis)))), // cos(30) on a calculator in radian mode
      answer(0, typed([w, -x, y, z])), // x's sign
      answer(0, ['0.87', '0.35', '0', '-0.35']), // two decimals
      answer(7, typed(R.halfTurn(R.rad(b.d.angleDeg), R.unit(b.d.axis)))), // θ for θ/2
      answer(0, ['1', '2', '3', 'x']), // garbage: other
      answer(0, ['0.866', '', '', '']), // unfinished: not counted
    ];
    expect(answers).toHaveLength(13);
    const t = tally('quat-rotate-vector', 0, answers);
    expect(t).toEqual({
      total: 12,
      bins: [
        { id: 'right', label: '정답', right: true, count: 3 },
        { id: 'negated', label: '정답 (−q, 같은 회전)', right: true, count: 2 },
        { id: 'conjugate', label: '켤레·역 (반대 회전)', right: false, count: 1 },
        { id: 'scalar-last', label: '(x,y,z,w) 순서', right: false, count: 1 },
        { id: 'degrees-radians', label: '도·라디안 혼동', right: false, count: 1 },
        { id: 'half-angle', label: '반각 대신 전체 각', right: false, count: 1 },
        { id: 'sign-error', label: '부호 하나', right: false, count: 1 },
        { id: 'rounding', label: '반올림 (거의 맞음)', right: false, count: 1 },
        { id: 'other', label: '기타', right: false, count: 1 },
      ],
    });
    // The other part of the same answers: all blank, so none counted; 'right' stays, at 0.
    expect(tally('quat-rotate-vector', 1, answers)).toEqual({ total: 0, bins: [{ id: 'right', label: '정답', right: true, count: 0 }] });
  });

  it('builds one problem per seed', () => {
    const make = vi.mocked(makeProblem);
    const right = (seed: number) => ({ seed, fields: makeProblem('quat-compose', seed).groups.map((g) => typed(g.expected)) });
    const answers = [...Array.from({ length: 7 }, () => right(0)), ...Array.from({ length: 5 }, () => right(7))];
    make.mockClear();
    const t = tally('quat-compose', 2, answers);
    expect(t.total).toBe(12);
    expect(entry(t, 'right')?.count).toBe(12);
    expect(make).toHaveBeenCalledTimes(2);
  });

  it('−q where q itself is asked (q′ = q / |q|) is a mistake; the other order where the composition is asked', () => {
    const basics = (seed: number) => {
      const p = makeProblem('quat-basics', seed);
      if (p.data.id !== 'quat-basics') throw new Error('wrong problem');
      const q: R.Q = [p.data.q.w, p.data.q.x, p.data.q.y, p.data.q.z];
      return q.map((c) => c / R.len(q));
    };
    const part = (seed: number, qn: readonly number[]) => ({ seed, fields: [[''], typed(qn)] });
    const t = tally('quat-basics', 1, [
      part(0, basics(0)),
      part(7, basics(7)),
      part(0, neg(basics(0))),
      part(7, neg(basics(7))),
      part(7, neg(basics(7))),
      part(
        0,
        basics(0).map((c) => c * 3),
      ), // q itself: not a unit quaternion, other
    ]);
    expect(t).toEqual({
      total: 6,
      bins: [
        { id: 'right', label: '정답', right: true, count: 2 },
        { ...NEGATED_MISTAKE, count: 3 },
        { id: 'other', label: '기타', right: false, count: 1 },
      ],
    });

    const compose = makeProblem('quat-compose', 0);
    if (compose.data.id !== 'quat-compose') throw new Error('wrong problem');
    const q1 = R.axisAngle(compose.data.first.axis, compose.data.first.angleDeg),
      q2 = R.axisAngle(compose.data.second.axis, compose.data.second.angleDeg);
    const world = (q: readonly number[]) => ({ seed: 0, fields: [[], [], typed(q), []] });
    const c = tally('quat-compose', 2, [world(R.ham(q2, q1)), world(R.ham(q1, q2)), world(neg(R.ham(q1, q2)))]);
    expect(c.total).toBe(3);
    expect(c.bins.map((b) => [b.id, b.count])).toEqual([
      ['right', 1],
      ['other-order', 2], // q₁ q₂ and its −q: the other order either way
    ]);
  });

  it('answers a card cannot send are left out; typed garbage is "other"', () => {
    const p = makeProblem('quat-rotate-vector', 0);
    const q = typed(answersOf(p)[0]);
    const ok = { seed: 0, fields: [q, ['', '', '']] };
    const bad: unknown[] = [
      null,
      undefined,
      42,
      'answer',
      [],
      {},
      { seed: 0 },
      { fields: [q] },
      ...[-1, 1.5, NaN, Infinity, 2 ** 32, Number.MAX_SAFE_INTEGER + 2, '0', null].map((seed) => ({ seed, fields: [q] })),
      { seed: 0, fields: 'q' },
      { seed: 0, fields: [] }, // part 0 missing
      { seed: 0, fields: [q.slice(0, 3)] }, // three fields for four
      { seed: 0, fields: [[...q, '1']] }, // five
      { seed: 0, fields: [[0.866, 0.354, 0, -0.354]] }, // numbers, not strings
      { seed: 0, fields: [[null, '0', '0', '0']] },
      { seed: 0, fields: [['', '', '', '']] }, // nothing typed
      { seed: 0, fields: [Object.assign(new Array<string>(4), { 1: q[1], 2: q[2], 3: q[3] })] }, // a hole for a field: not typed
    ];
    const garbage = [
      { seed: 0, fields: [['<script>alert(1)</script>', '0', '0', '0']] },
      { seed: 0, fields: [['1'.repeat(10_240), ...q.slice(1)]] },
      { seed: 0, fields: [['x'.repeat(10_240), 'y', 'z', 'w']] },
    ];
    const t = tally('quat-rotate-vector', 0, [ok, ...bad, ...garbage] as Parameters<typeof tally>[2]);
    expect(t.total).toBe(4);
    expect(t.bins.map((b) => [b.id, b.count])).toEqual([
      ['right', 1],
      ['other', 3],
    ]);
    // A part the card does not have, or an exercise that does not exist: nothing counted.
    for (const part of [-1, 2, 0.5, NaN]) expect(tally('quat-rotate-vector', part, [ok]).total, String(part)).toBe(0);
    expect(tally('no-such-card' as ExerciseId, 0, [ok]).total).toBe(0);
    expect(tally('quat-rotate-vector', 0, null as unknown as [])).toEqual({
      total: 0,
      bins: [{ id: 'right', label: '정답', right: true, count: 0 }],
    });
    // Any iterable: a generator too.
    function* twice() {
      yield ok;
      yield ok;
    }
    expect(entry(tally('quat-rotate-vector', 0, twice()), 'right')?.count).toBe(2);
  });

  it('property: never throws on anything, and the counts sum to the total', () => {
    const field = fc.oneof(
      fc.string({ maxLength: 16 }),
      fc.double({ min: -2, max: 2, noNaN: true }).map((x) => x.toFixed(3)),
      fc.constantFrom('', ' ', '<script>alert(1)</script>', 'cos(0.785)', '√2/2', '-0.5', 'NaN', '1e999', '0/0', '1'.repeat(10_240)),
    );
    const fields = fc.oneof(
      fc.array(fc.array(field, { minLength: 1, maxLength: 4 }), { minLength: 3, maxLength: 5 }),
      fc.array(fc.array(fc.oneof(field, fc.anything()), { maxLength: 6 }), { maxLength: 6 }),
      fc.anything(),
    );
    const seed = fc.oneof(fc.constantFrom(0, 7, 0xffffffff), fc.integer(), fc.double(), fc.anything());
    const answer = fc.oneof(fc.record({ seed, fields }), fc.anything());
    const order = POLL_BINS.map((b) => b.id);
    fc.assert(
      fc.property(
        fc.constantFrom<string>(...IDS, 'nope', ''),
        fc.oneof(fc.integer({ min: -2, max: 5 }), fc.double()),
        fc.array(answer, { maxLength: 12 }),
        (id, part, answers) => {
          const t = tally(id as ExerciseId, part, answers as Parameters<typeof tally>[2]);
          expect(t.bins.reduce((s, b) => s + b.count, 0)).toBe(t.total);
          expect(t.total).toBeLessThanOrEqual(answers.length);
          expect(t.bins[0].id).toBe('right');
          const ids = t.bins.map((b) => b.id);
          expect(ids).toEqual(order.filter((o) => ids.includes(o))); // display order, each once
          for (const b of t.bins) if (b.id !== 'right') expect(b.count).toBeGreaterThan(0);
        },
      ),
      { numRuns: 400 },
    );
  });
});
