// Degenerate input: every function gives its documented result and finite input never gives NaN.
import { describe, expect, it } from 'vitest';
import {
  angle2d,
  axisAngle,
  complex,
  euler,
  mat2,
  mat3,
  mat4,
  quat,
  spline,
  vec,
  type Complex,
  type Quat,
  type Vec3,
} from '../../src/math';

const SCALARS = [0, -0, 1, -1, 1e-300, 5e-324, -5e-324, 1e-8, 1e300, -1e300, Math.PI, -Math.PI, 1e10];
const VECS: Vec3[] = [
  [0, 0, 0],
  [1, 0, 0],
  [0, 0, -1],
  [1e-300, 0, 0],
  [5e-324, 5e-324, 0],
  [1e300, 1e300, 1e300],
  [1.7976931348623143e308, 0, 7e300],
  [1, 1e-17, 0],
  [-1, 1e-17, 0],
  [3, -4, 12],
];
const QUATS: Quat[] = [
  { w: 0, x: 0, y: 0, z: 0 },
  { w: 1, x: 0, y: 0, z: 0 },
  { w: -1, x: 0, y: 0, z: 0 },
  { w: 0, x: 1, y: 0, z: 0 },
  { w: 5e-324, x: 0, y: 0, z: 0 },
  { w: 1e-200, x: 1e-200, y: 0, z: 0 },
  { w: 1e300, x: -1e300, y: 1e300, z: 1e300 },
  { w: 1.7976931348623143e308, x: 0, y: 7e300, z: 0 },
  { w: 1 - 1e-16, x: 1e-9, y: 0, z: 0 },
  { w: 0.5, x: 0.5, y: 0.5, z: 0.5 },
];
const COMPLEX: Complex[] = [
  { re: 0, im: 0 },
  { re: 1, im: 0 },
  { re: -1, im: 0 },
  { re: 5e-324, im: 0 },
  { re: 1e300, im: -1e300 },
  { re: 0.6, im: 0.8 },
];

/** Recursively checks that a result holds no NaN (null is allowed: documented "no inverse"). */
function noNaN(x: unknown, what: string): void {
  if (typeof x === 'number') {
    if (Number.isNaN(x)) throw new Error(`NaN from ${what}`);
  } else if (Array.isArray(x)) x.forEach((y) => noNaN(y, what));
  else if (x && typeof x === 'object') Object.values(x).forEach((y) => noNaN(y, what));
}

describe('no NaN for finite input', () => {
  it('quat', () => {
    let calls = 0;
    for (const a of QUATS) {
      for (const f of [
        quat.normalize,
        quat.inverse,
        quat.conjugate,
        quat.toMat3,
        quat.toMat4,
        quat.toAxisAngle,
        quat.exp,
        quat.negate,
      ] as const) {
        noNaN(f(a), `quat.${f.name}`);
        calls++;
      }
      for (const v of VECS.slice(0, 9)) {
        noNaN(quat.rotate(a, v), 'quat.rotate');
        calls++;
      }
      for (const t of [0, 0.5, 1, 2]) noNaN(quat.pow(a, t), 'quat.pow');
      if (quat.norm(a) > 0) noNaN(quat.log(a), 'quat.log');
      for (const b of QUATS)
        for (const t of [0, 0.3, 1]) {
          const ua = quat.normalize(a),
            ub = quat.normalize(b);
          noNaN(quat.slerp(ua, ub, t), 'quat.slerp');
          noNaN(quat.slerpNoFlip(ua, ub, t), 'quat.slerpNoFlip');
          noNaN(quat.nlerp(a, b, t), 'quat.nlerp');
          noNaN(quat.angleBetween(ua, ub), 'quat.angleBetween');
          noNaN(quat.squad(ua, ub, ua, ub, t), 'quat.squad');
          calls += 5;
        }
    }
    for (const a of VECS)
      for (const b of VECS) {
        noNaN(quat.fromUnitVectors(a, b), 'fromUnitVectors');
        noNaN(quat.fromUnitVectorsBasic(a, b), 'fromUnitVectorsBasic');
        noNaN(quat.fromUnitVectorsStable(a, b), 'fromUnitVectorsStable');
        noNaN(quat.fromUnitVectorsPrinted(a, b), 'fromUnitVectorsPrinted');
        calls += 4;
      }
    for (const v of VECS)
      for (const s of SCALARS) {
        noNaN(quat.fromAxisAngle(v, s), 'fromAxisAngle');
        calls++;
      }
    noNaN(quat.squadCurve([], 0.5), 'squadCurve');
    noNaN(quat.squadCurve([quat.identity(), quat.identity(), quat.negate(quat.identity())], 0.7), 'squadCurve');
    noNaN(quat.fromMat3([0, 0, 0, 0, 0, 0, 0, 0, 0]), 'fromMat3');
    noNaN(quat.fromMat3([1e300, 0, 0, 0, -1e300, 0, 0, 0, 1]), 'fromMat3');
    expect(calls).toBeGreaterThan(1000);
  });

  it('documented degenerate results', () => {
    expect(quat.fromAxisAngle([0, 0, 0], 2)).toEqual(quat.identity());
    expect(quat.normalize({ w: 0, x: 0, y: 0, z: 0 })).toEqual(quat.identity());
    expect(quat.fromUnitVectors([0, 0, 0], [0, 1, 0])).toEqual(quat.identity());
    expect(quat.fromUnitVectorsBasic([1, 0, 0], [-1, 0, 0])).toEqual(quat.identity()); // the slide formula's failure
    expect(vec.normalize([0, 0, 0])).toEqual([0, 0, 0]);
    expectFinite(vec.normalize([1.7976931348623143e308, 0, 7e300]));
    expect(vec.normalize([5e-324, 0, 0])).toEqual([1, 0, 0]);
    expect(vec.angleBetween([0, 0, 0], [1, 0, 0])).toBe(0);
    expect(vec.orthogonal([0, 0, 0])).toEqual([1, 0, 0]);
    expect(vec.dot(vec.orthogonal([1, 2, 3]), [1, 2, 3])).toBeCloseTo(0, 15);
    expect(mat4.invert(new Array(16).fill(0))).toBeNull();
    expect(mat3.invert(new Array(9).fill(0))).toBeNull();
    expect(mat2.inverse([0, 0, 0, 0])).toBeNull();
    expect(quat.slerpNoFlip(quat.identity(), quat.negate(quat.identity()), 0.5)).toEqual({ w: Math.cos(Math.PI / 2), x: 1, y: 0, z: 0 });
    // q₁ within a subnormal of −q₀: the orthogonal part does not square to 0, the path stays unit (it went through 0 before)
    for (const t of [0.25, 0.5, 0.75])
      expect(quat.norm(quat.slerpNoFlip(quat.identity(), { w: -1, x: 0, y: 0, z: 4.25e-322 }, t))).toBeCloseTo(1, 15);
    expect(complex.orthogonal(complex.create(1, 0), complex.create(1, 0))).toEqual({ re: -0, im: 1 });
    expect(spline.catmullRom([], 0.3)).toEqual([0, 0, 0]);
    expect(spline.bezierDerivative([[1, 1, 1]], 0.3)).toEqual([0, 0, 0]);
  });

  it('euler, mat3, axis-angle, 2D, spline', () => {
    for (const o of euler.ORDERS)
      for (const k of euler.KINDS) {
        for (const m of [
          [0, 0, 0, 0, 0, 0, 0, 0, 0],
          [1, 0, 0, 0, 1, 0, 0, 0, 1],
          [2, 0, 0, 0, 2, 0, 0, 0, 2],
          [1, 1, 1, 1, 1, 1, 1, 1, 1],
          [-1, 0, 0, 0, -1, 0, 0, 0, 1],
        ])
          noNaN(euler.fromMat3(m, o, k), 'euler.fromMat3');
        for (const q of QUATS) noNaN(euler.fromQuat(q, o, k), 'euler.fromQuat');
        for (const s of SCALARS) noNaN(euler.toMat3([s, s, -s], o, k), 'euler.toMat3');
      }
    for (const v of VECS)
      for (const s of SCALARS.slice(0, 8)) {
        noNaN(axisAngle.rotate([1, 2, 3], v, s), 'axisAngle.rotate');
        noNaN(axisAngle.decompose([1, 2, 3], v), 'axisAngle.decompose');
        noNaN(mat3.fromAxisAngle(v, s), 'mat3.fromAxisAngle');
        noNaN(vec.normalize(v), 'vec.normalize');
        noNaN(vec.angleBetween(v, [1, 1, 1]), 'vec.angleBetween');
      }
    for (const a of COMPLEX) {
      for (const f of [complex.normalize, complex.inverse, complex.conjugate] as const) noNaN(f(a), `complex.${f.name}`);
      for (const b of COMPLEX)
        for (const t of [0, 0.5, 1]) {
          noNaN(complex.slerp(complex.normalize(a), complex.normalize(b), t), 'complex.slerp');
          noNaN(complex.nlerp(a, b, t), 'complex.nlerp');
          noNaN(complex.orthogonal(a, b), 'complex.orthogonal');
        }
    }
    for (const s of SCALARS) {
      noNaN(angle2d.wrap(s), 'angle2d.wrap');
      noNaN(angle2d.lerpShortest(s, 1, 0.5), 'angle2d.lerpShortest');
      noNaN(mat2.slerp(mat2.rotation(s), mat2.rotation(1), 0.5), 'mat2.slerp');
    }
    for (const n of [0, 1, 2, 3, 4, 7]) {
      const p: Vec3[] = Array.from({ length: n }, (_, i) => [i, i * i, -i] as Vec3);
      for (const t of [-1, 0, 0.5, 1, 2]) {
        for (const f of [
          spline.linear,
          spline.linearDerivative,
          spline.bezier,
          spline.bezierDerivative,
          spline.bsplineUniform,
          spline.bsplineUniformDerivative,
          spline.catmullRom,
          spline.catmullRomDerivative,
        ])
          noNaN(f(p, t), `spline.${f.name}`);
      }
    }
  });
});

function expectFinite(v: readonly number[]): void {
  for (const x of v) expect(Number.isFinite(x)).toBe(true);
  expect(vec.length(v as Vec3)).toBeCloseTo(1, 15);
}
