// The lecture's "다음을 계산하시오" exercises as problem generators. Every expected value and every
// number of the worked solutions comes from src/math; variant 0 is the slide's own numbers, other
// variants come from a seeded RNG (so a seed always gives the same problem).
import { angle2d, quat, toDegrees, toRadians, vec, type Quat, type Vec3 } from '../math';
import type { ExerciseId } from './catalog';
import { TOLERANCE, TOLERANCE_DEG, TOLERANCE_DERIVED, type AnswerGroup, type Mistake } from './check';
import { decimal, eq, eqQuat, eqVec, quatValues, tex, texInts, texLinear, texTuple } from './format';
import { int, mulberry32, pick, type Rng } from './rng';

/** One step of a worked solution: a Korean sentence and a display formula (KaTeX source). */
export interface Step {
  readonly text: string;
  readonly tex?: string;
}

/** The numbers a problem was built from (tests recompute the answers from these independently). */
export type ProblemData =
  | { readonly id: 'quat-basics'; readonly q: Quat }
  | { readonly id: 'quat-rotate-vector'; readonly axis: Vec3; readonly angleDeg: number; readonly p: Vec3 }
  | { readonly id: 'quat-from-axis-angle'; readonly items: readonly Turn[] }
  | { readonly id: 'quat-compose'; readonly first: Turn; readonly second: Turn }
  | { readonly id: 'angle-lerp'; readonly thetaDeg: number; readonly phiDeg: number; readonly t: number }
  | { readonly id: 'quat-two-vectors'; readonly v1: Vec3; readonly v2: Vec3 };

/** A rotation given as an axis and an angle in degrees; `name` is the axis's name if it has one. */
export interface Turn {
  readonly axis: Vec3;
  readonly angleDeg: number;
  readonly name?: 'x' | 'y' | 'z';
}

export interface Problem {
  readonly id: ExerciseId;
  /** 0 = the slide's own numbers; any other value reproduces a "새 문제" variant. */
  readonly seed: number;
  /** Short Korean heading of the card. */
  readonly title: string;
  /** Korean prompt; `$…$` marks inline KaTeX. */
  readonly prompt: string;
  /** Extra Korean note shown under the prompt (e.g. why −q is accepted). */
  readonly note?: string;
  readonly groups: readonly AnswerGroup[];
  readonly steps: readonly Step[];
  readonly data: ProblemData;
}

type Built = Omit<Problem, 'id' | 'seed' | 'data'>;

const QUAT_LABELS = ['w', 'x', 'y', 'z'] as const;
const VEC_LABELS = ['x', 'y', 'z'] as const;
const ANGLES = [30, 45, 60, 90, 120, 180] as const;
const AXIS_NAMES = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] } as const satisfies Record<string, Vec3>;

const SIGN_NOTE_SHORT =
  '사원수 답은 부호를 바꾼 −q 도 정답으로 받습니다: −q 는 반대 축 −r̂ 으로 360° − θ 만큼 도는 같은 회전이고, q p q⁻¹ 에서 부호가 두 번 곱해져 사라지기 때문입니다.';

// ---------------------------------------------------------------------------------------------
// Small helpers

const P = (v: Vec3): Quat => ({ w: 0, x: v[0], y: v[1], z: v[2] });
const neg = (xs: readonly number[]): number[] => xs.map((x) => -x);
const same = (a: readonly number[], b: readonly number[], eps = 1e-9): boolean => a.every((x, i) => Math.abs(x - b[i]) <= eps);

function quatGroup(
  id: string,
  legend: string,
  q: Quat,
  opts: { signFree: boolean; tolerance?: number; mistakes?: Mistake[] },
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
  };
}

function vecGroup(id: string, legend: string, v: Vec3, tolerance: number, mistakes?: Mistake[]): AnswerGroup {
  return { id, legend, kind: 'vector', labels: VEC_LABELS, expected: [...v], tolerance, mistakes };
}

function scalarGroup(id: string, legend: string, x: number, mistakes?: Mistake[]): AnswerGroup {
  return { id, legend, kind: 'scalar', labels: [''], expected: [x], tolerance: TOLERANCE, mistakes };
}

function angleGroup(id: string, legend: string, deg: number, periodic: boolean, mistakes?: Mistake[]): AnswerGroup {
  return { id, legend, kind: 'angle', labels: [''], expected: [deg], tolerance: TOLERANCE_DEG, periodic, mistakes };
}

/** Keeps only the mistakes that differ from the right answer (and from −answer for sign-free groups). */
function distinct(answer: readonly number[], signFree: boolean, mistakes: Mistake[]): Mistake[] {
  const seen: (readonly number[])[] = [answer];
  if (signFree) seen.push(neg(answer));
  const out: Mistake[] = [];
  for (const m of mistakes) {
    if (seen.some((s) => same(s, m.values, 1e-6))) continue;
    seen.push(m.values);
    if (signFree) seen.push(neg(m.values));
    out.push(m);
  }
  return out;
}

/** "z축" (or "Z축") for a named axis, else "축 $(1, 1, 0)$" (prompt text with inline KaTeX). */
function axisText(t: Turn, upper = false): string {
  return t.name ? `${upper ? t.name.toUpperCase() : t.name}축` : `축 $${texInts(t.axis)}$`;
}

/** Plain-text axis name: "z축" or "축 (1, 1, 0)". */
function axisPlain(t: Turn): string {
  return t.name ? `${t.name}축` : `축 ${plain3(t.axis)}`;
}

/** KaTeX for an angle in degrees. */
const texDeg = (deg: number): string => `${decimal(deg)}^\\circ`;
/** texDeg, in parentheses when negative (after a product sign). */
const texDegP = (deg: number): string => (deg < 0 ? `(${texDeg(deg)})` : texDeg(deg));
/** A plain-text number with a real minus sign. */
const minus = (s: string): string => s.replace('-', '−');

/** Steps that build q = (cos θ/2, sin θ/2 · r̂) for one turn, with numbers from src/math. */
function axisAngleSteps(t: Turn, sym: string): Step[] {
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

/** Mistakes for "the quaternion of this turn": full angle instead of half, unnormalized axis. */
function axisAngleMistakes(t: Turn): Mistake[] {
  const rad = toRadians(t.angleDeg);
  const rhat = vec.normalize(t.axis);
  const full: Quat = { w: Math.cos(rad), x: Math.sin(rad) * rhat[0], y: Math.sin(rad) * rhat[1], z: Math.sin(rad) * rhat[2] };
  const s = Math.sin(rad / 2);
  const raw: Quat = { w: Math.cos(rad / 2), x: s * t.axis[0], y: s * t.axis[1], z: s * t.axis[2] };
  return [
    { values: quatValues(full), message: 'θ 가 아니라 반각 θ/2 를 씁니다: w = cos(θ/2), v = sin(θ/2)·r̂' },
    { values: quatValues(raw), message: '회전축을 먼저 정규화하세요: r̂ = r / |r|' },
  ];
}

// ---------------------------------------------------------------------------------------------
// quat-basics: q = (2, 2, 0, 1): |q|, q', q'*, q'^-1, q' q'^-1

function buildBasics(q: Quat): Built {
  const n = quat.norm(q);
  const qn = quat.normalize(q);
  const conj = quat.conjugate(qn);
  const inv = quat.inverse(qn);
  const prod = quat.mul(qn, inv);
  const invRaw = quat.inverse(q);
  const qs = texInts(quatValues(q));
  const sq = quatValues(q)
    .map((c) => (c < 0 ? `(${decimal(c)})^2` : `${decimal(c)}^2`))
    .join(' + ');
  return {
    title: '사원수의 크기, 정규화, 켤레, 역',
    prompt: `사원수 $q = ${qs}$ 가 $(w, x, y, z)$ 순서로 주어졌다. $|q|$, 정규화한 $q' = q/|q|$, 켤레 $q'^*$, 역 사원수 $q'^{-1}$, 그리고 $q'\\,q'^{-1}$ 을 계산하시오.`,
    groups: [
      scalarGroup('norm', '|q| (크기)', n, [{ values: [n * n], message: '제곱근을 씌우세요: |q| = √(w² + x² + y² + z²)' }]),
      quatGroup('normalized', 'q′ = q / |q| (정규화)', qn, {
        signFree: false,
        mistakes: distinct(quatValues(qn), false, [
          { values: neg(quatValues(qn)), message: '−q′ 는 같은 회전이지만, 여기서는 q / |q| 그 자체를 구합니다: 부호를 그대로 두세요' },
        ]),
      }),
      quatGroup('conjugate', 'q′* (켤레)', conj, {
        signFree: false,
        mistakes: distinct(quatValues(conj), false, [
          { values: quatValues(qn), message: '켤레는 벡터 부분의 부호를 바꿉니다: q* = (w, −v)' },
          { values: neg(quatValues(qn)), message: 'w 의 부호는 그대로 두고 벡터 부분만 바꿉니다: q* = (w, −v)' },
        ]),
      }),
      quatGroup('inverse', 'q′⁻¹ (역 사원수)', inv, {
        signFree: false,
        mistakes: distinct(quatValues(inv), false, [
          { values: quatValues(invRaw), message: '그것은 정규화하기 전 q 의 역 q*/|q|² 입니다: q′ 의 역을 구하세요' },
          { values: quatValues(qn), message: '역 사원수는 q′* / |q′|² 입니다: 벡터 부분의 부호가 바뀝니다' },
        ]),
      }),
      quatGroup('product', 'q′ q′⁻¹', prod, { signFree: false }),
    ],
    steps: [
      { text: '크기: 네 성분의 제곱의 합의 제곱근.', tex: `|q| = \\sqrt{${sq}} = \\sqrt{${tex(n * n)}} ${eq(n)}` },
      { text: '정규화: 각 성분을 |q| 로 나눕니다.', tex: `q' = \\frac{q}{|q|} ${eqQuat(qn)}` },
      { text: '켤레: 벡터 부분의 부호만 바꿉니다.', tex: `q'^* = (w, -\\mathbf v) ${eqQuat(conj)}` },
      {
        text: `역: q′* / |q′|². q′ 는 단위 사원수 (|q′| = ${decimal(quat.norm(qn))}) 이므로 역은 켤레와 같습니다.`,
        tex: `q'^{-1} = \\frac{q'^*}{|q'|^2} = q'^* ${eqQuat(inv)}`,
      },
      {
        text: '곱: 해밀턴 곱 (w₁w₂ − v₁·v₂, w₁v₂ + w₂v₁ + v₁×v₂). v × (−v) = 0 이고 w² + v·v = |q′|² = 1 이므로 항등 사원수가 됩니다.',
        tex: `q'\\,q'^{-1} = (w^2 + \\mathbf v\\cdot\\mathbf v,\\ -w\\mathbf v + w\\mathbf v - \\mathbf v \\times \\mathbf v) = ${texTuple(quatValues(prod))}`,
      },
      {
        text: '참고: 정규화하지 않은 q 의 역은 q* / |q|² 입니다.',
        tex: `q^{-1} = \\frac{q^*}{${tex(n * n)}} ${eqQuat(invRaw)}`,
      },
    ],
  };
}

let integerNormQuats: Quat[] | null = null;
/** Quaternions with small integer components, at least two of them non-zero, and an integer norm. */
function integerNormQuatList(): Quat[] {
  if (integerNormQuats) return integerNormQuats;
  const out: Quat[] = [];
  for (let w = -4; w <= 4; w++)
    for (let x = -4; x <= 4; x++)
      for (let y = -4; y <= 4; y++)
        for (let z = -4; z <= 4; z++) {
          const n2 = w * w + x * x + y * y + z * z;
          const n = Math.round(Math.sqrt(n2));
          const nonzero = [w, x, y, z].filter((c) => c !== 0).length;
          if (w > 0 && nonzero >= 2 && n * n === n2 && n > 1) out.push({ w, x, y, z });
        }
  integerNormQuats = out;
  return out;
}

// ---------------------------------------------------------------------------------------------
// quat-rotate-vector: p = (1, 1, 1) about (1, 0, −1) by 60°

function buildRotateVector(axis: Vec3, angleDeg: number, p: Vec3): Built {
  const turn: Turn = { axis, angleDeg };
  const q = quat.fromAxisAngle(axis, toRadians(angleDeg));
  const qinv = quat.inverse(q);
  const qp = quat.mul(q, P(p));
  const qpq = quat.mul(qp, qinv);
  const pr = quat.rotate(q, p);
  const closed = quat.rotateClosedForm(q, p);
  const printed = quat.rotatePrinted(q, p);
  const backwards = quat.rotate(qinv, p);
  const v: Vec3 = [q.x, q.y, q.z];
  const c = q.w * q.w - vec.dot(v, v);
  const vp = vec.dot(v, p);
  const vxp = vec.cross(v, p);
  return {
    title: '사원수로 벡터 회전하기',
    prompt: `벡터 $p = ${texInts(p)}$ 를 회전축 $r = ${texInts(axis)}$ 에 대해 $${texDeg(angleDeg)}$ 만큼 회전한다. 먼저 단위 사원수 $q$ 를 구하고, 회전 후 벡터 $p' = q\\,p\\,q^{-1}$ 을 계산하시오. 닫힌 식 $p' = (w^2 - \\mathbf v\\cdot\\mathbf v)\\,p + 2(\\mathbf v\\cdot p)\\,\\mathbf v + 2w(\\mathbf v\\times p)$ 로 검산해 보세요.`,
    note: SIGN_NOTE_SHORT,
    groups: [
      quatGroup('q', '단위 사원수 q', q, { signFree: true, mistakes: distinct(quatValues(q), true, axisAngleMistakes(turn)) }),
      vecGroup(
        'rotated',
        '회전된 벡터 p′',
        pr,
        TOLERANCE_DERIVED,
        distinct([...pr], false, [
          { values: [...printed], message: '슬라이드에 인쇄된 (1 − w²)p 식을 쓴 것 같습니다: p 의 계수는 w² − v·v (= 2w² − 1) 입니다' },
          { values: [...backwards], message: '반대 방향으로 돌렸습니다: p′ = q p q⁻¹ 입니다 (q⁻¹ p q 가 아님)' },
        ]),
      ),
    ],
    steps: [
      ...axisAngleSteps(turn, 'q'),
      {
        text: 'p 를 순수 사원수 (0, p) 로 놓고, 먼저 q p 를 계산합니다 (해밀턴 곱).',
        tex: `q\\,p = q \\otimes ${texInts([0, ...p])} ${eqQuat(qp)}`,
      },
      { text: '단위 사원수의 역은 켤레입니다: q⁻¹ = q*.', tex: `q^{-1} ${eqQuat(qinv)}` },
      { text: '(q p) q⁻¹ 의 스칼라 부분은 0 이고, 벡터 부분이 p′ 입니다.', tex: `(q\\,p)\\,q^{-1} ${eqQuat(qpq)}` },
      {
        text: '닫힌 식으로 검산: 계수를 하나씩 구합니다.',
        tex: `w^2 - \\mathbf v\\cdot\\mathbf v ${eq(c)},\\quad \\mathbf v\\cdot p ${eq(vp)},\\quad \\mathbf v\\times p ${eqVec(vxp)}`,
      },
      {
        text: '합치면 같은 답이 나옵니다.',
        tex: `p' = ${texLinear(
          [
            [c, 'p'],
            [2 * vp, '\\mathbf v'],
            [2 * q.w, '(\\mathbf v\\times p)'],
          ].filter(([k]) => Math.abs(k as number) > 1e-12) as [number, string][],
        )} ${eqVec(closed)}`,
      },
      {
        text: `검산: 회전은 길이를 바꾸지 않습니다 (|p| = |p′| = ${decimal(vec.length(p), 4)}). 슬라이드에 인쇄된 (1 − w²)p 식은 ${plain3(printed)} 을 주어 길이가 ${decimal(vec.length(printed), 3)} 로 바뀝니다.`,
      },
    ],
  };
}

/** A short plain-text tuple for sentences and legends: "(1.112, −0.725, 1.112)". */
function plain3(v: readonly number[]): string {
  return `(${v.map((x) => decimal(x, 3).replace('-', '−')).join(', ')})`;
}

// ---------------------------------------------------------------------------------------------
// quat-from-axis-angle: 90° about z, 60° about y, 45° about y

function buildFromAxisAngle(items: readonly Turn[]): Built {
  const texts = items.map((t, i) => `(${i + 1}) ${axisText(t)}으로 $${texDeg(t.angleDeg)}$`);
  const groups = items.map((t, i) => {
    const q = quat.fromAxisAngle(t.axis, toRadians(t.angleDeg));
    const legend = `(${i + 1}) ${axisPlain(t)} ${decimal(t.angleDeg)}° 의 q`;
    return quatGroup(`q${i + 1}`, legend, q, { signFree: true, mistakes: distinct(quatValues(q), true, axisAngleMistakes(t)) });
  });
  const steps: Step[] = [
    {
      text: '공식: 단위 회전축 r̂ 과 각 θ 로',
      tex: `q = \\left(\\cos\\tfrac{\\theta}{2},\\ \\sin\\tfrac{\\theta}{2}\\,\\hat{\\mathbf r}\\right)`,
    },
  ];
  items.forEach((t, i) => {
    const sub = axisAngleSteps(t, `q_{${i + 1}}`);
    steps.push({ text: `(${i + 1}) ${axisPlain(t)}, θ = ${decimal(t.angleDeg)}°` }, ...sub);
  });
  return {
    title: '회전축과 각으로 사원수 만들기',
    prompt: `다음 회전을 나타내는 단위 사원수 $q = (w, x, y, z)$ 를 구하시오: ${texts.join(', ')}. (반각에 주의: $w = \\cos(\\theta/2)$)`,
    note: SIGN_NOTE_SHORT,
    groups,
    steps,
  };
}

// ---------------------------------------------------------------------------------------------
// quat-compose: Y 45° then X 90°

function buildCompose(first: Turn, second: Turn): Built {
  const q1 = quat.fromAxisAngle(first.axis, toRadians(first.angleDeg));
  const q2 = quat.fromAxisAngle(second.axis, toRadians(second.angleDeg));
  const q = quat.mul(q2, q1);
  const wrong = quat.mul(q1, q2);
  const n1 = first.name ?? '1',
    n2 = second.name ?? '2';
  const s1 = `q_{${n1}}`,
    s2 = `q_{${n2}}`; // KaTeX
  const p1 = `q_${n1}`,
    p2 = `q_${n2}`; // plain text
  const v1: Vec3 = [q1.x, q1.y, q1.z],
    v2: Vec3 = [q2.x, q2.y, q2.z];
  return {
    title: '두 회전의 결합',
    prompt: `${axisText(first, true)}으로 $${texDeg(first.angleDeg)}$ 회전한 후에 ${axisText(second, true)}으로 $${texDeg(second.angleDeg)}$ 회전한다. 두 회전의 사원수 $${s1}$, $${s2}$ 와, 두 회전을 결합한 하나의 사원수 $q$ 를 구하시오 (곱하는 순서에 주의).`,
    note: SIGN_NOTE_SHORT,
    groups: [
      quatGroup('first', `먼저 하는 회전 ${p1}`, q1, {
        signFree: true,
        mistakes: distinct(quatValues(q1), true, axisAngleMistakes(first)),
      }),
      quatGroup('second', `나중에 하는 회전 ${p2}`, q2, {
        signFree: true,
        mistakes: distinct(quatValues(q2), true, axisAngleMistakes(second)),
      }),
      quatGroup('composed', '결합한 사원수 q', q, {
        signFree: true,
        tolerance: TOLERANCE_DERIVED,
        mistakes: distinct(quatValues(q), true, [
          {
            values: quatValues(wrong),
            message: `곱하는 순서가 반대입니다: 먼저 적용하는 회전이 오른쪽에 옵니다, q = ${p2} ${p1}`,
          },
        ]),
      }),
    ],
    steps: [
      ...axisAngleSteps(first, s1),
      ...axisAngleSteps(second, s2),
      {
        text: `회전은 오른쪽부터 적용됩니다: ${p1} 가 먼저, ${p2} 가 나중에 적용되면 ${p2} (${p1} p ${p1}⁻¹) ${p2}⁻¹ = (${p2} ${p1}) p (${p2} ${p1})⁻¹ 이므로`,
        tex: `q = ${s2}\\,${s1}`,
      },
      {
        text: '해밀턴 곱 (w₂w₁ − v₂·v₁, w₂v₁ + w₁v₂ + v₂×v₁) 의 각 항:',
        tex: `w_2 w_1 - \\mathbf v_2\\cdot\\mathbf v_1 ${eq(q2.w * q1.w - vec.dot(v2, v1))},\\quad \\mathbf v_2 \\times \\mathbf v_1 ${eqVec(vec.cross(v2, v1))}`,
      },
      { text: '따라서', tex: `q = ${s2}\\,${s1} ${eqQuat(q)}` },
      { text: '순서를 바꾸면 다른 회전입니다 (외적 항의 부호가 바뀜):', tex: `${s1}\\,${s2} ${eqQuat(wrong)}` },
    ],
  };
}

// ---------------------------------------------------------------------------------------------
// angle-lerp: θ = 30°, φ = 390°, t = 0.5

function buildAngleLerp(thetaDeg: number, phiDeg: number, t: number): Built {
  const a = toRadians(thetaDeg),
    b = toRadians(phiDeg);
  const naive = toDegrees(angle2d.lerp(a, b, t));
  const wrapped = toDegrees(angle2d.wrap(b));
  const right = toDegrees(angle2d.lerpShortest(a, b, t));
  const viaWrapped = toDegrees(angle2d.lerp(a, angle2d.wrap(b), t));
  const ts = decimal(t);
  return {
    title: '2D 각도의 보간',
    prompt: `2D 각도 $\\theta = ${texDeg(thetaDeg)}$ 에서 $\\phi = ${texDeg(phiDeg)}$ 로 $t = ${ts}$ 만큼 보간한다. (1) 단순 선형 보간 $(1-t)\\theta + t\\phi$, (2) $\\phi$ 를 $[0^\\circ, 360^\\circ)$ 로 줄인 값, (3) 제대로 (가까운 쪽으로) 보간한 각을 도 단위로 구하시오.`,
    groups: [
      angleGroup('naive', '(1) 단순 선형 보간 (°)', naive, true),
      angleGroup(
        'wrapped',
        '(2) [0°, 360°) 로 줄인 φ (°)',
        wrapped,
        false,
        [phiDeg, wrapped - 360, wrapped + 360]
          .filter((x) => Math.abs(x - wrapped) > 1e-6)
          .map((x) => ({ values: [x], message: '같은 각이지만 0° 이상 360° 미만으로 줄이세요' })),
      ),
      angleGroup('right', '(3) 올바른 보간 (°)', right, true, [
        { values: [naive], message: '그것은 단순 선형 보간 값입니다: 먼저 φ 를 [0°, 360°) 로 줄인 뒤 보간하세요' },
      ]),
    ],
    steps: [
      {
        text: '단순 선형 보간은 각도를 그냥 숫자로 섞습니다.',
        tex: `(1-t)\\theta + t\\phi = ${decimal(1 - t)}\\cdot${texDegP(thetaDeg)} + ${ts}\\cdot${texDegP(phiDeg)} = ${texDeg(naive)}`,
      },
      {
        text: `${minus(decimal(phiDeg))}° 와 ${decimal(wrapped)}° 는 같은 방향이므로 (360° 의 배수 차이), 범위를 [0°, 360°) 로 제한합니다.`,
        tex: `\\phi = ${texDeg(phiDeg)} \\equiv ${texDeg(wrapped)}`,
      },
      {
        text: '같은 범위의 두 각 사이를 (가까운 쪽으로) 보간합니다.',
        tex: `(1-t)\\,${texDeg(thetaDeg)} + t\\,${texDeg(wrapped)} = ${texDeg(viaWrapped)}`,
      },
      {
        text: `단순 보간은 t = ${ts} 에서 ${minus(decimal(naive))}° 를 줍니다: t 가 0 → 1 로 가는 동안 거의 같은 자리에 있어야 할 물체가 한 바퀴를 통째로 돌아 버립니다.`,
      },
    ],
  };
}

// ---------------------------------------------------------------------------------------------
// quat-two-vectors: the quaternion that turns v1 onto v2

function buildTwoVectors(v1: Vec3, v2: Vec3): Built {
  const u1 = vec.normalize(v1),
    u2 = vec.normalize(v2);
  const cos = vec.dot(u1, u2);
  const theta = toDegrees(Math.acos(Math.min(1, Math.max(-1, cos))));
  const r = vec.cross(u1, u2);
  const rhat = vec.normalize(r);
  const q = quat.fromUnitVectors(v1, v2);
  const s = Math.sqrt(2 * (1 + cos));
  const printed = quat.fromUnitVectorsPrinted(v1, v2);
  const sh = Math.sin(toRadians(theta / 2));
  const rawAxisQ: Quat = { w: Math.cos(toRadians(theta / 2)), x: sh * r[0], y: sh * r[1], z: sh * r[2] };
  const check = quat.rotate(q, u1);
  const len1 = vec.length(v1),
    len2 = vec.length(v2);
  return {
    title: '두 벡터 사이의 사원수',
    prompt: `벡터 $v_1 = ${texInts(v1)}$ 을 $v_2 = ${texInts(v2)}$ 로 돌리는 (가장 작은) 회전을 구하시오: 정규화한 두 벡터의 내적 $\\cos\\theta = \\hat v_1\\cdot\\hat v_2$, 각 $\\theta$ (도), 회전축 $\\hat{\\mathbf r} = \\frac{v_1\\times v_2}{|v_1\\times v_2|}$, 단위 사원수 $q$.`,
    note: SIGN_NOTE_SHORT,
    groups: [
      scalarGroup(
        'cos',
        'cos θ = v̂₁ · v̂₂',
        cos,
        [{ values: [vec.dot(v1, v2)], message: '두 벡터를 먼저 정규화하세요: cos θ = (v₁ · v₂) / (|v₁| |v₂|)' }].filter(
          (m) => Math.abs(m.values[0] - cos) > 1e-6,
        ),
      ),
      angleGroup('theta', '각 θ (°)', theta, false),
      vecGroup(
        'axis',
        '회전축 r̂ (단위 벡터)',
        rhat,
        TOLERANCE,
        distinct([...rhat], false, [
          { values: neg(rhat), message: '외적 순서가 반대입니다: r = v₁ × v₂ (v₂ × v₁ 이 아님)' },
          { values: [...vec.cross(v1, v2)], message: '외적을 정규화하세요: r̂ = r / |r|' },
          { values: [...r], message: '외적을 정규화하세요: 단위 벡터끼리의 외적도 길이가 sin θ 입니다' },
        ]),
      ),
      quatGroup('q', '단위 사원수 q', q, {
        signFree: true,
        mistakes: distinct(quatValues(q), true, [
          { values: quatValues(printed), message: '슬라이드에 인쇄된 (2s, r/s) 식입니다: 올바른 식은 q = (s/2, r/s), s = √(2(1 + v̂₁·v̂₂))' },
          { values: quatValues(rawAxisQ), message: '정규화하지 않은 외적을 축으로 썼습니다: v = sin(θ/2) r̂ 이어야 합니다' },
          { values: quatValues(quat.conjugate(q)), message: '방향이 반대입니다: v₁ 을 v₂ 로 돌리는 회전입니다 (축 v₁ × v₂)' },
        ]),
      }),
    ],
    steps: [
      {
        text: '두 벡터를 정규화합니다.',
        tex: `\\hat v_1 = ${Math.abs(len1 - 1) < 1e-12 ? texInts(v1) : `\\frac{${texInts(v1)}}{${tex(len1)}}`},\\quad \\hat v_2 = ${Math.abs(len2 - 1) < 1e-12 ? texInts(v2) : `\\frac{${texInts(v2)}}{${tex(len2)}}`}`,
      },
      {
        text: '내적으로 각을 구합니다.',
        tex: `\\cos\\theta = \\hat v_1\\cdot\\hat v_2 ${eq(cos)},\\quad \\theta = \\arccos(${tex(cos)}) = ${texDeg(Math.round(theta * 1e4) / 1e4)}`,
      },
      {
        text: '외적으로 축을 구하고 정규화합니다 (단위 벡터끼리의 외적은 길이가 sin θ).',
        tex: `\\hat v_1\\times\\hat v_2 ${eqVec(r)},\\quad \\hat{\\mathbf r} ${eqVec(rhat)}`,
      },
      {
        text: '반각을 넣습니다.',
        tex: `q = \\left(\\cos\\tfrac{\\theta}{2},\\ \\sin\\tfrac{\\theta}{2}\\,\\hat{\\mathbf r}\\right) ${eqQuat(q)}`,
      },
      {
        text: '다른 방법 ("Special cases", 정정된 식): s = √(2(1 + v̂₁·v̂₂)), q = (s/2, (v̂₁ × v̂₂)/s). 슬라이드에 인쇄된 (2s, r/s) 는 오타입니다.',
        tex: `s ${eq(s)},\\quad q = \\left(\\tfrac{s}{2},\\ \\tfrac{\\hat v_1\\times\\hat v_2}{s}\\right) ${eqQuat(q)}`,
      },
      { text: '검산: q v̂₁ q⁻¹ 이 v̂₂ 와 같아야 합니다.', tex: `q\\,\\hat v_1\\,q^{-1} ${eqVec(check)}` },
    ],
  };
}

let friendlyPairs: [Vec3, Vec3][][] | null = null;
/**
 * Pairs of small integer vectors, neither parallel nor antiparallel, at a "table" angle
 * (cos θ ∈ {0, ±1/2, ±√2/2, ±√3/2}), bucketed by that angle so every angle is equally likely.
 */
function friendlyPairBuckets(): [Vec3, Vec3][][] {
  if (friendlyPairs) return friendlyPairs;
  const vs: Vec3[] = [];
  for (let x = -1; x <= 2; x++) for (let y = -1; y <= 2; y++) for (let z = -1; z <= 2; z++) if (x || y || z) vs.push([x, y, z]);
  const cosines = [0, 0.5, -0.5, Math.SQRT1_2, -Math.SQRT1_2, Math.sqrt(3) / 2, -Math.sqrt(3) / 2];
  const buckets: [Vec3, Vec3][][] = cosines.map(() => []);
  for (const a of vs)
    for (const b of vs) {
      if (vec.length(vec.cross(a, b)) < 1e-9) continue;
      const c = vec.dot(a, b) / (vec.length(a) * vec.length(b));
      const k = cosines.findIndex((x) => Math.abs(x - c) < 1e-12);
      if (k >= 0) buckets[k].push([a, b]);
    }
  friendlyPairs = buckets.filter((b) => b.length > 0);
  return friendlyPairs;
}

// ---------------------------------------------------------------------------------------------
// Variants

const SLIDE: { readonly [K in ExerciseId]: Extract<ProblemData, { id: K }> } = {
  'quat-basics': { id: 'quat-basics', q: { w: 2, x: 2, y: 0, z: 1 } },
  'quat-rotate-vector': { id: 'quat-rotate-vector', axis: [1, 0, -1], angleDeg: 60, p: [1, 1, 1] },
  'quat-from-axis-angle': {
    id: 'quat-from-axis-angle',
    items: [
      { axis: AXIS_NAMES.z, angleDeg: 90, name: 'z' },
      { axis: AXIS_NAMES.y, angleDeg: 60, name: 'y' },
      { axis: AXIS_NAMES.y, angleDeg: 45, name: 'y' },
    ],
  },
  'quat-compose': {
    id: 'quat-compose',
    first: { axis: AXIS_NAMES.y, angleDeg: 45, name: 'y' },
    second: { axis: AXIS_NAMES.x, angleDeg: 90, name: 'x' },
  },
  'angle-lerp': { id: 'angle-lerp', thetaDeg: 30, phiDeg: 390, t: 0.5 },
  'quat-two-vectors': { id: 'quat-two-vectors', v1: [1, 0, 0], v2: [0, 1, 1] },
};

function smallVec(rng: Rng, lo: number, hi: number): Vec3 {
  for (let i = 0; i < 100; i++) {
    const v: Vec3 = [int(rng, lo, hi), int(rng, lo, hi), int(rng, lo, hi)];
    if (v[0] || v[1] || v[2]) return v;
  }
  return [1, 1, 0];
}

function namedTurn(rng: Rng, angles: readonly number[], avoid?: 'x' | 'y' | 'z'): Turn {
  const names = (['x', 'y', 'z'] as const).filter((n) => n !== avoid);
  const name = pick(rng, names);
  return { axis: AXIS_NAMES[name], angleDeg: pick(rng, angles), name };
}

const RANDOM: { readonly [K in ExerciseId]: (rng: Rng) => Extract<ProblemData, { id: K }> } = {
  'quat-basics': (rng) => ({ id: 'quat-basics', q: pick(rng, integerNormQuatList()) }),
  'quat-rotate-vector': (rng) => {
    const axis = smallVec(rng, -1, 1);
    let p = smallVec(rng, -2, 2);
    for (let i = 0; i < 50 && vec.length(vec.cross(axis, p)) < 1e-9; i++) p = smallVec(rng, -2, 2);
    if (vec.length(vec.cross(axis, p)) < 1e-9) {
      // Practically unreachable: an integer vector off the axis.
      const c = vec.cross(axis, [1, 0, 0]);
      p = vec.length(c) > 0 ? c : vec.cross(axis, [0, 1, 0]);
    }
    return { id: 'quat-rotate-vector', axis, angleDeg: pick(rng, [30, 45, 60, 90, 120]), p };
  },
  'quat-from-axis-angle': (rng) => {
    const a = namedTurn(rng, [...ANGLES, -90, -45]);
    const b = namedTurn(rng, ANGLES, a.name);
    const diagonals: Vec3[] = [
      [1, 1, 0],
      [0, 1, 1],
      [1, 0, 1],
      [1, -1, 0],
      [1, 1, 1],
      [0, 1, -1],
    ];
    const c: Turn = { axis: pick(rng, diagonals), angleDeg: pick(rng, [60, 90, 120, 180]) };
    return { id: 'quat-from-axis-angle', items: [a, b, c] };
  },
  'quat-compose': (rng) => {
    const first = namedTurn(rng, [30, 45, 60, 90, 120]);
    const second = namedTurn(rng, [45, 60, 90, 180], first.name);
    return { id: 'quat-compose', first, second };
  },
  'angle-lerp': (rng) => {
    // θ in [0°, 360°) and wrap(φ) within 90° of it, so "reduce φ to [0°, 360°), then lerp" is also
    // the shortest way; φ is a full turn away so the naive lerp spins.
    const theta = 30 * int(rng, 0, 11);
    const deltas = [-60, -30, 0, 30, 60, 90].filter((d) => theta + d >= 0 && theta + d < 360);
    const phi = theta + pick(rng, deltas) + 360 * pick(rng, [1, -1]);
    return { id: 'angle-lerp', thetaDeg: theta, phiDeg: phi, t: pick(rng, [0.5, 0.25, 0.75]) };
  },
  'quat-two-vectors': (rng) => {
    const [v1, v2] = pick(rng, pick(rng, friendlyPairBuckets()));
    return { id: 'quat-two-vectors', v1, v2 };
  },
};

function build(data: ProblemData): Built {
  switch (data.id) {
    case 'quat-basics':
      return buildBasics(data.q);
    case 'quat-rotate-vector':
      return buildRotateVector(data.axis, data.angleDeg, data.p);
    case 'quat-from-axis-angle':
      return buildFromAxisAngle(data.items);
    case 'quat-compose':
      return buildCompose(data.first, data.second);
    case 'angle-lerp':
      return buildAngleLerp(data.thetaDeg, data.phiDeg, data.t);
    case 'quat-two-vectors':
      return buildTwoVectors(data.v1, data.v2);
  }
}

/** The problem of exercise `id` from explicit numbers. */
export function problemFromData(data: ProblemData, seed = 0): Problem {
  return { id: data.id, seed, data, ...build(data) };
}

/** The generator of exercise `id`: `rng` null gives the slide's own numbers (variant 0). */
export function generate(id: ExerciseId, rng: Rng | null, seed = 0): Problem {
  const data = rng ? RANDOM[id](rng) : SLIDE[id];
  return problemFromData(data, seed);
}

/** Variant `seed` of exercise `id`: 0 is the slide's problem, anything else a seeded "새 문제". */
export function makeProblem(id: ExerciseId, seed: number): Problem {
  const s = seed >>> 0;
  return s === 0 ? generate(id, null, 0) : generate(id, mulberry32(s), s);
}
