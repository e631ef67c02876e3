// The scenes' words in English (`?lang=en`): the catalog's labels and the descriptions of
// angle-2d, circle-lerp-slerp, complex-plane, homogeneous, axis-angle, euler-gimbal and
// hypersphere. The language is set before the scene modules load (their constant texts are
// chosen once, at import, as in the page); each English description says the same numbers as
// its Korean one and no Korean.
import { afterAll, describe, expect, it } from 'vitest';
import { setLangForTests } from '../../src/i18n/lang';
import { quat, toRadians, type Vec3 } from '../../src/math';

setLangForTests('en');
afterAll(() => setLangForTests(null));

const { SCENES } = await import('../../src/scenes/catalog');
const { axisName, rotationWords, turnWords } = await import('../../src/scenes/kit/words');
const { angle2dModel } = await import('../../src/scenes/angle-2d/logic');
const angle2d = await import('../../src/scenes/angle-2d/describe');
const { circleModel } = await import('../../src/scenes/circle-lerp-slerp/logic');
const circle = await import('../../src/scenes/circle-lerp-slerp/describe');
const { complexModel } = await import('../../src/scenes/complex-plane/logic');
const complex = await import('../../src/scenes/complex-plane/describe');
const { homogeneousModel } = await import('../../src/scenes/homogeneous/logic');
const { describeHomogeneous } = await import('../../src/scenes/homogeneous/describe');
const { axisAngleModel } = await import('../../src/scenes/axis-angle/logic');
const { describeAxisAngle } = await import('../../src/scenes/axis-angle/describe');
const { gimbalModel } = await import('../../src/scenes/euler-gimbal/logic');
const { describeGimbal } = await import('../../src/scenes/euler-gimbal/describe');
const hyperLogic = await import('../../src/scenes/hypersphere/logic');
const hyper = await import('../../src/scenes/hypersphere/describe');

const HANGUL = /[\u3131-\u318e\uac00-\ud7a3]/;
/** The numbers a text says, sorted (the same in both languages, whatever the word order). */
const numbers = (t: string) => (t.match(/−?\d+(\.\d+)?/g) ?? []).sort();

/** `f()` in Korean and in English. */
function both(f: () => string): { ko: string; en: string } {
  setLangForTests('ko');
  const ko = f();
  setLangForTests('en');
  return { ko, en: f() };
}

describe('kit/words in English', () => {
  it('names axes and rotations as an English sentence reads them', () => {
    expect(axisName([0, 1, 0], 2)).toBe('the y axis');
    expect(axisName([0, 0, -1], 2)).toBe('the −z axis');
    expect(axisName([0, 0, 0], 2)).toBe('no axis');
    expect(axisName([1, 1, 0], 2)).toBe('the axis (1, 1, 0)');
    expect(turnWords([0, 1, 0], 90, 2)).toBe('90° about the y axis');
    expect(turnWords([0, 1, 0], 0, 2)).toBe('no rotation');
    expect(turnWords([0, 0, 0], 45, 2)).toBe('no rotation');
    expect(rotationWords(quat.negate(quat.fromAxisAngle([0, 0, 1], toRadians(120))), 3)).toBe('120° about the z axis');
  });

  it('are Korean again when the language is', () => {
    setLangForTests('ko');
    expect(turnWords([0, 1, 0], 90, 2)).toBe('y축으로 90° 회전');
    setLangForTests('en');
  });
});

describe('the scene catalog in English', () => {
  it('has an English title and English labels for every parameter and choice', () => {
    for (const [id, info] of Object.entries(SCENES)) {
      const texts = [info.title];
      for (const spec of Object.values(info.params) as { label?: { en: string }; labels?: unknown }[]) {
        if (spec.label) texts.push(spec.label as never);
        if (Array.isArray(spec.labels)) texts.push(...spec.labels);
        else if (spec.labels) texts.push(...Object.values(spec.labels as Record<string, never>));
      }
      for (const t of texts) {
        expect(t.en.length, id).toBeGreaterThan(0);
        expect(t.en, `${id}: ${t.ko}`).not.toMatch(HANGUL);
      }
    }
  });

  it('uses the control names the English slide notes quote', () => {
    const en = (id: keyof typeof SCENES, key: string) => (SCENES[id].params as Record<string, { label: { en: string } }>)[key].label.en;
    expect(en('hypersphere', 'both')).toBe('Show q and −q together');
    expect(en('hypersphere', 'untwist')).toMatch(/^Untwist/);
    expect(en('hypersphere', 'long')).toMatch(/^Long way/);
    expect(en('hypersphere', 'side')).toMatch(/^Multiply on/);
    expect(SCENES.hypersphere.params.view.labels.circle.en).toBe('Warm-up 1: circle → line');
    expect(SCENES['rotate-about-point'].params.mode.labels.both.en).toBe('Both overlaid');
    expect(en('spline-paths', 'curve')).toBe('Position curve');
    expect(en('euler-gimbal', 'kind')).toBe('Kind');
  });
});

describe('my scenes’ descriptions in English', () => {
  const cases: [string, () => string][] = [];
  for (const theta of [0, 30, -720])
    for (const phi of [0, 390, -45]) {
      const s = { theta, phi, t: 0.5, mode: 'lerp' as const, shortest: true };
      cases.push([`angle-2d ${theta} ${phi}`, () => angle2d.describeConcat(s, angle2dModel(s)) + angle2d.describeLerp(s, angle2dModel(s))]);
    }
  for (const [a0, a1] of [
    [-45, 90],
    [0, 180],
    [30, 30],
  ]) {
    const s = { a0, a1, t: 0.5, n: 4, mode: 'lerp' as const, printed: true };
    const m = circleModel(s);
    cases.push([
      `circle ${a0} ${a1}`,
      () => circle.describeLerp(s, m) + circle.describeParts(s, m, true) + circle.describeParts(s, m, false) + circle.describeSteps(s, m),
    ]);
  }
  for (const [theta, phi, r] of [
    [30, 60, 1],
    [0, 180, 0.5],
  ]) {
    const s = { theta, phi, r, t: 0.5, view: 'slerp' as const };
    const m = complexModel(s);
    cases.push([
      `complex ${theta} ${phi}`,
      () =>
        complex.describeMultiply(s, m) + complex.describeConjugate(s, m) + complex.describeSlerp(s, m) + complex.describeHalfAngle(s, m),
    ]);
  }
  for (const s of [
    { angle: 45, translate: [2, 0, 1] as Vec3 },
    { angle: 0, translate: [0, 0, 0] as Vec3 },
  ])
    cases.push([`homogeneous ${s.angle}`, () => describeHomogeneous(s, homogeneousModel(s))]);
  for (const s of [
    { theta: 90, axis: [0, 1, 0] as Vec3, p: [1, 1, 0] as Vec3 },
    { theta: 90, axis: [0, 0, 0] as Vec3, p: [1, 1, 0] as Vec3 },
    { theta: 90, axis: [0, 1, 0] as Vec3, p: [0, 2, 0] as Vec3 },
  ])
    cases.push([`axis-angle ${s.axis}`, () => describeAxisAngle(axisAngleModel(s), s.theta)]);
  for (const [order, angles] of [
    ['XYZ', [30, 45, 60]],
    ['ZYX', [10, 90, 20]],
    ['ZXZ', [0, 0, 0]],
  ] as const) {
    const s = { order, kind: 'euler' as const, angles: [...angles] as Vec3, demo: 'ghost' as const };
    cases.push([`euler-gimbal ${order}`, () => describeGimbal(s, gimbalModel(s))]);
  }
  for (const theta of [0, 90, 360]) {
    const axis: Vec3 = [0, 0, 1];
    const c = hyperLogic.circleWarmup(theta);
    const sp = hyperLogic.sphereWarmup(theta, axis);
    cases.push([
      `hypersphere warm-ups ${theta}`,
      () => hyper.describeCircle(theta, c.z, c.t) + hyper.describeSphere(theta, sp.p, sp.plane),
    ]);
    cases.push([`hypersphere s3 ${theta}`, () => hyper.describeS3(hyperLogic.currentQuat({ theta, axis, q: '' }), true)]);
    cases.push([
      `hypersphere multiply ${theta}`,
      () => hyper.describeMultiply(quat.fromAxisAngle(axis, toRadians(theta)), axis, theta, 'both'),
    ]);
  }

  it.each(cases)('%s: English, and the same numbers as the Korean', (_, f) => {
    const { ko, en } = both(f);
    expect(en).not.toMatch(HANGUL);
    expect(en).not.toMatch(/NaN|[=:(] ?undefined/);
    expect(numbers(en)).toEqual(numbers(ko));
  });

  it('say what happens in words a student reads', () => {
    const s = { angle: 45, translate: [2, 0, 1] as Vec3 };
    expect(describeHomogeneous(s, homogeneousModel(s))).toMatch(
      /^M is a rotation of 45° about the y axis, then a translation by d = \(2, 0, 1\)\./,
    );
    const a = { theta: 90, axis: [0, 0, 0] as Vec3, p: [1, 1, 0] as Vec3 };
    expect(describeAxisAngle(axisAngleModel(a), 90)).toBe('The axis has length 0, so no rotation: p′ = p = (1, 1, 0).');
  });
});
