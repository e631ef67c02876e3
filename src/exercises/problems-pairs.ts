// The exercises on two directions: interpolating 2D angles (30° and 390°), and the quaternion
// that turns one vector onto another.
import { angle2d, quat, toDegrees, toRadians, vec, type Quat, type Vec3 } from '../math';
import { TOLERANCE } from './check';
import { decimal, eq, eqQuat, eqVec, quatValues, tex, texInts } from './format';
import {
  SIGN_NOTE_SHORT,
  angleGroup,
  axisAngleMistakes,
  minus,
  neg,
  quatGroup,
  scalarGroup,
  texDeg,
  texDegP,
  vecGroup,
} from './problem-parts';
import type { Built } from './problem-types';
import { tr } from '../i18n/text';

// ---------------------------------------------------------------------------------------------
// angle-lerp: θ = 30°, φ = 390°, t = 0.5

export function buildAngleLerp(thetaDeg: number, phiDeg: number, t: number): Built {
  const a = toRadians(thetaDeg),
    b = toRadians(phiDeg);
  const naive = toDegrees(angle2d.lerp(a, b, t));
  const wrapped = toDegrees(angle2d.wrap(b));
  const right = toDegrees(angle2d.lerpShortest(a, b, t));
  const viaWrapped = toDegrees(angle2d.lerp(a, angle2d.wrap(b), t));
  const ts = decimal(t);
  return {
    title: tr('2D 각도의 보간', 'Interpolating 2D angles'),
    prompt: tr(
      `2D 각도 $\\theta = ${texDeg(thetaDeg)}$ 에서 $\\phi = ${texDeg(phiDeg)}$ 로 $t = ${ts}$ 만큼 보간한다. (1) 단순 선형 보간 $(1-t)\\theta + t\\phi$, (2) $\\phi$ 를 $[0^\\circ, 360^\\circ)$ 로 줄인 값, (3) 제대로 (가까운 쪽으로) 보간한 각을 도 단위로 구하시오.`,
      `Interpolate from the 2D angle $\\theta = ${texDeg(thetaDeg)}$ to $\\phi = ${texDeg(phiDeg)}$ at $t = ${ts}$. Find, in degrees, (1) the plain linear interpolation $(1-t)\\theta + t\\phi$, (2) $\\phi$ reduced to $[0^\\circ, 360^\\circ)$, and (3) the angle interpolated properly (the short way).`,
    ),
    groups: [
      angleGroup('naive', tr('(1) 단순 선형 보간 (°)', '(1) Plain linear interpolation (°)'), naive, true, [
        {
          kind: 'wrapped',
          values: [viaWrapped],
          message: tr(
            '그것은 (3) 올바른 보간의 값입니다: (1) 은 φ 를 줄이지 않고 (1 − t)θ + tφ 를 그대로 계산합니다',
            'That is the value of (3), the proper interpolation: (1) computes (1 − t)θ + tφ as it is, without reducing φ',
          ),
        },
      ]),
      // Any angle equal to it modulo 360° but outside [0°, 360°) is "unreduced" (the classifier's own rule).
      angleGroup('wrapped', tr('(2) [0°, 360°) 로 줄인 φ (°)', '(2) φ reduced to [0°, 360°) (°)'), wrapped, false),
      angleGroup('right', tr('(3) 올바른 보간 (°)', '(3) Proper interpolation (°)'), right, true, [
        {
          kind: 'unreduced',
          values: [naive],
          message: tr(
            '그것은 (1) 단순 선형 보간의 값입니다: 먼저 φ 를 [0°, 360°) 로 줄인 뒤 보간하세요',
            'That is the value of (1), the plain linear interpolation: first reduce φ to [0°, 360°), then interpolate',
          ),
        },
      ]),
    ],
    steps: [
      {
        text: tr('단순 선형 보간은 각도를 그냥 숫자로 섞습니다.', 'Plain linear interpolation mixes the angles as mere numbers.'),
        tex: `(1-t)\\theta + t\\phi = ${decimal(1 - t)}\\cdot${texDegP(thetaDeg)} + ${ts}\\cdot${texDegP(phiDeg)} = ${texDeg(naive)}`,
      },
      {
        text: tr(
          `${minus(decimal(phiDeg))}° 와 ${decimal(wrapped)}° 는 같은 방향이므로 (360° 의 배수 차이), 범위를 [0°, 360°) 로 제한합니다.`,
          `${minus(decimal(phiDeg))}° and ${decimal(wrapped)}° are the same direction (they differ by a multiple of 360°), so restrict the range to [0°, 360°).`,
        ),
        tex: `\\phi = ${texDeg(phiDeg)} \\equiv ${texDeg(wrapped)}`,
      },
      {
        text: tr(
          '같은 범위의 두 각 사이를 (가까운 쪽으로) 보간합니다.',
          'Interpolate between the two angles in the same range (the short way).',
        ),
        tex: `(1-t)\\,${texDeg(thetaDeg)} + t\\,${texDeg(wrapped)} = ${texDeg(viaWrapped)}`,
      },
      {
        text: tr(
          `단순 보간은 t = ${ts} 에서 ${minus(decimal(naive))}° 를 줍니다: t 가 0 → 1 로 가는 동안 거의 같은 자리에 있어야 할 물체가 한 바퀴를 통째로 돌아 버립니다.`,
          `The plain interpolation gives ${minus(decimal(naive))}° at t = ${ts}: as t goes 0 → 1, an object that should stay nearly in place spins through a whole turn.`,
        ),
      },
    ],
  };
}

// ---------------------------------------------------------------------------------------------
// quat-two-vectors: the quaternion that turns v1 onto v2

export function buildTwoVectors(v1: Vec3, v2: Vec3): Built {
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
  // The axis not normalized: the unit vectors' cross product (length sin θ), and v₁ × v₂ itself.
  const rawAxisQ: Quat = { w: Math.cos(toRadians(theta / 2)), x: sh * r[0], y: sh * r[1], z: sh * r[2] };
  const raw = vec.cross(v1, v2);
  const check = quat.rotate(q, u1);
  const len1 = vec.length(v1),
    len2 = vec.length(v2);
  const cosTex = `$\\cos\\theta = \\hat v_1\\cdot\\hat v_2$`;
  const axisTex = `$\\hat{\\mathbf r} = \\frac{v_1\\times v_2}{|v_1\\times v_2|}$`;
  return {
    title: tr('두 벡터 사이의 사원수', 'The quaternion between two vectors'),
    prompt: tr(
      `벡터 $v_1 = ${texInts(v1)}$ 을 $v_2 = ${texInts(v2)}$ 방향으로 돌리는 (가장 작은) 회전을 구하시오: 정규화한 두 벡터의 내적 ${cosTex}, 각 $\\theta$ (도), 회전축 ${axisTex}, 단위 사원수 $q$.`,
      `Find the (smallest) rotation that turns the vector $v_1 = ${texInts(v1)}$ toward $v_2 = ${texInts(v2)}$: the dot product of the two normalized vectors ${cosTex}, the angle $\\theta$ (degrees), the rotation axis ${axisTex}, and the unit quaternion $q$.`,
    ),
    note: SIGN_NOTE_SHORT,
    groups: [
      scalarGroup('cos', 'cos θ = v̂₁ · v̂₂', cos, [
        {
          kind: 'not-normalized',
          values: [vec.dot(v1, v2)],
          message: tr(
            '두 벡터를 먼저 정규화하세요: cos θ = (v₁ · v₂) / (|v₁| |v₂|)',
            'Normalize the two vectors first: cos θ = (v₁ · v₂) / (|v₁| |v₂|)',
          ),
        },
      ]),
      angleGroup('theta', tr('각 θ (°)', 'Angle θ (°)'), theta, false),
      vecGroup('axis', tr('회전축 r̂ (단위 벡터)', 'Rotation axis r̂ (unit vector)'), rhat, TOLERANCE, [
        {
          kind: 'cross-order',
          values: neg(rhat),
          message: tr(
            '외적 순서가 반대입니다: r = v₁ × v₂ (v₂ × v₁ 이 아님)',
            'The cross product is in the wrong order: r = v₁ × v₂ (not v₂ × v₁)',
          ),
        },
        {
          kind: 'unnormalized-axis',
          values: [...raw],
          message: tr('외적을 정규화하세요: r̂ = r / |r|', 'Normalize the cross product: r̂ = r / |r|'),
        },
        {
          kind: 'unnormalized-axis',
          values: [...r],
          message: tr(
            '외적을 정규화하세요: 단위 벡터끼리의 외적도 길이가 sin θ 입니다',
            'Normalize the cross product: even the cross product of two unit vectors has length sin θ',
          ),
        },
      ]),
      quatGroup('q', tr('단위 사원수 q', 'Unit quaternion q'), q, {
        signFree: true,
        mistakes: [
          {
            kind: 'printed-formula',
            values: quatValues(printed),
            message: tr(
              '슬라이드에 인쇄된 (2s, r/s) 식입니다: 올바른 식은 q = (s/2, r/s), s = √(2(1 + v̂₁·v̂₂))',
              'That is the (2s, r/s) formula printed on the slide: the right one is q = (s/2, r/s), s = √(2(1 + v̂₁·v̂₂))',
            ),
          },
          { kind: 'unnormalized-axis', values: quatValues(rawAxisQ) },
          // θ for θ/2, the axis v₁ × v₂ not normalized, degrees and radians mixed up.
          ...axisAngleMistakes({ axis: raw, angleDeg: theta }),
        ],
        messages: {
          conjugate: tr(
            '방향이 반대입니다: 그것은 v₂ 방향을 v₁ 방향으로 돌리는 회전 q* 입니다. 축은 v₁ × v₂ 입니다 (v₂ × v₁ 이 아님)',
            'The direction is reversed: that is q*, the rotation that turns v₂ toward v₁. The axis is v₁ × v₂ (not v₂ × v₁)',
          ),
          'unnormalized-axis': tr(
            '정규화하지 않은 외적을 축으로 썼습니다: v = sin(θ/2) r̂ 이어야 합니다 (r̂ = r / |r|)',
            'The cross product was used as the axis without normalizing it: v must be sin(θ/2) r̂ (r̂ = r / |r|)',
          ),
        },
      }),
    ],
    steps: [
      {
        text: tr('두 벡터를 정규화합니다.', 'Normalize the two vectors.'),
        tex: `\\hat v_1 = ${Math.abs(len1 - 1) < 1e-12 ? texInts(v1) : `\\frac{${texInts(v1)}}{${tex(len1)}}`},\\quad \\hat v_2 = ${Math.abs(len2 - 1) < 1e-12 ? texInts(v2) : `\\frac{${texInts(v2)}}{${tex(len2)}}`}`,
      },
      {
        text: tr('내적으로 각을 구합니다.', 'The dot product gives the angle.'),
        tex: `\\cos\\theta = \\hat v_1\\cdot\\hat v_2 ${eq(cos)},\\quad \\theta = \\arccos(${tex(cos)}) = ${texDeg(Math.round(theta * 1e4) / 1e4)}`,
      },
      {
        text: tr(
          '외적으로 축을 구하고 정규화합니다 (단위 벡터끼리의 외적은 길이가 sin θ).',
          'The cross product gives the axis; normalize it (the cross product of two unit vectors has length sin θ).',
        ),
        tex: `\\hat v_1\\times\\hat v_2 ${eqVec(r)},\\quad \\hat{\\mathbf r} ${eqVec(rhat)}`,
      },
      {
        text: tr('반각을 넣습니다.', 'Put in the half-angle.'),
        tex: `q = \\left(\\cos\\tfrac{\\theta}{2},\\ \\sin\\tfrac{\\theta}{2}\\,\\hat{\\mathbf r}\\right) ${eqQuat(q)}`,
      },
      {
        text: tr(
          '다른 방법 ("Special cases", 정정된 식): s = √(2(1 + v̂₁·v̂₂)), q = (s/2, (v̂₁ × v̂₂)/s). 슬라이드에 인쇄된 (2s, r/s) 는 오타입니다.',
          'Another way ("Special cases", corrected formula): s = √(2(1 + v̂₁·v̂₂)), q = (s/2, (v̂₁ × v̂₂)/s). The (2s, r/s) printed on the slide is a typo.',
        ),
        tex: `s ${eq(s)},\\quad q = \\left(\\tfrac{s}{2},\\ \\tfrac{\\hat v_1\\times\\hat v_2}{s}\\right) ${eqQuat(q)}`,
      },
      {
        text: tr('검산: q v̂₁ q⁻¹ 이 v̂₂ 와 같아야 합니다.', 'Check: q v̂₁ q⁻¹ must equal v̂₂.'),
        tex: `q\\,\\hat v_1\\,q^{-1} ${eqVec(check)}`,
      },
    ],
  };
}

let friendlyPairs: [Vec3, Vec3][][] | null = null;
/**
 * Pairs of small integer vectors, neither parallel nor antiparallel, at a "table" angle
 * (cos θ ∈ {0, ±1/2, ±√2/2, ±√3/2}), bucketed by that angle so every angle is equally likely.
 */
export function friendlyPairBuckets(): [Vec3, Vec3][][] {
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
