// Property tests (fast-check): invariants that must hold for every input, not just the examples.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  angle2d,
  axisAngle,
  complex,
  euler,
  mat2,
  mat3,
  mat4,
  quat,
  vec,
  type EulerKind,
  type EulerOrder,
  type Quat,
  type Vec3,
} from '../../src/math';
import { expectClose, expectQuatClose, expectSameRotation } from './helpers';

const RUNS = { numRuns: 500, seed: 42 };
const num = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
const vec3 = (s = 10) => fc.tuple(num(-s, s), num(-s, s), num(-s, s)).map((v) => v as Vec3);
const nonZeroVec3 = vec3().filter((v) => vec.length(v) > 1e-6);
const unitVec3 = nonZeroVec3.map(vec.normalize);
const rawQuat = fc.tuple(num(-1, 1), num(-1, 1), num(-1, 1), num(-1, 1)).map(([w, x, y, z]) => quat.create(w, x, y, z));
const unitQuat = rawQuat.filter((q) => quat.norm(q) > 1e-3).map(quat.normalize);
const order = fc.constantFrom(...euler.ORDERS);
const kind = fc.constantFrom<EulerKind>('euler', 'fixed');
const angle = num(-Math.PI, Math.PI);

const orthoErr = (m: readonly number[]) => mat3.orthonormalityError(m);

describe('quaternion properties', () => {
  it('normalize gives unit norm for any non-zero finite quaternion (also tiny and huge ones)', () => {
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ noNaN: true, noDefaultInfinity: true }),
          fc.double({ noNaN: true, noDefaultInfinity: true }),
          fc.double({ noNaN: true, noDefaultInfinity: true }),
          fc.double({ noNaN: true, noDefaultInfinity: true }),
        ),
        ([w, x, y, z]) => {
          const n = quat.normalize(quat.create(w, x, y, z));
          if (w === 0 && x === 0 && y === 0 && z === 0) expect(n).toEqual(quat.identity());
          else expect(Math.abs(quat.norm(n) - 1)).toBeLessThan(4e-16);
        },
      ),
      RUNS,
    );
  });

  it('unit norm is preserved by mul, slerp, nlerp, pow, inverse; rotate preserves length', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, num(0, 1), vec3(), (a, b, t, p) => {
        for (const q of [
          quat.mul(a, b),
          quat.slerp(a, b, t),
          quat.nlerp(a, b, t),
          quat.pow(a, t),
          quat.inverse(a),
          quat.slerpNoFlip(a, b, t),
        ])
          expect(Math.abs(quat.norm(q) - 1)).toBeLessThan(1e-14);
        expect(vec.length(quat.rotate(a, p))).toBeCloseTo(vec.length(p), 12);
      }),
      RUNS,
    );
  });

  it('q and −q give one matrix (exactly)', () => {
    fc.assert(
      fc.property(rawQuat, (q) => {
        expect(quat.toMat3(quat.negate(q))).toEqual(quat.toMat3(q));
      }),
      RUNS,
    );
  });

  it('R = toMat3(q): RᵀR = I and det R = 1, for unit and non-unit q', () => {
    fc.assert(
      fc.property(rawQuat, (q) => {
        const m = quat.toMat3(q);
        expect(orthoErr(m)).toBeLessThan(1e-14);
        expect(mat3.det(m)).toBeCloseTo(1, 14);
      }),
      RUNS,
    );
  });

  it('fromMat3(toMat3(q)) = ±q', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expectSameRotation(quat.fromMat3(quat.toMat3(q)), q, 1e-14);
      }),
      RUNS,
    );
  });

  it('slerp hits its endpoints and turns at constant angular speed', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, num(0, 1), num(0, 1), (a, b, t1, t2) => {
        expectQuatClose(quat.slerp(a, b, 0), a, 1e-15);
        expectSameRotation(quat.slerp(a, b, 1), b, 1e-14);
        const total = quat.angleBetween(a, b);
        expect(quat.angleBetween(a, quat.slerp(a, b, t1))).toBeCloseTo(t1 * total, 12);
        expect(quat.angleBetween(quat.slerp(a, b, t1), quat.slerp(a, b, t2))).toBeCloseTo(Math.abs(t2 - t1) * total, 12);
      }),
      RUNS,
    );
  });

  it('slerp is a shortest-path rotation about one fixed axis: slerp(a, b, t) = a ⊗ (a⁻¹ b)^t', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, num(0, 1), (a, b0, t) => {
        const b = quat.dot(a, b0) < 0 ? quat.negate(b0) : b0;
        expectQuatClose(quat.slerp(a, b0, t), quat.mul(a, quat.pow(quat.mul(quat.conjugate(a), b), t)), 1e-13);
      }),
      RUNS,
    );
  });

  it('fromUnitVectors maps a onto b with the angle between them, for any non-zero a, b (also b ≈ −a)', () => {
    const nearOpposite = fc
      .tuple(unitVec3, vec3(1), fc.constantFrom(0, 1e-15, 1e-12, 1e-9, 1e-6, 1e-3))
      .map(([a, d, e]) => [a, vec.normalize(vec.addScaled(vec.negate(a), d, e))] as const);
    const anyPair = fc.tuple(nonZeroVec3, nonZeroVec3);
    fc.assert(
      fc.property(fc.oneof(anyPair, nearOpposite), ([a, b]) => {
        const q = quat.fromUnitVectors(a, b);
        expect(Math.abs(quat.norm(q) - 1)).toBeLessThan(1e-15);
        expectClose(quat.rotate(q, vec.normalize(a)), vec.normalize(b), 1e-14);
        expect(quat.toAxisAngle(q).angle).toBeCloseTo(vec.angleBetween(a, b), 12);
      }),
      RUNS,
    );
  });

  it('Rodrigues (axisAngle.rotate), its decomposition form, the quaternion and the matrix rotate alike', () => {
    fc.assert(
      fc.property(nonZeroVec3, num(-10, 10), vec3(), (axis, th, p) => {
        const viaRodrigues = axisAngle.rotate(p, axis, th);
        expectClose(axisAngle.rotateByDecomposition(p, axis, th), viaRodrigues, 1e-12);
        expectClose(quat.rotate(quat.fromAxisAngle(axis, th), p), viaRodrigues, 1e-12);
        expectClose(mat3.apply(mat3.fromAxisAngle(axis, th), p), viaRodrigues, 1e-12);
        expectClose(mat3.apply(quat.toMat3(quat.fromAxisAngle(axis, th)), p), viaRodrigues, 1e-12);
        const { along, across } = axisAngle.decompose(p, axis);
        expect(vec.dot(across, axis)).toBeCloseTo(0, 10);
        expectClose(vec.add(along, across), p, 1e-14);
      }),
      RUNS,
    );
  });
});

describe('Euler properties', () => {
  const roundTrip = (a: Vec3, o: EulerOrder, k: EulerKind) => {
    const m = euler.toMat3(a, o, k);
    const back = euler.fromMat3(m, o, k);
    expect(back.every(Number.isFinite)).toBe(true);
    expectClose(euler.toMat3(back, o, k), m, 1e-9);
    expectClose(euler.toMat3(euler.fromQuat(euler.toQuat(a, o, k), o, k), o, k), m, 1e-9);
  };

  it('round trip in all 12 orders × 2 kinds reproduces the matrix to 1e-9', () => {
    fc.assert(
      fc.property(order, kind, angle, num(-4, 4), angle, (o, k, a0, a1, a2) => roundTrip([a0, a1, a2], o, k)),
      { numRuns: 2000, seed: 7 },
    );
  });

  it('… exactly at gimbal lock and 1e-7 rad from it', () => {
    const offset = fc.constantFrom(0, 1e-7, -1e-7);
    fc.assert(
      fc.property(order, kind, angle, offset, angle, fc.nat(1), (o, k, a0, off, a2, which) => {
        roundTrip([a0, euler.lockAngles(o)[which] + off, a2], o, k);
      }),
      { numRuns: 2000, seed: 8 },
    );
  });

  it('toMat3 is a rotation and agrees with toQuat', () => {
    fc.assert(
      fc.property(order, kind, angle, angle, angle, (o, k, a0, a1, a2) => {
        const m = euler.toMat3([a0, a1, a2], o, k);
        expect(orthoErr(m)).toBeLessThan(1e-14);
        expect(mat3.det(m)).toBeCloseTo(1, 14);
        expectClose(quat.toMat3(euler.toQuat([a0, a1, a2], o, k)), m, 1e-14);
      }),
      RUNS,
    );
  });

  it('convertKind gives the same rotation in the other kind', () => {
    fc.assert(
      fc.property(order, kind, angle, angle, angle, (o, k, a0, a1, a2) => {
        const c = euler.convertKind([a0, a1, a2], o, k);
        expectClose(euler.toMat3(c.angles, c.order, c.kind), euler.toMat3([a0, a1, a2], o, k), 1e-15);
      }),
      RUNS,
    );
  });
});

describe('2D properties', () => {
  it('angle2d.wrap lands in [0, 2π) on the same direction', () => {
    fc.assert(
      fc.property(num(-1e6, 1e6), (th) => {
        const w = angle2d.wrap(th);
        expect(w).toBeGreaterThanOrEqual(0);
        expect(w).toBeLessThan(2 * Math.PI);
        expect(Math.cos(w)).toBeCloseTo(Math.cos(th), 9);
        expect(Math.sin(w)).toBeCloseTo(Math.sin(th), 9);
      }),
      RUNS,
    );
  });

  it('mat2.slerp, complex.slerp and angle2d.lerpShortest walk the same arc', () => {
    fc.assert(
      fc.property(angle, angle, num(0, 1), (a, b, t) => {
        if (Math.abs(Math.abs(angle2d.shortestDelta(a, b)) - Math.PI) < 1e-9) return; // opposite: direction is a convention
        const th = angle2d.lerpShortest(a, b, t);
        const m = mat2.slerp(mat2.rotation(a), mat2.rotation(b), t);
        expectClose(m, mat2.rotation(th), 1e-12);
        expect(mat2.det(m)).toBeCloseTo(1, 14);
        const z = complex.slerp(complex.fromAngle(a), complex.fromAngle(b), t);
        expectClose([z.re, z.im], [Math.cos(th), Math.sin(th)], 1e-12);
      }),
      RUNS,
    );
  });

  it('opposite inputs (b = a + π, + 2πk): mat2.slerp, complex.slerp and angle2d.lerpShortest all turn +π, counter-clockwise', () => {
    fc.assert(
      fc.property(angle, fc.integer({ min: -3, max: 3 }), num(0, 1), (a, k, t) => {
        const b = a + Math.PI + 2 * Math.PI * k;
        expect(angle2d.shortestDelta(a, b)).toBe(Math.PI);
        const th = a + t * Math.PI;
        expectClose(mat2.slerp(mat2.rotation(a), mat2.rotation(b), t), mat2.rotation(th), 1e-12);
        const z = complex.slerp(complex.fromAngle(a), complex.fromAngle(b), t);
        expectClose([z.re, z.im], [Math.cos(th), Math.sin(th)], 1e-12);
      }),
      RUNS,
    );
  });

  it('complex multiplication of unit numbers adds angles and equals the 2×2 matrix product', () => {
    fc.assert(
      fc.property(angle, angle, (a, b) => {
        const z = complex.mul(complex.fromAngle(a), complex.fromAngle(b));
        expectClose([z.re, z.im], [Math.cos(a + b), Math.sin(a + b)], 1e-15);
        expectClose(mat2.mul(mat2.rotation(a), mat2.rotation(b)), mat2.rotation(a + b), 1e-15);
        const zi = complex.mul(complex.fromAngle(a), complex.inverse(complex.fromAngle(a)));
        expectClose([zi.re, zi.im], [1, 0], 1e-15);
      }),
      RUNS,
    );
  });
});

describe('homogeneous matrices', () => {
  it('invert(fromOrientationAndPos(q, p)) undoes it; points translate, directions do not', () => {
    fc.assert(
      fc.property(unitQuat, vec3(), vec3(), (q, p, x) => {
        const m = mat4.fromOrientationAndPos(q, p);
        const inv = mat4.invert(m);
        expect(inv).not.toBeNull();
        expectClose(mat4.mul(inv as readonly number[], m), mat4.identity(), 1e-13);
        expectClose(mat4.transformPoint(m, x), vec.add(quat.rotate(q, x), p), 1e-13);
        expectClose(mat4.transformDirection(m, x), quat.rotate(q, x), 1e-13);
        expectClose(mat4.mul(mat4.translation(p), mat4.fromQuat(q)), m, 1e-15);
      }),
      RUNS,
    );
  });
});

// A tiny sanity check that the property runner itself is live (a failing property must fail).
describe('property harness', () => {
  it('a false property is reported', () => {
    expect(() =>
      fc.assert(
        fc.property(unitQuat, (q: Quat) => quat.norm(q) > 2),
        { numRuns: 5, seed: 1 },
      ),
    ).toThrow();
  });
});
