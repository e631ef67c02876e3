// The quaternion exercises: |q| and friends, rotating a vector, axis-angle to quaternion, and
// composing two turns (about the world axis and about the box's own).
import { quat, toRadians, vec, type Quat, type Vec3 } from '../math';
import { TOLERANCE_DERIVED } from './check';
import { decimal, eq, eqQuat, eqVec, quatValues, tex, texInts, texLinear, texTuple } from './format';
import {
  P,
  SIGN_NOTE_SHORT,
  axisAngleMistakes,
  axisAngleSteps,
  axisPlain,
  axisText,
  plain3,
  quatGroup,
  scalarGroup,
  texDeg,
  vecGroup,
} from './problem-parts';
import type { Built, Step, Turn } from './problem-types';
import { tr } from '../i18n/text';

// ---------------------------------------------------------------------------------------------
// quat-basics: q = (2, 2, 0, 1): |q|, q', q'*, q'^-1, q' q'^-1

export function buildBasics(q: Quat): Built {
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
    title: tr('사원수의 크기, 정규화, 켤레, 역', 'Norm, normalization, conjugate and inverse of a quaternion'),
    prompt: tr(
      `사원수 $q = ${qs}$ 가 $(w, x, y, z)$ 순서로 주어졌다. $|q|$, 정규화한 $q' = q/|q|$, 켤레 $q'^*$, 역사원수 $q'^{-1}$, 그리고 $q'\\,q'^{-1}$ 을 계산하시오.`,
      `The quaternion $q = ${qs}$ is given in the order $(w, x, y, z)$. Compute $|q|$, the normalized $q' = q/|q|$, the conjugate $q'^*$, the inverse $q'^{-1}$, and $q'\\,q'^{-1}$.`,
    ),
    groups: [
      scalarGroup('norm', tr('|q| (크기)', '|q| (norm)'), n, [
        {
          kind: 'squared-norm',
          values: [n * n],
          message: tr('제곱근을 씌우세요: |q| = √(w² + x² + y² + z²)', 'Take the square root: |q| = √(w² + x² + y² + z²)'),
        },
      ]),
      quatGroup('normalized', tr('q′ = q / |q| (정규화)', 'q′ = q / |q| (normalized)'), qn, {
        signFree: false,
        messages: {
          negated: tr(
            '−q′ 는 같은 회전이지만, 여기서는 q / |q| 그 자체를 구합니다: 부호를 그대로 두세요',
            '−q′ is the same rotation, but here q / |q| itself is asked for: keep the signs',
          ),
          conjugate: tr(
            '그것은 켤레 q′* 입니다: 정규화는 부호를 바꾸지 않고, 각 성분을 |q| 로 나누기만 합니다',
            'That is the conjugate q′*: normalizing changes no sign, it only divides each component by |q|',
          ),
        },
      }),
      quatGroup('conjugate', tr('q′* (켤레)', 'q′* (conjugate)'), conj, {
        signFree: false,
        messages: {
          conjugate: tr(
            '켤레는 벡터 부분의 부호를 바꿉니다: q* = (w, −v)',
            'The conjugate flips the sign of the vector part: q* = (w, −v)',
          ),
          'negated-conjugate': tr(
            'w 의 부호는 그대로 두고 벡터 부분만 바꿉니다: q* = (w, −v)',
            'Keep the sign of w and flip only the vector part: q* = (w, −v)',
          ),
          negated: tr('w 가 아니라 벡터 부분의 부호를 바꿉니다: q* = (w, −v)', 'Flip the sign of the vector part, not of w: q* = (w, −v)'),
        },
      }),
      quatGroup('inverse', tr('q′⁻¹ (역사원수)', 'q′⁻¹ (inverse)'), inv, {
        signFree: false,
        mistakes: [
          {
            kind: 'not-normalized',
            values: quatValues(invRaw),
            message: tr(
              '그것은 정규화하기 전 q 의 역 q*/|q|² 입니다: q′ 의 역을 구하세요',
              'That is q*/|q|², the inverse of q before normalizing: find the inverse of q′',
            ),
          },
        ],
        messages: {
          conjugate: tr(
            '역사원수는 q′* / |q′|² 입니다: 벡터 부분의 부호가 바뀝니다',
            'The inverse is q′* / |q′|²: the vector part changes sign',
          ),
          'negated-conjugate': tr(
            'w 의 부호는 그대로 두고 벡터 부분만 바꿉니다: q′⁻¹ = q′* = (w, −v)',
            'Keep the sign of w and flip only the vector part: q′⁻¹ = q′* = (w, −v)',
          ),
        },
      }),
      quatGroup('product', 'q′ q′⁻¹', prod, { signFree: false }),
    ],
    steps: [
      {
        text: tr('크기: 네 성분의 제곱의 합의 제곱근.', 'Norm: the square root of the sum of the squares of the four components.'),
        tex: `|q| = \\sqrt{${sq}} = \\sqrt{${tex(n * n)}} ${eq(n)}`,
      },
      {
        text: tr('정규화: 각 성분을 |q| 로 나눕니다.', 'Normalization: divide each component by |q|.'),
        tex: `q' = \\frac{q}{|q|} ${eqQuat(qn)}`,
      },
      {
        text: tr('켤레: 벡터 부분의 부호만 바꿉니다.', 'Conjugate: flip the sign of the vector part only.'),
        tex: `q'^* = (w, -\\mathbf v) ${eqQuat(conj)}`,
      },
      {
        text: tr(
          `역: q′* / |q′|². q′ 는 단위 사원수 (|q′| = ${decimal(quat.norm(qn))}) 이므로 역은 켤레와 같습니다.`,
          `Inverse: q′* / |q′|². q′ is a unit quaternion (|q′| = ${decimal(quat.norm(qn))}), so its inverse is its conjugate.`,
        ),
        tex: `q'^{-1} = \\frac{q'^*}{|q'|^2} = q'^* ${eqQuat(inv)}`,
      },
      {
        text: tr(
          '곱: Hamilton 곱 (w₁w₂ − v₁·v₂, w₁v₂ + w₂v₁ + v₁×v₂). v × (−v) = 0 이고 w² + v·v = |q′|² = 1 이므로 항등 사원수가 됩니다.',
          'Product: the Hamilton product (w₁w₂ − v₁·v₂, w₁v₂ + w₂v₁ + v₁×v₂). Since v × (−v) = 0 and w² + v·v = |q′|² = 1, it is the identity quaternion.',
        ),
        tex: `q'\\,q'^{-1} = (w^2 + \\mathbf v\\cdot\\mathbf v,\\ -w\\mathbf v + w\\mathbf v - \\mathbf v \\times \\mathbf v) = ${texTuple(quatValues(prod))}`,
      },
      {
        text: tr('참고: 정규화하지 않은 q 의 역은 q* / |q|² 입니다.', 'Note: the inverse of q, not normalized, is q* / |q|².'),
        tex: `q^{-1} = \\frac{q^*}{${tex(n * n)}} ${eqQuat(invRaw)}`,
      },
    ],
  };
}

let integerNormQuats: Quat[] | null = null;
/** Quaternions with small integer components, at least two of them non-zero, and an integer norm. */
export function integerNormQuatList(): Quat[] {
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

export function buildRotateVector(axis: Vec3, angleDeg: number, p: Vec3): Built {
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
  const closedTex = `$p' = (w^2 - \\mathbf v\\cdot\\mathbf v)\\,p + 2(\\mathbf v\\cdot p)\\,\\mathbf v + 2w(\\mathbf v\\times p)$`;
  return {
    title: tr('사원수로 벡터 회전하기', 'Rotating a vector with a quaternion'),
    prompt: tr(
      `벡터 $p = ${texInts(p)}$ 를 회전축 $r = ${texInts(axis)}$ 에 대해 $${texDeg(angleDeg)}$ 만큼 회전한다. 먼저 단위 사원수 $q$ 를 구하고, 회전 후 벡터 $p' = q\\,p\\,q^{-1}$ 을 계산하시오. 닫힌 식 ${closedTex} 로 검산해 보세요.`,
      `The vector $p = ${texInts(p)}$ is rotated by $${texDeg(angleDeg)}$ about the rotation axis $r = ${texInts(axis)}$. First find the unit quaternion $q$, then compute the rotated vector $p' = q\\,p\\,q^{-1}$. Check it with the closed form ${closedTex}.`,
    ),
    note: SIGN_NOTE_SHORT,
    groups: [
      quatGroup('q', tr('단위 사원수 q', 'Unit quaternion q'), q, { signFree: true, mistakes: axisAngleMistakes(turn) }),
      vecGroup('rotated', tr('회전된 벡터 p′', 'Rotated vector p′'), pr, TOLERANCE_DERIVED, [
        {
          kind: 'printed-formula',
          values: [...printed],
          message: tr(
            '슬라이드에 인쇄된 (1 − w²)p 식을 쓴 것 같습니다: p 의 계수는 w² − v·v (= 2w² − 1) 입니다',
            'This looks like the (1 − w²)p formula printed on the slide: the coefficient of p is w² − v·v (= 2w² − 1)',
          ),
        },
        {
          kind: 'conjugate',
          values: [...backwards],
          message: tr(
            '반대 방향으로 돌렸습니다: p′ = q p q⁻¹ 입니다 (q⁻¹ p q 가 아님)',
            'Turned the other way: p′ = q p q⁻¹ (not q⁻¹ p q)',
          ),
        },
      ]),
    ],
    steps: [
      ...axisAngleSteps(turn, 'q'),
      {
        text: tr(
          'p 를 순수 사원수 (0, p) 로 놓고, 먼저 q p 를 계산합니다 (Hamilton 곱).',
          'Write p as the pure quaternion (0, p) and first compute q p (the Hamilton product).',
        ),
        tex: `q\\,p = q \\otimes ${texInts([0, ...p])} ${eqQuat(qp)}`,
      },
      {
        text: tr('단위 사원수의 역은 켤레입니다: q⁻¹ = q*.', 'The inverse of a unit quaternion is its conjugate: q⁻¹ = q*.'),
        tex: `q^{-1} ${eqQuat(qinv)}`,
      },
      {
        text: tr(
          '(q p) q⁻¹ 의 스칼라 부분은 0 이고, 벡터 부분이 p′ 입니다.',
          'The scalar part of (q p) q⁻¹ is 0, and its vector part is p′.',
        ),
        tex: `(q\\,p)\\,q^{-1} ${eqQuat(qpq)}`,
      },
      {
        text: tr('닫힌 식으로 검산: 계수를 하나씩 구합니다.', 'Check with the closed form: find the coefficients one by one.'),
        tex: `w^2 - \\mathbf v\\cdot\\mathbf v ${eq(c)},\\quad \\mathbf v\\cdot p ${eq(vp)},\\quad \\mathbf v\\times p ${eqVec(vxp)}`,
      },
      {
        text: tr('합치면 같은 답이 나옵니다.', 'Putting them together gives the same answer.'),
        tex: `p' = ${texLinear(
          [
            [c, 'p'],
            [2 * vp, '\\mathbf v'],
            [2 * q.w, '(\\mathbf v\\times p)'],
          ].filter(([k]) => Math.abs(k as number) > 1e-12) as [number, string][],
        )} ${eqVec(closed)}`,
      },
      {
        text: tr(
          `검산: 회전은 길이를 바꾸지 않습니다 (|p| = |p′| = ${decimal(vec.length(p), 4)}). 슬라이드에 인쇄된 (1 − w²)p 식은 ${plain3(printed)} 을 주어 길이가 ${decimal(vec.length(printed), 3)} 로 바뀝니다.`,
          `Check: a rotation does not change length (|p| = |p′| = ${decimal(vec.length(p), 4)}). The (1 − w²)p formula printed on the slide gives ${plain3(printed)}, whose length is ${decimal(vec.length(printed), 3)}.`,
        ),
      },
    ],
  };
}

// ---------------------------------------------------------------------------------------------
// quat-from-axis-angle: 90° about z, 60° about y, 45° about y

export function buildFromAxisAngle(items: readonly Turn[]): Built {
  const texts = items.map((t, i) =>
    tr(`(${i + 1}) ${axisText(t)}으로 $${texDeg(t.angleDeg)}$`, `(${i + 1}) $${texDeg(t.angleDeg)}$ about ${axisText(t)}`),
  );
  const groups = items.map((t, i) => {
    const q = quat.fromAxisAngle(t.axis, toRadians(t.angleDeg));
    const legend = tr(
      `(${i + 1}) ${axisPlain(t)} ${decimal(t.angleDeg)}° 의 q`,
      `(${i + 1}) q for ${decimal(t.angleDeg)}° about the ${axisPlain(t)}`,
    );
    return quatGroup(`q${i + 1}`, legend, q, { signFree: true, mistakes: axisAngleMistakes(t) });
  });
  const steps: Step[] = [
    {
      text: tr('공식: 단위 회전축 r̂ 과 각 θ 로', 'The formula, with the unit rotation axis r̂ and the angle θ:'),
      tex: `q = \\left(\\cos\\tfrac{\\theta}{2},\\ \\sin\\tfrac{\\theta}{2}\\,\\hat{\\mathbf r}\\right)`,
    },
  ];
  items.forEach((t, i) => {
    const sub = axisAngleSteps(t, `q_{${i + 1}}`);
    steps.push({ heading: true, text: `(${i + 1}) ${axisPlain(t)}, θ = ${decimal(t.angleDeg)}°` }, ...sub);
  });
  return {
    title: tr('회전축과 각으로 사원수 만들기', 'A quaternion from an axis and an angle'),
    prompt: tr(
      `다음 회전을 나타내는 단위 사원수 $q = (w, x, y, z)$ 를 구하시오: ${texts.join(', ')}. (반각에 주의: $w = \\cos(\\theta/2)$)`,
      `Find the unit quaternion $q = (w, x, y, z)$ of each rotation: ${texts.join(', ')}. (Mind the half-angle: $w = \\cos(\\theta/2)$)`,
    ),
    note: SIGN_NOTE_SHORT,
    groups,
    steps,
  };
}

// ---------------------------------------------------------------------------------------------
// quat-compose: Y 45° then X 90°, the second turn read about the world axis and about the box's own

export function buildCompose(first: Turn, second: Turn): Built {
  const q1 = quat.fromAxisAngle(first.axis, toRadians(first.angleDeg));
  const q2 = quat.fromAxisAngle(second.axis, toRadians(second.angleDeg));
  const world = quat.mul(q2, q1);
  const local = quat.mul(q1, q2);
  const n1 = first.name ?? '1',
    n2 = second.name ?? '2';
  // KaTeX: q_{y}; in sentences and legends as inline math, $q_{y}$. "q_y", "q_x", "q_z" (큐 와이,
  // 큐 엑스, 큐 제트) end in a vowel: 가, 는, 를, 로.
  const s1 = `q_{${n1}}`,
    s2 = `q_{${n2}}`;
  const m1 = `$${s1}$`,
    m2 = `$${s2}$`;
  const v1: Vec3 = [q1.x, q1.y, q1.z],
    v2: Vec3 = [q2.x, q2.y, q2.z];
  const second2 = axisPlain(second);
  const sandwich = `$${s2}\\,(${s1}\\,p\\,${s1}^{-1})\\,${s2}^{-1} = (${s2}\\,${s1})\\,p\\,(${s2}\\,${s1})^{-1}$`;
  return {
    title: tr('두 회전의 결합: 월드 축과 로컬 축', 'Composing two rotations: world axes and local axes'),
    prompt: tr(
      `${axisText(first, true)}으로 $${texDeg(first.angleDeg)}$ 회전한 후에 ${axisText(second, true)}으로 $${texDeg(second.angleDeg)}$ 회전한다. 두 번째 회전의 ${second2}은 (a) 고정된 월드 ${second2}, (b) 첫 회전으로 돌아간 박스의 로컬 ${second2} 두 가지로 읽을 수 있다. 사원수 $${s1}$, $${s2}$ 와, (a), (b) 각각의 결합한 사원수 $q$ 를 구하시오.`,
      `Rotate by $${texDeg(first.angleDeg)}$ about ${axisText(first, true)}, then by $${texDeg(second.angleDeg)}$ about ${axisText(second, true)}. The second rotation's ${second2} can be read in two ways: (a) the fixed world ${second2}, (b) the box's local ${second2}, turned by the first rotation. Find the quaternions $${s1}$ and $${s2}$ and, for (a) and for (b), the combined quaternion $q$.`,
    ),
    note: SIGN_NOTE_SHORT,
    groups: [
      quatGroup('first', tr(`먼저 하는 회전 ${m1}`, `First rotation ${m1}`), q1, { signFree: true, mistakes: axisAngleMistakes(first) }),
      quatGroup('second', tr(`나중에 하는 회전 ${m2}`, `Second rotation ${m2}`), q2, {
        signFree: true,
        mistakes: axisAngleMistakes(second),
      }),
      quatGroup('world', tr(`(a) 월드 ${second2} 기준의 q`, `(a) q with the world ${second2}`), world, {
        signFree: true,
        tolerance: TOLERANCE_DERIVED,
        mistakes: [
          {
            kind: 'other-order',
            values: quatValues(local),
            message: tr(
              `그것은 (b) 로컬 축 해석의 답 $${s1}\\,${s2}$ 입니다: 고정된 월드 축으로 나중에 도는 회전은 왼쪽에 곱합니다, $q = ${s2}\\,${s1}$`,
              `That is $${s1}\\,${s2}$, the answer of (b), the local-axis reading: a later rotation about a fixed world axis multiplies on the left, $q = ${s2}\\,${s1}$`,
            ),
          },
        ],
      }),
      quatGroup('local', tr(`(b) 박스의 로컬 ${second2} 기준의 q`, `(b) q with the box's local ${second2}`), local, {
        signFree: true,
        tolerance: TOLERANCE_DERIVED,
        mistakes: [
          {
            kind: 'other-order',
            values: quatValues(world),
            message: tr(
              `그것은 (a) 월드 축 해석의 답 $${s2}\\,${s1}$ 입니다: 박스 자신의 축으로 나중에 도는 회전은 오른쪽에 곱합니다, $q = ${s1}\\,${s2}$`,
              `That is $${s2}\\,${s1}$, the answer of (a), the world-axis reading: a later rotation about the box's own axis multiplies on the right, $q = ${s1}\\,${s2}$`,
            ),
          },
        ],
      }),
    ],
    steps: [
      {
        heading: true,
        text: tr(
          `먼저 하는 회전 ${m1}: ${axisPlain(first)}, θ = ${decimal(first.angleDeg)}°`,
          `First rotation ${m1}: ${axisPlain(first)}, θ = ${decimal(first.angleDeg)}°`,
        ),
      },
      ...axisAngleSteps(first, s1),
      {
        heading: true,
        text: tr(
          `나중에 하는 회전 ${m2}: ${axisPlain(second)}, θ = ${decimal(second.angleDeg)}°`,
          `Second rotation ${m2}: ${axisPlain(second)}, θ = ${decimal(second.angleDeg)}°`,
        ),
      },
      ...axisAngleSteps(second, s2),
      { heading: true, text: tr(`(a) 월드 ${second2} 기준`, `(a) With the world ${second2}`) },
      {
        text: tr(
          `회전은 오른쪽부터 적용됩니다. ${m1} 가 먼저, ${m2} 가 나중이면 ${sandwich} 이므로`,
          `Rotations apply from the right. With ${m1} first and ${m2} second, ${sandwich}, so`,
        ),
        tex: `q_{(a)} = ${s2}\\,${s1}`,
      },
      {
        text: tr(
          'Hamilton 곱 (w₂w₁ − v₂·v₁, w₂v₁ + w₁v₂ + v₂×v₁) 의 각 항:',
          'The terms of the Hamilton product (w₂w₁ − v₂·v₁, w₂v₁ + w₁v₂ + v₂×v₁):',
        ),
        tex: `w_2 w_1 - \\mathbf v_2\\cdot\\mathbf v_1 ${eq(q2.w * q1.w - vec.dot(v2, v1))},\\quad \\mathbf v_2 \\times \\mathbf v_1 ${eqVec(vec.cross(v2, v1))}`,
      },
      { text: tr('따라서', 'So'), tex: `q_{(a)} = ${s2}\\,${s1} ${eqQuat(world)}` },
      { heading: true, text: tr(`(b) 박스의 로컬 ${second2} 기준`, `(b) With the box's local ${second2}`) },
      {
        text: tr(
          `첫 회전 뒤 박스의 ${second2}은 월드에서 ${m1} 로 돌아간 축이므로, 그 축으로 도는 회전은 $${s1}\\,${s2}\\,${s1}^{-1}$ 입니다. 이것을 나중 회전으로 ${m1} 의 왼쪽에 곱하면 $${s1}^{-1}\\,${s1}$ 가 1 이 되어 지워집니다.`,
          `After the first rotation, the box's ${second2} is the world axis turned by ${m1}, so the rotation about it is $${s1}\\,${s2}\\,${s1}^{-1}$. As the later rotation it multiplies ${m1} on the left, where $${s1}^{-1}\\,${s1}$ is 1 and cancels.`,
        ),
        tex: `q_{(b)} = (${s1}\\,${s2}\\,${s1}^{-1})\\,${s1} = ${s1}\\,${s2} ${eqQuat(local)}`,
      },
      {
        text: tr(
          `두 답은 외적 항의 부호만 다른 다른 회전입니다. cyclone 의 q *= m 은 q ← q m (오른쪽에 곱함) 이므로, ${m1} 에서 시작해 ${m2} 를 *= 로 곱하면 (b) 로컬 축, ${m2} 에서 시작해 ${m1} 를 곱하면 (a) 월드 축의 답입니다.`,
          `The two answers are different rotations, differing only in the sign of the cross-product term. In cyclone, q *= m is q ← q m (multiplying on the right), so starting from ${m1} and multiplying by ${m2} with *= gives (b), the local-axis answer; starting from ${m2} and multiplying by ${m1} gives (a), the world-axis answer.`,
        ),
      },
    ],
  };
}
