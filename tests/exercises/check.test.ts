import { describe, expect, it } from 'vitest';
import { angleDiffDeg, TOLERANCE, TOLERANCE_DEG, type AnswerGroup } from '../../src/exercises/check';
import { classify } from '../../src/exercises/classify';

const H = Math.SQRT1_2;

const scalar = (expected: number, extra: Partial<AnswerGroup> = {}): AnswerGroup => ({
  id: 's',
  legend: 'x',
  kind: 'scalar',
  labels: [''],
  expected: [expected],
  tolerance: TOLERANCE,
  ...extra,
});

/** The mark of a group's lone field with `input` typed in it. */
const mark = (g: AnswerGroup, input: string) => classify(g, [input]).fields[0];

const rotation: AnswerGroup = {
  id: 'q',
  legend: 'q',
  kind: 'quat',
  labels: ['w', 'x', 'y', 'z'],
  expected: [H, 0, 0, H], // 90° about z
  tolerance: TOLERANCE,
  signFree: true,
  unit: true,
};

describe('a lone field: tolerance', () => {
  it('accepts a hand calculation to three decimals and exact expressions', () => {
    const g = scalar(Math.sqrt(3) / 2);
    for (const s of ['0.866', '0.8660', '√3/2', 'sqrt(3)/2', 'cos(30)', 'sin(60°)', 'sin(pi/3)']) {
      expect(mark(g, s).status, s).toBe('correct');
    }
  });

  it('calls a two-decimal rounding "close" and a real error "wrong"', () => {
    const g = scalar(Math.sqrt(3) / 2);
    const close = mark(g, '0.87');
    expect(close.status).toBe('close');
    expect(close.message).toMatch(/거의/);
    expect(mark(g, '0.5').status).toBe('wrong');
    expect(mark(g, '-0.866').status).toBe('wrong');
  });

  it('is empty for blank input and invalid (with the parser message) for bad input', () => {
    const g = scalar(1);
    expect(mark(g, '  ').status).toBe('empty');
    const bad = mark(g, 'abc');
    expect(bad.status).toBe('invalid');
    expect(bad.message).toMatch(/알 수 없는 이름/);
    expect(mark(g, '1//2').status).toBe('invalid');
    expect(mark(g, '1/0').message).toMatch(/0으로 나눌 수 없/);
  });

  it('boundary: exactly at the tolerance is accepted, just beyond it is not', () => {
    const g = scalar(0.5);
    expect(mark(g, String(0.5 + TOLERANCE * 0.999)).status).toBe('correct');
    expect(mark(g, String(0.5 + TOLERANCE * 1.01)).status).toBe('close');
  });
});

describe('a lone field: angles', () => {
  const angle = (deg: number, periodic: boolean): AnswerGroup => ({
    id: 'a',
    legend: 'θ',
    kind: 'angle',
    labels: [''],
    expected: [deg],
    tolerance: TOLERANCE_DEG,
    periodic,
  });

  it('reads π-expressions as radians and everything else as degrees', () => {
    const g = angle(60, false);
    for (const s of ['60', '60°', 'pi/3', 'π/3', 'acos(0.5)', '180/3']) expect(mark(g, s).status, s).toBe('correct');
  });

  it('hints when a number looks like radians', () => {
    const r = mark(angle(60, false), '1.0472');
    expect(r.status).toBe('wrong');
    expect(r.message).toMatch(/라디안/);
  });

  it('periodic angles accept any multiple of 360°, others do not', () => {
    expect(mark(angle(210, true), '-150').status).toBe('correct');
    expect(mark(angle(210, true), '570').status).toBe('correct');
    expect(mark(angle(30, false), '390').status).toBe('wrong');
    expect(mark(angle(0, true), '359.99').status).toBe('correct');
  });

  it('angleDiffDeg wraps into (−180, 180]', () => {
    expect(angleDiffDeg(390, 30)).toBeCloseTo(0, 12);
    expect(angleDiffDeg(10, 350)).toBeCloseTo(20, 12);
    expect(angleDiffDeg(350, 10)).toBeCloseTo(-20, 12);
    expect(angleDiffDeg(180, 0)).toBeCloseTo(180, 12);
  });
});

describe('classify: quaternions up to sign', () => {
  it('accepts q and −q for a rotation, and says why for −q', () => {
    const plus = classify(rotation, ['√2/2', '0', '0', '√2/2']);
    expect(plus.status).toBe('correct');
    expect(plus.negated).toBe(false);
    const minus = classify(rotation, ['-√2/2', '0', '0', '-0.7071']);
    expect(minus.status).toBe('correct');
    expect(minus.negated).toBe(true);
    expect(minus.message).toMatch(/같은 회전/);
  });

  it('does not accept a mix of signs', () => {
    const r = classify(rotation, ['0.7071', '0', '0', '-0.7071']);
    expect(r.status).toBe('wrong');
    expect(r.fields.filter((f) => f.status === 'correct')).toHaveLength(3);
  });

  it('judges a partial answer against the sign the student started with', () => {
    const r = classify(rotation, ['-0.7071', '', '', '']);
    expect(r.status).toBe('partial');
    expect(r.negated).toBe(true);
    expect(r.fields[0].status).toBe('correct');
    expect(classify(rotation, ['', '', '', '']).status).toBe('empty');
  });

  it('is strict about sign when the answer is an algebraic quantity, not a rotation', () => {
    const strict: AnswerGroup = {
      ...rotation,
      signFree: false,
      mistakes: [{ kind: 'negated', values: [-H, 0, 0, -H], message: '부호를 그대로 두세요' }],
    };
    const r = classify(strict, ['-0.7071', '0', '0', '-0.7071']);
    expect(r.status).toBe('wrong');
    expect(r.message).toBe('부호를 그대로 두세요');
  });

  it('spots a right direction with the wrong length', () => {
    const r = classify(rotation, ['1', '0', '0', '1']);
    expect(r.status).toBe('wrong');
    expect(r.message).toMatch(/단위 사원수가 아닙니다/);
    const neg = classify(rotation, ['-2', '0', '0', '-2']);
    expect(neg.message).toMatch(/단위 사원수가 아닙니다/);
  });

  it('reports the first parse error of the group', () => {
    const r = classify(rotation, ['0.7071', 'abc', '0', '0.7071']);
    expect(r.status).toBe('invalid');
    expect(r.fields[1].status).toBe('invalid');
    expect(r.message).toMatch(/알 수 없는 이름/);
  });

  it('names a known mistake once every field is filled', () => {
    const g: AnswerGroup = { ...rotation, mistakes: [{ kind: 'half-angle', values: [0, 0, 0, 1], message: '반각을 쓰세요' }] };
    expect(classify(g, ['0', '0', '0', '1']).message).toBe('반각을 쓰세요');
    expect(classify(g, ['0', '0', '0', '-1']).message).toBe('반각을 쓰세요'); // sign-free: −mistake too
    expect(classify(g, ['0', '0', '', '1']).message).not.toBe('반각을 쓰세요');
  });
});

describe('classify: vectors per component', () => {
  const v: AnswerGroup = {
    id: 'v',
    legend: 'p′',
    kind: 'vector',
    labels: ['x', 'y', 'z'],
    expected: [1.1124, -0.7247, 1.1124],
    tolerance: 5e-3,
  };
  it('marks each component on its own', () => {
    const r = classify(v, ['1.112', '0.7247', '1.11']);
    expect(r.fields.map((f) => f.status)).toEqual(['correct', 'wrong', 'correct']);
    expect(r.status).toBe('wrong');
  });
  it('never accepts −v for a vector', () => {
    expect(classify(v, ['-1.1124', '0.7247', '-1.1124']).status).toBe('wrong');
  });
});
