// The generators' expected answers and worked solutions, checked against independent
// re-implementations (written out here, not taken from src/math) over many seeds.
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { EXERCISES, type ExerciseId } from '../../src/exercises/catalog';
import type { AnswerGroup } from '../../src/exercises/check';
import { classify } from '../../src/exercises/classify';
import { makeProblem, type Problem, type ProblemData } from '../../src/exercises/problems';
import { axisAngle, conj, cross, dot, ham, len, rad, unit, type Q, type V } from './reference';

const IDS = Object.keys(EXERCISES) as ExerciseId[];
const SEEDS = Array.from({ length: 300 }, (_, i) => (i * 2654435761 + 12345) >>> 0 || 1);

// --- independent reference math (tests/exercises/reference.ts), and two more checks --------------
/** q p q⁻¹ by two Hamilton products, for any q (q⁻¹ = q* / |q|²); its scalar part must vanish. */
const sandwichAny = (q: Q, p: readonly number[]): V => {
  const r = ham(ham(q, [0, p[0], p[1], p[2]]), conj(q).map((x) => x / dot(q, q)) as Q);
  expect(Math.abs(r[0])).toBeLessThan(1e-12);
  return [r[1], r[2], r[3]];
};
/** Rodrigues: p cos θ + (k×p) sin θ + k (k·p)(1 − cos θ). */
const rodrigues = (axis: readonly number[], deg: number, p: readonly number[]): V => {
  const k = unit(axis),
    c = Math.cos(rad(deg)),
    s = Math.sin(rad(deg));
  const kxp = cross(k, p),
    kp = dot(k, p);
  return [0, 1, 2].map((i) => p[i] * c + kxp[i] * s + k[i] * kp * (1 - c)) as V;
};

function close(a: readonly number[], b: readonly number[], eps = 1e-9): boolean {
  return a.length === b.length && a.every((x, i) => Math.abs(x - b[i]) <= eps);
}
function closeUpToSign(a: readonly number[], b: readonly number[], eps = 1e-9): boolean {
  return (
    close(a, b, eps) ||
    close(
      a,
      b.map((x) => -x),
      eps,
    )
  );
}
const group = (p: Problem, id: string): AnswerGroup => {
  const g = p.groups.find((x) => x.id === id);
  if (!g) throw new Error(`no group ${id} in ${p.id}`);
  return g;
};
const wrap360 = (d: number) => ((d % 360) + 360) % 360;

/** Recomputes every expected answer of a problem from its data, independently of src/math. */
function verify(p: Problem): void {
  const d: ProblemData = p.data;
  switch (d.id) {
    case 'quat-basics': {
      const q: Q = [d.q.w, d.q.x, d.q.y, d.q.z];
      const n = len(q);
      const qn = q.map((x) => x / n) as Q;
      expect(group(p, 'norm').expected[0]).toBeCloseTo(n, 12);
      expect(close(group(p, 'normalized').expected, qn)).toBe(true);
      expect(close(group(p, 'conjugate').expected, conj(qn))).toBe(true);
      const inv = group(p, 'inverse').expected as Q;
      expect(close(ham(qn, inv), [1, 0, 0, 0])).toBe(true);
      expect(close(ham(inv, qn), [1, 0, 0, 0])).toBe(true);
      expect(close(group(p, 'product').expected, [1, 0, 0, 0])).toBe(true);
      break;
    }
    case 'quat-rotate-vector': {
      const q = axisAngle(d.axis, d.angleDeg);
      const g = group(p, 'q');
      expect(g.signFree).toBe(true);
      expect(closeUpToSign(g.expected, q)).toBe(true);
      const byQ = sandwichAny(q, d.p);
      const byR = rodrigues(d.axis, d.angleDeg, d.p);
      expect(close(byQ, byR, 1e-12)).toBe(true);
      // the corrected closed formula, written out here
      const w = q[0],
        v = q.slice(1),
        vp = dot(v, d.p),
        vxp = cross(v, d.p);
      const closed = [0, 1, 2].map((i) => (w * w - dot(v, v)) * d.p[i] + 2 * vp * v[i] + 2 * w * vxp[i]);
      expect(close(closed, byR, 1e-12)).toBe(true);
      expect(close(group(p, 'rotated').expected, byR, 1e-12)).toBe(true);
      expect(len(group(p, 'rotated').expected)).toBeCloseTo(len(d.p), 12);
      break;
    }
    case 'quat-from-axis-angle': {
      d.items.forEach((t, i) => {
        const g = group(p, `q${i + 1}`);
        expect(closeUpToSign(g.expected, axisAngle(t.axis, t.angleDeg))).toBe(true);
        // and the quaternion really turns a vector ⟂ the axis by the angle
        const perp = len(cross(t.axis, [1, 0, 0])) > 0.5 ? cross(t.axis, [1, 0, 0]) : cross(t.axis, [0, 1, 0]);
        expect(close(sandwichAny(g.expected as Q, perp), rodrigues(t.axis, t.angleDeg, perp), 1e-12)).toBe(true);
      });
      break;
    }
    case 'quat-compose': {
      const q1 = axisAngle(d.first.axis, d.first.angleDeg);
      const q2 = axisAngle(d.second.axis, d.second.angleDeg);
      expect(closeUpToSign(group(p, 'first').expected, q1)).toBe(true);
      expect(closeUpToSign(group(p, 'second').expected, q2)).toBe(true);
      const q = group(p, 'world').expected as Q;
      expect(closeUpToSign(q, ham(q2, q1))).toBe(true);
      // "first, then second about the world axis" on an actual vector, by Rodrigues twice
      const p0: V = [0.3, -1.2, 2.1];
      const onFirst = rodrigues(d.first.axis, d.first.angleDeg, p0);
      expect(close(sandwichAny(q, p0), rodrigues(d.second.axis, d.second.angleDeg, onFirst), 1e-12)).toBe(true);
      // "second about the box's own axis": the world axis turned by the first rotation
      const turnedAxis = rodrigues(d.first.axis, d.first.angleDeg, d.second.axis);
      const ql = group(p, 'local').expected as Q;
      expect(closeUpToSign(ql, ham(q1, q2))).toBe(true);
      expect(close(sandwichAny(ql, p0), rodrigues(turnedAxis, d.second.angleDeg, onFirst), 1e-12)).toBe(true);
      break;
    }
    case 'angle-lerp': {
      const naive = (1 - d.t) * d.thetaDeg + d.t * d.phiDeg;
      expect(group(p, 'naive').expected[0]).toBeCloseTo(naive, 9);
      const wrapped = wrap360(d.phiDeg);
      expect(group(p, 'wrapped').expected[0]).toBeCloseTo(wrapped, 9);
      expect(group(p, 'wrapped').expected[0]).toBeGreaterThanOrEqual(0);
      expect(group(p, 'wrapped').expected[0]).toBeLessThan(360);
      let delta = wrap360(d.phiDeg - d.thetaDeg);
      if (delta > 180) delta -= 360;
      const right = d.thetaDeg + d.t * delta;
      expect(Math.abs(wrap360(group(p, 'right').expected[0] - right + 180) - 180)).toBeLessThan(1e-9);
      // the variant is built so that "reduce to [0°, 360°), then lerp" is the shortest way too
      expect(Math.abs(wrap360((1 - d.t) * d.thetaDeg + d.t * wrapped - right + 180) - 180)).toBeLessThan(1e-9);
      // and the naive lerp really is a different direction
      expect(Math.abs(wrap360(naive - right + 180) - 180)).toBeGreaterThan(1);
      break;
    }
    case 'quat-two-vectors': {
      const u1 = unit(d.v1),
        u2 = unit(d.v2);
      const c = dot(u1, u2);
      expect(group(p, 'cos').expected[0]).toBeCloseTo(c, 12);
      expect(group(p, 'theta').expected[0]).toBeCloseTo((Math.acos(c) * 180) / Math.PI, 9);
      const axis = group(p, 'axis').expected;
      expect(close(axis, unit(cross(d.v1, d.v2)), 1e-12)).toBe(true);
      const q = group(p, 'q').expected as Q;
      expect(len(q)).toBeCloseTo(1, 12);
      expect(close(sandwichAny(q, u1), u2, 1e-12)).toBe(true); // q v̂1 q⁻¹ = v̂2
      expect(closeUpToSign(q, axisAngle(cross(d.v1, d.v2), (Math.acos(c) * 180) / Math.PI), 1e-12)).toBe(true);
      break;
    }
  }
}

/** The typed form of a number a student might enter, rounded to `digits` decimals. */
const typed = (x: number, digits: number) => x.toFixed(digits);

function assertWellFormed(p: Problem): void {
  expect(p.prompt.length).toBeGreaterThan(10);
  expect(p.groups.length).toBeGreaterThan(0);
  expect(p.steps.length).toBeGreaterThan(0);
  for (const g of p.groups) {
    expect(g.expected.length).toBe(g.labels.length);
    for (const x of g.expected) expect(Number.isFinite(x)).toBe(true);
    // the exact answer, a 3-decimal hand calculation, and (for rotations) −q are all accepted
    expect(
      classify(
        g,
        g.expected.map((x) => typed(x, 8)),
      ).status,
      `${p.id}/${p.seed}/${g.id}`,
    ).toBe('correct');
    expect(
      classify(
        g,
        g.expected.map((x) => typed(x, 3)),
      ).status,
      `${p.id}/${p.seed}/${g.id} 3dp`,
    ).toBe('correct');
    if (g.signFree) {
      const r = classify(
        g,
        g.expected.map((x) => typed(-x, 4)),
      );
      expect(r.status).toBe('correct');
    }
    // every known mistake that is not the answer itself (up to rounding) is wrong, with a line of its own
    for (const m of g.mistakes ?? []) {
      const band = g.tolerance * 10;
      const isAnswer = (s: number) => m.values.every((x, i) => Math.abs(x - s * g.expected[i]) <= band);
      if (isAnswer(1) || (g.signFree && isAnswer(-1))) continue;
      const r = classify(
        g,
        m.values.map((x) => typed(x, 6)),
      );
      expect(r.status, `${p.id}/${p.seed}/${g.id}: ${m.kind}`).toBe('wrong');
      expect(r.kind, `${p.id}/${p.seed}/${g.id}: ${m.kind}`).not.toBe('unknown');
      expect(r.message.length).toBeGreaterThan(0);
    }
  }
  // all TeX compiles
  for (const s of p.steps)
    if (s.tex) expect(() => katex.renderToString(s.tex as string, { throwOnError: true, displayMode: true })).not.toThrow();
  // Inline TeX in the prompt, the solution's sentences, the legends and the groups' own lines compiles, balanced.
  const rich = [
    p.prompt,
    ...p.steps.map((st) => st.text),
    ...p.groups.flatMap((g) => [g.legend, ...(g.mistakes ?? []).map((m) => m.message ?? '')]),
  ];
  for (const text of rich) {
    expect(text.split('$').length % 2, text).toBe(1); // balanced $…$
    for (const m of text.matchAll(/\$([^$]+)\$/g)) expect(() => katex.renderToString(m[1], { throwOnError: true })).not.toThrow();
    // No raw subscript outside math ("q_y" shows as typed): names are $q_{y}$.
    expect(text.replace(/\$[^$]*\$/g, ''), text).not.toMatch(/_/);
  }
}

describe("slide problems (variant 0) have the slides' numbers", () => {
  it('quat-basics: q = (2, 2, 0, 1)', () => {
    const p = makeProblem('quat-basics', 0);
    expect(group(p, 'norm').expected[0]).toBeCloseTo(3, 12);
    expect(close(group(p, 'normalized').expected, [2 / 3, 2 / 3, 0, 1 / 3])).toBe(true);
    expect(close(group(p, 'conjugate').expected, [2 / 3, -2 / 3, 0, -1 / 3])).toBe(true);
    expect(close(group(p, 'inverse').expected, [2 / 3, -2 / 3, 0, -1 / 3])).toBe(true);
    expect(close(group(p, 'product').expected, [1, 0, 0, 0])).toBe(true);
    expect(classify(group(p, 'normalized'), ['2/3', '2/3', '0', '1/3']).status).toBe('correct');
    expect(classify(group(p, 'normalized'), ['-2/3', '-2/3', '0', '-1/3']).message).toMatch(/부호/);
    expect(classify(group(p, 'normalized'), ['2', '2', '0', '1']).message).toMatch(/단위 사원수가 아닙니다/);
    expect(classify(group(p, 'inverse'), ['2/9', '-2/9', '0', '-1/9']).message).toMatch(/정규화하기 전/);
  });

  it('quat-rotate-vector: p = (1, 1, 1) about (1, 0, −1) by 60°', () => {
    const p = makeProblem('quat-rotate-vector', 0);
    const s2 = Math.SQRT2,
      s6 = Math.sqrt(6);
    expect(closeUpToSign(group(p, 'q').expected, [Math.sqrt(3) / 2, s2 / 4, 0, -s2 / 4])).toBe(true);
    expect(close(group(p, 'rotated').expected, [0.5 + s6 / 4, 0.5 - s6 / 2, 0.5 + s6 / 4])).toBe(true);
    expect(classify(group(p, 'q'), ['√3/2', '√2/4', '0', '-√2/4']).status).toBe('correct');
    expect(classify(group(p, 'q'), ['-√3/2', '-√2/4', '0', '√2/4']).status).toBe('correct');
    expect(classify(group(p, 'q'), ['√3/2', '1/2', '0', '-1/2']).message).toMatch(/정규화/);
    expect(classify(group(p, 'q'), ['1/2', '√3/2/√2', '0', '-√3/2/√2']).message).toMatch(/반각/);
    expect(classify(group(p, 'rotated'), ['1/2 + √6/4', '1/2 - √6/2', '1/2 + √6/4']).status).toBe('correct');
    expect(classify(group(p, 'rotated'), ['1.112', '-0.725', '1.112']).status).toBe('correct');
    // the printed (1 − w²) formula's result is recognised
    const printed = [0.25 + Math.sqrt(6) / 4, 0.25 - Math.sqrt(6) / 2, 0.25 + Math.sqrt(6) / 4].map((x) => x.toFixed(4));
    expect(classify(group(p, 'rotated'), printed).message).toMatch(/1 − w²/);
  });

  it('quat-from-axis-angle: 90° about z, 60° about y, 45° about y', () => {
    const p = makeProblem('quat-from-axis-angle', 0);
    const h = Math.SQRT1_2;
    expect(close(group(p, 'q1').expected, [h, 0, 0, h])).toBe(true);
    expect(close(group(p, 'q2').expected, [Math.sqrt(3) / 2, 0, 0.5, 0])).toBe(true);
    expect(close(group(p, 'q3').expected, [Math.cos(Math.PI / 8), 0, Math.sin(Math.PI / 8), 0])).toBe(true);
    expect(classify(group(p, 'q3'), ['cos(22.5)', '0', 'sin(22.5)', '0']).status).toBe('correct');
    expect(classify(group(p, 'q1'), ['0', '0', '0', '1']).message).toMatch(/반각/);
  });

  it("quat-compose: Y 45° then X 90° is q_x q_y about the world x axis, q_y q_x about the box's own", () => {
    const p = makeProblem('quat-compose', 0);
    const c = Math.cos(Math.PI / 8),
      s = Math.sin(Math.PI / 8),
      h = Math.SQRT1_2;
    expect(close(group(p, 'world').expected, [h * c, h * c, h * s, h * s])).toBe(true);
    expect(close(group(p, 'local').expected, [h * c, h * c, h * s, -h * s])).toBe(true);
    expect(classify(group(p, 'world'), ['0.653', '0.653', '0.271', '0.271']).status).toBe('correct');
    expect(classify(group(p, 'local'), ['0.653', '0.653', '0.271', '-0.271']).status).toBe('correct');
    // Each reading's answer typed into the other's fields is named, not just marked wrong.
    expect(classify(group(p, 'world'), ['0.653', '0.653', '0.271', '-0.271']).message).toMatch(/\(b\) 로컬 축 해석/);
    expect(classify(group(p, 'local'), ['0.653', '0.653', '0.271', '0.271']).message).toMatch(/\(a\) 월드 축 해석/);
    expect(p.prompt).toMatch(/월드/);
    expect(p.prompt).toMatch(/로컬/);
    expect(p.extra).toBe(false);
  });

  it('quat-compose: the solution names its steps (a header per turn and per reading) and 가 follows q_y', () => {
    for (const seed of [0, ...SEEDS.slice(0, 40)]) {
      const p = makeProblem('quat-compose', seed);
      const heads = p.steps.filter((st) => st.heading).map((st) => st.text);
      expect(heads).toHaveLength(4);
      expect(heads[0]).toMatch(/^먼저 하는 회전 \$q_\{[xyz]\}\$: [xyz]축, θ = -?\d+°$/);
      expect(heads[1]).toMatch(/^나중에 하는 회전 \$q_\{[xyz]\}\$: [xyz]축, θ = -?\d+°$/);
      expect(heads[2]).toMatch(/^\(a\) 월드 [xyz]축 기준$/);
      expect(heads[3]).toMatch(/^\(b\) 박스의 로컬 [xyz]축 기준$/);
      // The six steps of the two turns come under the first two headers.
      expect(p.steps.findIndex((st) => st.text === heads[1])).toBe(4);
      expect(p.steps.findIndex((st) => st.text === heads[2])).toBe(8);
      // q_x, q_y, q_z end in a vowel (큐 엑스, 큐 와이, 큐 제트): 가, 는, 를, never 이, 은, 을.
      for (const st of p.steps) expect(st.text).not.toMatch(/q_\{[xyz]\}\$ (이|은|을)(?=\s|$)/);
    }
    expect(
      makeProblem('quat-compose', 0)
        .steps.map((st) => st.text)
        .join(' '),
    ).toMatch(/\$q_\{y\}\$ 가 먼저, \$q_\{x\}\$ 가 나중이면/);
  });

  it('"추가 연습": variants and exercises with numbers not from the lecture are marked extra', () => {
    for (const id of IDS) expect(makeProblem(id, 77).extra).toBe(true);
    expect(makeProblem('quat-two-vectors', 0).extra).toBe(true);
    expect(IDS.filter((id) => !makeProblem(id, 0).extra)).toEqual(IDS.filter((id) => id !== 'quat-two-vectors'));
  });

  it('angle-lerp: θ = 30°, φ = 390°', () => {
    const p = makeProblem('angle-lerp', 0);
    expect(group(p, 'naive').expected[0]).toBeCloseTo(210, 9);
    expect(group(p, 'wrapped').expected[0]).toBeCloseTo(30, 9);
    expect(group(p, 'right').expected[0]).toBeCloseTo(30, 9);
    expect(classify(group(p, 'right'), ['210']).message).toMatch(/단순 선형 보간/);
    expect(classify(group(p, 'wrapped'), ['390']).message).toMatch(/360° 미만/);
    expect(classify(group(p, 'right'), ['390']).status).toBe('correct'); // the same direction
  });

  it('quat-two-vectors: (1, 0, 0) onto (0, 1, 1)', () => {
    const p = makeProblem('quat-two-vectors', 0);
    expect(group(p, 'cos').expected[0]).toBeCloseTo(0, 12);
    expect(group(p, 'theta').expected[0]).toBeCloseTo(90, 9);
    expect(close(group(p, 'axis').expected, [0, -Math.SQRT1_2, Math.SQRT1_2])).toBe(true);
    expect(closeUpToSign(group(p, 'q').expected, [Math.SQRT1_2, 0, -0.5, 0.5])).toBe(true);
    expect(classify(group(p, 'axis'), ['0', '√2/2', '-√2/2']).message).toMatch(/외적 순서/);
    expect(classify(group(p, 'axis'), ['0', '-1', '1']).message).toMatch(/정규화/);
  });
});

describe.each(IDS)('%s: generated variants', (id) => {
  it('variant 0 and every seeded variant agree with an independent computation', () => {
    verify(makeProblem(id, 0));
    for (const seed of SEEDS) verify(makeProblem(id, seed));
  });

  it('every variant is well formed: accepted answers, real mistakes, compiling TeX', () => {
    assertWellFormed(makeProblem(id, 0));
    for (const seed of SEEDS.slice(0, 80)) assertWellFormed(makeProblem(id, seed));
  });

  it('a seed always gives the same problem, and seeds give a variety', () => {
    expect(makeProblem(id, 1234)).toEqual(makeProblem(id, 1234));
    const distinct = new Set(SEEDS.slice(0, 60).map((s) => JSON.stringify(makeProblem(id, s).data)));
    expect(distinct.size).toBeGreaterThan(5);
  });
});
