// The scenes' descriptions for screen readers (SceneParts.describe, each scene's describe.ts): the
// numbers a description says are the logic's numbers (read back and compared with the math), edge
// states (0°, 180°, 360°, gimbal lock, a zero axis, t at either end) give defined text, and no
// description of any scene says NaN, writes math in plain text or breaks the deck's word rules.
import { describe, expect, it } from 'vitest';
import { euler, quat, toDegrees, toRadians, vec, type Quat, type Vec3 } from '../../src/math';
import { BLOCKLIST } from '../../src/build/lint-words';
import { lintProse } from '../../src/build/lint';
import { SCENES, resolveSceneParams, type SceneId } from '../../src/scenes/catalog';
import { axisName, big, rotationWords, turnWords } from '../../src/scenes/kit/words';
import { quaternionBoxModel } from '../../src/scenes/quaternion-box/logic';
import { describeBox } from '../../src/scenes/quaternion-box/describe';
import { gimbalModel, type GimbalState } from '../../src/scenes/euler-gimbal/logic';
import { describeGimbal } from '../../src/scenes/euler-gimbal/describe';
import { A_POS, A_Q, C_POS, C_Q, MODES, slerpMoversModel } from '../../src/scenes/slerp-movers/logic';
import { describeSlerpMovers } from '../../src/scenes/slerp-movers/describe';
import { keyQuats, quatAt } from '../../src/scenes/sphere-paths/logic';
import { describeSpherePaths } from '../../src/scenes/sphere-paths/describe';
import { axisAngleModel } from '../../src/scenes/axis-angle/logic';
import { describeAxisAngle } from '../../src/scenes/axis-angle/describe';
import { twoVectorsModel, FORMULAS } from '../../src/scenes/two-vectors/logic';
import { describeTwoVectors } from '../../src/scenes/two-vectors/describe';
import { angle2dModel } from '../../src/scenes/angle-2d/logic';
import { describeConcat, describeLerp as describeAngleLerp } from '../../src/scenes/angle-2d/describe';
import { rotation2dModel } from '../../src/scenes/rotation-2d/logic';
import { describeRotation2D } from '../../src/scenes/rotation-2d/describe';
import { circleModel } from '../../src/scenes/circle-lerp-slerp/logic';
import { describeLerp as describeCircleLerp, describeParts, describeSteps } from '../../src/scenes/circle-lerp-slerp/describe';
import { complexModel } from '../../src/scenes/complex-plane/logic';
import { describeConjugate, describeHalfAngle, describeMultiply, describeSlerp } from '../../src/scenes/complex-plane/describe';
import { homogeneousModel } from '../../src/scenes/homogeneous/logic';
import { describeHomogeneous } from '../../src/scenes/homogeneous/describe';
import { composeModel } from '../../src/scenes/quaternion-compose/logic';
import { describeCompose } from '../../src/scenes/quaternion-compose/describe';
import { rotateAboutPointModel } from '../../src/scenes/rotate-about-point/logic';
import { describeRotateAboutPoint } from '../../src/scenes/rotate-about-point/describe';
import { pose, KEY_QUATS } from '../../src/scenes/spline-paths/logic';
import { describeSpline } from '../../src/scenes/spline-paths/describe';
import {
  circleWarmup,
  currentQuat,
  pathKeys,
  nlerpAt,
  ribbonFrames,
  ribbonTwist,
  slerpAt,
  sphereWarmup,
  turnAngle,
} from '../../src/scenes/hypersphere/logic';
import {
  describeBelt,
  describeCircle,
  describeMultiply as describeHyperMultiply,
  describePaths,
  describeS3,
  describeSphere,
} from '../../src/scenes/hypersphere/describe';
import { converterModel } from '../../src/scenes/rotation-converter/logic';
import { describeConverter } from '../../src/scenes/rotation-converter/describe';

/** The numbers a description says, in order ("−0.5" → −0.5; "2.2×10⁻¹⁶" is 2.2 then 10: not used where compared). */
const numbers = (text: string): number[] => (text.match(/[−-]?\d+(?:\.\d+)?/g) ?? []).map((s) => Number(s.replace('−', '-')));

/** The tuple right after `before` in `text`: ("q = ") "q = (0.707, 0, 0, 0.707)" → [0.707, 0, 0, 0.707]. */
function tupleAfter(text: string, before: string): number[] {
  const i = text.indexOf(`${before}(`);
  expect(i, `"${before}(" in: ${text}`).toBeGreaterThanOrEqual(0);
  return numbers(text.slice(i + before.length, text.indexOf(')', i + before.length)));
}

/** The degrees before "° 회전" of a rotation said as "… 축으로 θ° 회전" (the last one in `text`). */
function turnDegrees(text: string): number {
  const m = [...text.matchAll(/축으로 ([−-]?\d+(?:\.\d+)?)° 회전/g)].pop();
  expect(m, `a turn in: ${text}`).toBeDefined();
  return Number(m![1].replace('−', '-'));
}

/** The axis of the (last) rotation said as "… 축으로 θ° 회전": "y축" is (0, 1, 0), "(0.6, 0, 0.8) 축" its components. */
function turnAxis(text: string): number[] {
  const m = [...text.matchAll(/(?:\(([^()]*)\) |(−?)([xyz]))축으로 [−\d.]+° 회전/g)].pop();
  expect(m, `a turn in: ${text}`).toBeDefined();
  if (m![1] !== undefined) return numbers(m![1]);
  const v = [0, 0, 0];
  v['xyz'.indexOf(m![3])] = m![2] ? -1 : 1;
  return v;
}

/** Each entry of `got` (as written with `digits` decimals) is `want`'s. */
function closeTo(got: readonly number[], want: readonly number[], digits: number): void {
  expect(got.length).toBe(want.length);
  got.forEach((x, i) => expect(Math.abs(x - want[i])).toBeLessThanOrEqual(0.5 * 10 ** -digits + 1e-12));
}

const q4 = (q: Quat) => [q.w, q.x, q.y, q.z];

/** What no description may say: no number lost, nothing undefined, no math in plain text (readouts.test's rule), the deck's word rules kept. */
function wellFormed(text: string, where: string): void {
  expect(text.length, where).toBeGreaterThan(10);
  expect(text, where).not.toMatch(/NaN|undefined|Infinity|null|\[object|—/);
  expect(text, where).not.toMatch(/√|\u0305|\^|_|\$|\\/);
  expect(lintProse({ file: where, text }, BLOCKLIST), where).toEqual([]);
}

describe('kit/words', () => {
  it('names the world axes, and any other axis by its components', () => {
    expect(axisName([0, 1, 0], 3)).toBe('y축');
    expect(axisName([0, 0, -1], 3)).toBe('−z축');
    expect(axisName([1e-5, 1, 0], 3)).toBe('y축'); // as written: 0.00001 is 0 at three decimals
    expect(axisName([Math.SQRT1_2, 0, -Math.SQRT1_2], 3)).toBe('(0.707, 0, −0.707) 축');
    expect(axisName([0, 0, 0], 3)).toBe('축 없음');
  });

  it('a rotation in words: axis and angle, q and −q alike, no rotation said so', () => {
    expect(turnWords([1, 0, 0], 180, 3)).toBe('x축으로 180° 회전');
    expect(turnWords([1, 0, 0], 0, 3)).toBe('회전 없음');
    expect(turnWords([0, 0, 0], 90, 3)).toBe('회전 없음');
    const q = quat.fromAxisAngle([0, 1, 0], toRadians(90));
    expect(rotationWords(q, 3)).toBe('y축으로 90° 회전');
    expect(rotationWords(quat.negate(q), 3)).toBe('y축으로 90° 회전');
    expect(rotationWords(quat.identity(), 3)).toBe('회전 없음');
    expect(rotationWords(quat.create(-1, 0, 0, 0), 3)).toBe('회전 없음');
    // 270° about y is 90° about −y: the short way.
    expect(rotationWords(quat.fromAxisAngle([0, 1, 0], toRadians(270)), 3)).toBe('−y축으로 90° 회전');
  });

  it('huge numbers as powers of ten, never Infinity', () => {
    expect(big(123456, 3)).toBe('1.23×10⁵');
    expect(big(-2e9, 3)).toBe('−2.00×10⁹');
    expect(big(0.5, 3)).toBe('0.5');
  });
});

describe('quaternion-box: the description says the box’s rotation and q', () => {
  const cases: { angle: number; axis: Vec3; negate?: boolean }[] = [
    { angle: 90, axis: [0, 1, 0] },
    { angle: 90, axis: [0, 0, 1] },
    { angle: -90, axis: [0, 0, 1] },
    { angle: 60, axis: [1, 0, -1] },
    { angle: 180, axis: [1, 0, 0] },
    { angle: 360, axis: [0, 0, 1] },
    { angle: 120, axis: [0, 0, 1], negate: true },
    { angle: -250, axis: [0.3, -0.2, 0.9], negate: true },
  ];
  for (const c of cases) {
    it(`${c.angle}° about (${c.axis.join(', ')})${c.negate ? ', −q' : ''}`, () => {
      const s = { angle: c.angle, axis: c.axis, negate: c.negate ?? false };
      const m = quaternionBoxModel(s);
      const text = describeBox(m, s);
      wellFormed(text, 'quaternion-box');
      const q = quat.fromAxisAngle(c.axis, toRadians(c.angle));
      closeTo(tupleAfter(text, c.negate ? '−q = ' : 'q = '), q4(c.negate ? quat.negate(q) : q), 3);
      expect(turnDegrees(text)).toBe(c.angle);
      closeTo(tupleAfter(text, c.negate ? '(−q) p (−q)⁻¹ = ' : 'q p q⁻¹ = '), quat.rotate(q, m.p), 3);
    });
  }

  it('the brief’s example: "상자는 y축으로 90° 회전, q = (0.707, 0, 0.707, 0)"', () => {
    const s = { angle: 90, axis: [0, 1, 0] as Vec3, negate: false };
    expect(describeBox(quaternionBoxModel(s), s)).toMatch(/^상자는 y축으로 90° 회전, q = \(0\.707, 0, 0\.707, 0\)\./);
  });

  it('0° and a zero axis: no rotation, q = (1, 0, 0, 0)', () => {
    for (const s of [
      { angle: 0, axis: [0, 1, 0] as Vec3, negate: false },
      { angle: 90, axis: [0, 0, 0] as Vec3, negate: false },
      { angle: 90, axis: [0, 0, 0] as Vec3, negate: true },
    ]) {
      const text = describeBox(quaternionBoxModel(s), s);
      wellFormed(text, 'quaternion-box edge');
      expect(text).toContain('회전하지 않음');
      closeTo(tupleAfter(text, s.negate ? '−q = ' : 'q = '), s.negate ? [-1, 0, 0, 0] : [1, 0, 0, 0], 3);
    }
  });
});

describe('euler-gimbal: the description says the angles, the rotation and the lock', () => {
  const state = (
    order: GimbalState['order'],
    angles: Vec3,
    kind: GimbalState['kind'] = 'euler',
    demo: GimbalState['demo'] = 'none',
  ): GimbalState => ({
    order,
    kind,
    angles,
    demo,
  });

  it('the angles are the sliders’ and the rotation is R’s (axis and angle read back)', () => {
    for (const s of [state('XYZ', [30, 45, 60]), state('ZYX', [45, 30, 20]), state('ZXZ', [-120, 75, 10], 'fixed')]) {
      const m = gimbalModel(s);
      const text = describeGimbal(s, m);
      wellFormed(text, 'euler-gimbal');
      expect(numbers(text.slice(text.indexOf('a₀ ='))).slice(0, 3)).toEqual([...s.angles]);
      const q = quat.fromMat3(m.R);
      const c = q.w < 0 ? quat.negate(q) : q;
      expect(turnDegrees(text)).toBeCloseTo(toDegrees(quat.toAxisAngle(c).angle), 2);
      closeTo(turnAxis(text), [...quat.toAxisAngle(c).axis], 3);
      expect(text).toContain('gimbal lock 아님');
    }
  });

  it('at gimbal lock: which rings’ axes coincide and which combination is left, for Tait-Bryan and proper orders', () => {
    const tb = state('XYZ', [30, 90, 20]);
    const text = describeGimbal(tb, gimbalModel(tb));
    wellFormed(text, 'euler-gimbal lock');
    expect(text).toContain('gimbal lock: 바깥 링(x)과 안쪽 링(z)의 축이 겹쳐 자유도 하나를 잃음 (a₀ + a₂ 만 의미).');
    const zyx = state('ZYX', [30, 90, 20]);
    expect(describeGimbal(zyx, gimbalModel(zyx))).toContain('바깥 링(z)과 안쪽 링(x)의 축이 겹쳐 자유도 하나를 잃음 (a₀ − a₂ 만 의미)');
    const proper = state('ZXZ', [40, 0, 25]);
    expect(describeGimbal(proper, gimbalModel(proper))).toContain('바깥 링(z)과 안쪽 링(z)의 축이 겹쳐');
    // All three at 90°: R is a rotation by 90° about y (the equivalence slide's pose).
    const eq = state('ZYX', [90, 90, 90], 'euler', 'equivalence');
    const eqText = describeGimbal(eq, gimbalModel(eq));
    expect(eqText).toContain('비행기는 y축으로 90° 회전');
    expect(eqText).toContain('ghost ZYX Euler (0°, 90°, 0°): 같은 orientation.');
  });

  it('near the lock: the angle between the outer and inner axes, as the model has it', () => {
    const s = state('XYZ', [10, 85, 10]);
    const m = gimbalModel(s);
    const text = describeGimbal(s, m);
    expect(m.lock).toBe('near');
    const at = text.indexOf('축이 ');
    expect(numbers(text.slice(at))[0]).toBeCloseTo(m.outerInnerAngle, 2);
    expect(m.outerInnerAngle).toBeCloseTo(5, 9);
  });

  it('the ghost demo: the converted angles and "같은 orientation"', () => {
    const s = state('XYZ', [30, 45, 60], 'euler', 'ghost');
    const text = describeGimbal(s, gimbalModel(s));
    expect(text).toContain('ghost ZYX Fixed (60°, 45°, 30°): 같은 orientation.');
  });
});

describe('slerp-movers: B at v = 0 is A, at v = 1 is C (position and quaternion)', () => {
  for (const mode of MODES)
    for (const t of [0, 0.5, 1]) {
      it(`${mode}, v = ${t}`, () => {
        const s = { t, mode, flip: true, negate: false };
        const m = slerpMoversModel(s);
        const text = describeSlerpMovers(s, m);
        wellFormed(text, `slerp-movers ${mode}`);
        closeTo(tupleAfter(text, '위치 '), vec.lerp(A_POS, C_POS, t), 3);
        if (mode === 'matrix-lerp') {
          expect(text).toContain(t === 0.5 ? '회전 행렬이 아님' : '회전 행렬 (박스 모양 그대로)');
          return;
        }
        const qB = tupleAfter(text, '사원수 ');
        closeTo(qB, q4(m.bQuat!), 3);
        if (t !== 0.5) {
          const want = t === 0 ? A_Q : C_Q;
          expect(quat.approxEqualRotation(quat.create(qB[0], qB[1], qB[2], qB[3]), want, 2e-3)).toBe(true);
        }
        if (mode === 'slerp' || mode === 'nlerp') {
          const travelled = numbers(text.slice(text.indexOf('A에서')))[0];
          expect(travelled).toBeCloseTo(t === 0 ? 0 : t === 1 ? m.pathDeg : m.travelledDeg, 1);
        }
      });
    }

  it('the long way: −C without the flip says so', () => {
    const s = { t: 0.5, mode: 'slerp' as const, flip: false, negate: true };
    const text = describeSlerpMovers(s, slerpMoversModel(s));
    expect(text).toMatch(/전체 277\.2°, 먼 길/);
  });
});

describe('sphere-paths: at t = 0 and 1 the body is the first and the last key', () => {
  const base = resolveSceneParams('sphere-paths', {}) as unknown as Parameters<typeof describeSpherePaths>[0];
  for (const keys of [2, 3, 4])
    for (const t of [0, 1]) {
      it(`${keys} keys, t = ${t}`, () => {
        const s = { ...base, keys, t };
        const ks = keyQuats(s);
        const text = describeSpherePaths(s, ks);
        wellFormed(text, 'sphere-paths');
        const key = ks[t === 0 ? 0 : ks.length - 1];
        const c = key.w < 0 ? quat.negate(key) : key;
        const { axis, angle } = quat.toAxisAngle(c);
        if (toDegrees(angle) < 0.005) expect(text).toContain('물체는 회전 없음');
        else {
          expect(turnDegrees(text)).toBeCloseTo(toDegrees(angle), 2);
          closeTo(turnAxis(text), [...axis], 1);
        }
        // At a key every method is the key itself: 0° from slerp (the matrix lerp is a rotation there).
        for (const d of numbers(text.slice(text.indexOf('slerp 와의 차이')))) expect(d).toBe(0);
        expect(quat.approxEqualRotation(quatAt('slerp', ks, s.order, s.long, t)!, key, 1e-9)).toBe(true);
      });
    }
});

describe('axis-angle and two-vectors: zero axes, 180° and parallel vectors give defined text', () => {
  it('axis-angle: p′ is Rodrigues’ result; a zero axis and p on the axis say nothing turns', () => {
    for (const s of [
      { theta: 60, axis: [0, 1, 0] as Vec3, p: [1, 1, 0] as Vec3 },
      { theta: 180, axis: [1, 1, 1] as Vec3, p: [1, -0.5, 0.25] as Vec3 },
      { theta: -360, axis: [0, 0, 2] as Vec3, p: [1, 0, 0] as Vec3 },
      { theta: 90, axis: [0, 0, 0] as Vec3, p: [1, 1, 0] as Vec3 },
      { theta: 90, axis: [0, 1, 0] as Vec3, p: [0, 2, 0] as Vec3 },
      { theta: 90, axis: [0, 1, 0] as Vec3, p: [0, 0, 0] as Vec3 },
    ]) {
      const m = axisAngleModel(s);
      const text = describeAxisAngle(m, s.theta);
      wellFormed(text, 'axis-angle');
      closeTo(tupleAfter(text, m.zeroAxis ? 'p′ = p = ' : 'p′ = '), m.pRot, 2);
    }
    expect(describeAxisAngle(axisAngleModel({ theta: 90, axis: [0, 0, 0], p: [1, 1, 0] }), 90)).toContain('회전 없음');
    expect(describeAxisAngle(axisAngleModel({ theta: 90, axis: [0, 1, 0], p: [0, 2, 0] }), 90)).toContain('축과 평행');
  });

  it('two-vectors: q is the formula’s, for parallel, opposite and zero vectors too', () => {
    for (const formula of FORMULAS)
      for (const [v1, v2] of [
        [
          [1, 0, 0],
          [0, 1, 0],
        ],
        [
          [1, 0, 0],
          [1, 0, 0],
        ],
        [
          [1, 0, 0],
          [-1, 0, 0],
        ],
        [
          [1, 0, 0],
          [-1, 0.0001, 0],
        ],
        [
          [0, 0, 0],
          [0, 1, 0],
        ],
      ] as [Vec3, Vec3][]) {
        const m = twoVectorsModel({ v1, v2, formula });
        const text = describeTwoVectors(m, formula);
        wellFormed(text, `two-vectors ${formula}`);
        closeTo(tupleAfter(text, 'q = '), q4(m.q), 4);
      }
  });
});

/** Every scene's description over a few states each, its edges included: well formed everywhere. */
describe('every scene’s description is defined text', () => {
  const d = (id: SceneId, over: Record<string, unknown> = {}) => ({ ...resolveSceneParams(id, {}), ...over }) as never;
  const texts: [string, string][] = [];
  const add = (where: string, text: string) => texts.push([where, text]);

  for (const theta of [0, 30, -720, 720])
    for (const phi of [0, 390, -45]) {
      const s = { theta, phi, t: 0.5, mode: 'lerp' as const, shortest: true };
      add(`angle-2d ${theta} ${phi}`, describeConcat(s, angle2dModel(s)));
      add(`angle-2d lerp ${theta} ${phi}`, describeAngleLerp(s, angle2dModel(s)));
    }
  for (const s of [
    { theta: 30, x: 1, y: 0.5 },
    { theta: -360, x: 0, y: 0 },
  ])
    add('rotation-2d', describeRotation2D(s, rotation2dModel(s)));
  for (const [a0, a1] of [
    [-45, 90],
    [0, 180],
    [30, 30],
  ])
    for (const t of [0, 0.5, 1]) {
      const s = { a0, a1, t, n: 4, mode: 'lerp' as const, printed: true };
      const m = circleModel(s);
      add(
        `circle ${a0} ${a1} ${t}`,
        describeCircleLerp(s, m) + describeParts(s, m, true) + describeParts(s, m, false) + describeSteps(s, m),
      );
    }
  for (const [theta, phi, r] of [
    [30, 60, 1],
    [0, 180, 0.5],
    [45, 45, 2],
  ]) {
    const s = { theta, phi, r, t: 0.5, view: 'slerp' as const };
    const m = complexModel(s);
    add(`complex ${theta} ${phi}`, describeMultiply(s, m) + describeConjugate(s, m) + describeSlerp(s, m) + describeHalfAngle(s, m));
  }
  for (const s of [
    { angle: 45, translate: [2, 0, 1] as Vec3 },
    { angle: 0, translate: [0, 0, 0] as Vec3 },
  ])
    add('homogeneous', describeHomogeneous(s, homogeneousModel(s)));
  for (const p of [0, 0.5, 1, 1.5, 2]) add(`compose ${p}`, describeCompose(composeModel(p)));
  for (const a of [-180, -45, 0])
    for (const mode of ['composed', 'at-once', 'both'] as const)
      add(`rotate-about-point ${a} ${mode}`, describeRotateAboutPoint(rotateAboutPointModel(a), mode));
  for (const curve of ['linear', 'hermite', 'bezier', 'bspline', 'catmull-rom'] as const)
    for (const t of [0, 0.25, 1]) {
      const s = d('spline-paths', { curve, t }) as { points: Vec3[]; tangents: Vec3[] };
      add(`spline ${curve} ${t}`, describeSpline(curve, 'squad', pose(curve, 'squad', s.points, s.tangents, t, KEY_QUATS)));
    }
  for (const theta of [0, 90, 360, -720]) {
    const axis: Vec3 = [0, 0, 1];
    const c = circleWarmup(theta);
    const sp = sphereWarmup(theta, axis);
    add(`hypersphere ${theta}`, describeCircle(theta, c.z, c.t) + describeSphere(theta, sp.p, sp.plane));
    for (const q of ['', '0, 0, 0, 0', '2, 0, 0, 0', 'nonsense', '-1, 0, 0, 0'])
      add(`hypersphere s3 ${theta} "${q}"`, describeS3(currentQuat({ theta, axis, q }), true));
    add(`hypersphere multiply ${theta}`, describeHyperMultiply(quat.fromAxisAngle(axis, toRadians(theta)), axis, theta, 'both'));
    for (const u of [0, 0.5, 1]) {
      const frames = ribbonFrames(theta, [1, 0, 0], u, 96);
      add(`hypersphere belt ${theta} ${u}`, describeBelt(theta, frames[96], ribbonTwist(frames), u));
    }
  }
  for (const long of [false, true]) {
    const s = { k0: [0, 0, 0] as Vec3, k1: [0, 90, 90] as Vec3, t: 0.5, long };
    const [a, b] = pathKeys(s);
    add(`hypersphere paths ${long}`, describePaths(a, b, slerpAt(a, b, s.t), nlerpAt(a, b, s.t), s.t, turnAngle(a, b), long));
  }
  for (const [form, value] of [
    ['quat-wxyz', '1, 0, 0, 0'],
    ['quat-wxyz', '√2/2, 0, 0, √2/2'],
    ['euler', '10, 90, 20'],
    ['mat3', '1, 2, 3'],
    ['axis-angle', '0, 0, 0, 90'],
  ])
    for (const focus of ['all', 'euler']) {
      const s = d('rotation-converter', { form, value, focus }) as Parameters<typeof describeConverter>[0];
      add(`converter ${form} ${value} ${focus}`, describeConverter(s, converterModel(s)));
    }
  for (const demo of ['none', 'lock', 'equivalence', 'ghost'] as const)
    for (const order of euler.ORDERS)
      for (const kind of ['euler', 'fixed'] as const) {
        const s = { order, kind, angles: [0, euler.isProper(order) ? 0 : 90, 0] as Vec3, demo };
        add(`euler-gimbal ${order} ${kind} ${demo}`, describeGimbal(s, gimbalModel(s)));
      }

  it(`${texts.length} descriptions: no NaN, no plain-text math, the word rules kept`, () => {
    for (const [where, text] of texts) wellFormed(text, where);
  });

  it('covers every scene of the catalog', () => {
    const seen = new Set(texts.map(([w]) => w.split(' ')[0]));
    const named: Record<string, SceneId> = {
      circle: 'circle-lerp-slerp',
      complex: 'complex-plane',
      compose: 'quaternion-compose',
      spline: 'spline-paths',
      converter: 'rotation-converter',
    };
    const covered = new Set<string>([...seen].map((w) => named[w] ?? w));
    for (const id of ['quaternion-box', 'slerp-movers', 'sphere-paths', 'axis-angle', 'two-vectors']) covered.add(id); // tested above
    expect([...covered].sort()).toEqual(Object.keys(SCENES).sort());
  });
});
