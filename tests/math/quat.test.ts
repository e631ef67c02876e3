// Quaternion unit tests: the slides' worked examples and specific behaviour of src/math/quat.ts.
import { describe, expect, it } from 'vitest';
import { quat, vec, type Quat } from '../../src/math';
import { deg, expectClose, expectQuatClose, expectSameRotation, q4, randomQuat, randomUnitVec, rng } from './helpers';

const S2 = Math.SQRT2 / 2;

describe('worked examples (slides)', () => {
  it('90° about z = (√2/2, 0, 0, √2/2) (@slide quat-z-90)', () => {
    expectQuatClose(quat.fromAxisAngle([0, 0, 1], deg(90)), { w: S2, x: 0, y: 0, z: S2 }, 1e-15);
  });

  it('q = (2, 2, 0, 1) (@slide quat-norm-example)', () => {
    const q = quat.create(2, 2, 0, 1);
    expect(quat.norm(q)).toBe(3);
    const qn = quat.normalize(q);
    expectQuatClose(qn, { w: 2 / 3, x: 2 / 3, y: 0, z: 1 / 3 }, 1e-15);
    expectQuatClose(quat.conjugate(qn), { w: 2 / 3, x: -2 / 3, y: 0, z: -1 / 3 }, 1e-15);
    expectQuatClose(quat.inverse(qn), { w: 2 / 3, x: -2 / 3, y: 0, z: -1 / 3 }, 1e-15);
    expectQuatClose(quat.mul(qn, quat.inverse(qn)), { w: 1, x: 0, y: 0, z: 0 }, 1e-15);
    // The un-normalized q: q⁻¹ = q* / |q|² = (2, −2, 0, −1)/9, and q q⁻¹ = q⁻¹ q = 1.
    expectQuatClose(quat.inverse(q), { w: 2 / 9, x: -2 / 9, y: 0, z: -1 / 9 }, 1e-15);
    expectQuatClose(quat.mul(quat.inverse(q), q), quat.identity(), 1e-15);
  });

  it('p = (1, 1, 1) about (1, 0, −1) by 60° (@slide quat-rotate-example)', () => {
    const q = quat.fromAxisAngle([1, 0, -1], deg(60));
    const h = 1 / (2 * Math.SQRT2);
    expectQuatClose(q, { w: Math.sqrt(3) / 2, x: h, y: 0, z: -h }, 1e-15);
    // p ⟂ axis, so p' = cos60° p + sin60° r̂ × p = (1/2 + √6/4, 1/2 − √6/2, 1/2 + √6/4).
    const r6 = Math.sqrt(6);
    const expected = [0.5 + r6 / 4, 0.5 - r6 / 2, 0.5 + r6 / 4];
    expectClose(quat.rotate(q, [1, 1, 1]), expected, 1e-15);
    expectClose(quat.rotateClosedForm(q, [1, 1, 1]), expected, 1e-15);
    expectClose(expected, [1.1123724356957945, -0.7247448713915889, 1.1123724356957945], 1e-15);
    expect(vec.length(quat.rotate(q, [1, 1, 1]))).toBeCloseTo(Math.sqrt(3), 14);
  });

  it('Y 60° and Y 45° quaternions (@slide quat-y-60, quat-y-45-code, quat-y-45-result)', () => {
    expectQuatClose(quat.fromAxisAngle([0, 1, 0], deg(60)), { w: Math.sqrt(3) / 2, x: 0, y: 0.5, z: 0 }, 1e-15);
    const q45 = quat.fromAxisAngle([0, 1, 0], deg(45));
    expectQuatClose(q45, { w: Math.cos(Math.PI / 8), x: 0, y: Math.sin(Math.PI / 8), z: 0 }, 1e-15);
    expectClose(q4(q45), [0.9238795325112867, 0, 0.3826834323650898, 0], 1e-15);
    // Rotating x by Y 45°: (cos 45°, 0, −sin 45°).
    expectClose(quat.rotate(q45, [1, 0, 0]), [S2, 0, -S2], 1e-15);
  });

  it('Y 45° then x 90°: q = q_x90 ⊗ q_y45 (@slide compose-world-local)', () => {
    const qy = quat.fromAxisAngle([0, 1, 0], deg(45));
    const qx = quat.fromAxisAngle([1, 0, 0], deg(90));
    const q = quat.mul(qx, qy); // right-to-left: y first, then x
    const c = Math.cos(Math.PI / 8),
      s = Math.sin(Math.PI / 8);
    expectQuatClose(q, { w: S2 * c, x: S2 * c, y: S2 * s, z: S2 * s }, 1e-15);
    expectClose(q4(q), [0.6532814824381883, 0.6532814824381883, 0.27059805007309845, 0.27059805007309845], 1e-15);
    // x → (by Y 45°) (√2/2, 0, −√2/2) → (by X 90°) (√2/2, √2/2, 0)
    expectClose(quat.rotate(q, [1, 0, 0]), [S2, S2, 0], 1e-15);
    expectClose(quat.rotate(q, [1, 0, 0]), quat.rotate(qx, quat.rotate(qy, [1, 0, 0])), 1e-15);
    // The other order is a different rotation: x stays (√2/2, 0, −√2/2) under X 90° first.
    expectClose(quat.rotate(quat.mul(qy, qx), [1, 0, 0]), [S2, 0, -S2], 1e-15);
  });

  it('q1 (q0 p q0⁻¹) q1⁻¹ = (q1 q0) p (q1 q0)⁻¹ (@slide quat-compose)', () => {
    const r = rng(7);
    for (let i = 0; i < 100; i++) {
      const q0 = randomQuat(r),
        q1 = randomQuat(r),
        p = randomUnitVec(r);
      expectClose(quat.rotate(q1, quat.rotate(q0, p)), quat.rotate(quat.mul(q1, q0), p), 1e-14);
    }
  });

  it('−q is the same rotation; r̂, θ equals −r̂, 2π − θ (@slide quat-negation)', () => {
    const q = quat.fromAxisAngle([1, 2, 3], 1.1);
    expectClose(quat.toMat3(q), quat.toMat3(quat.negate(q)), 1e-16);
    const q2 = quat.fromAxisAngle([-1, -2, -3], 2 * Math.PI - 1.1);
    expectQuatClose(q2, quat.negate(q), 1e-15);
    expect(quat.approxEqualRotation(q, q2)).toBe(true);
    expect(quat.approxEqual(q, q2)).toBe(false);
  });
});

describe('quat basics', () => {
  it('fromAxisAngle normalizes the axis and never flips the sign', () => {
    const q = quat.fromAxisAngle([0, 0, 5], deg(300));
    expect(q.w).toBeCloseTo(Math.cos(deg(150)), 15);
    expect(q.w).toBeLessThan(0);
    expect(q.z).toBeCloseTo(Math.sin(deg(150)), 15);
  });

  it('zero axis and zero quaternion give the identity; nothing gives NaN', () => {
    expect(quat.fromAxisAngle([0, 0, 0], 1)).toEqual(quat.identity());
    expect(quat.normalize(quat.create(0, 0, 0, 0))).toEqual(quat.identity());
    expect(quat.inverse(quat.create(0, 0, 0, 0))).toEqual(quat.identity());
    expect(quat.toMat3(quat.create(0, 0, 0, 0))).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(quat.rotate(quat.create(0, 0, 0, 0), [1, 2, 3])).toEqual([1, 2, 3]);
    // tiny and huge axes still normalize
    expectQuatClose(quat.fromAxisAngle([1e-200, 0, 0], 1), quat.fromAxisAngle([1, 0, 0], 1), 1e-16);
    expectQuatClose(quat.fromAxisAngle([0, 1e200, 0], 1), quat.fromAxisAngle([0, 1, 0], 1), 1e-16);
    expectQuatClose(quat.normalize(quat.create(1e-200, 0, 1e-200, 0)), { w: S2, x: 0, y: S2, z: 0 }, 1e-15);
  });

  it('toAxisAngle inverts fromAxisAngle (same sign)', () => {
    const r = rng(3);
    for (let i = 0; i < 200; i++) {
      const q = randomQuat(r);
      const { axis, angle } = quat.toAxisAngle(q);
      expect(angle).toBeGreaterThanOrEqual(0);
      expect(angle).toBeLessThanOrEqual(2 * Math.PI);
      expectQuatClose(quat.fromAxisAngle(axis, angle), q, 1e-14);
    }
    expect(quat.toAxisAngle(quat.identity())).toEqual({ axis: [1, 0, 0], angle: 0 });
  });

  it('mul is the Hamilton product: i j = k, j i = −k, i² = −1', () => {
    const i = quat.create(0, 1, 0, 0),
      j = quat.create(0, 0, 1, 0),
      k = quat.create(0, 0, 0, 1);
    expectClose(q4(quat.mul(i, j)), [0, 0, 0, 1], 0);
    expectClose(q4(quat.mul(j, i)), [0, 0, 0, -1], 0);
    expectClose(q4(quat.mul(i, i)), [-1, 0, 0, 0], 0);
    expectClose(q4(quat.mul(quat.mul(i, j), k)), [-1, 0, 0, 0], 0);
    expectClose(q4(quat.mul(k, k)), [-1, 0, 0, 0], 0);
  });

  it('rotate equals q p q⁻¹ computed with mul, also for a non-unit q', () => {
    const r = rng(11);
    for (let n = 0; n < 200; n++) {
      const q = quat.scale(randomQuat(r), 0.1 + 3 * r());
      const p = randomUnitVec(r);
      const pq = quat.mul(quat.mul(q, { w: 0, x: p[0], y: p[1], z: p[2] }), quat.inverse(q));
      expect(Math.abs(pq.w)).toBeLessThan(1e-14);
      expectClose(quat.rotate(q, p), [pq.x, pq.y, pq.z], 1e-14);
    }
  });

  it('fromMat3 returns w ≥ 0 and reproduces the matrix, including 180° turns', () => {
    for (const [axis, ang] of [
      [[1, 0, 0], Math.PI],
      [[0, 1, 0], Math.PI],
      [[0, 0, 1], Math.PI],
      [[1, 1, 0], Math.PI],
      [[1, -2, 3], 3.14159],
    ] as const) {
      const q = quat.fromAxisAngle(axis, ang);
      const back = quat.fromMat3(quat.toMat3(q));
      expect(back.w).toBeGreaterThanOrEqual(0);
      expectSameRotation(back, q, 1e-15);
    }
    // not a rotation: a defined unit result, never NaN (documented: the zero matrix gives (0, 1, 0, 0))
    expect(quat.fromMat3([0, 0, 0, 0, 0, 0, 0, 0, 0])).toEqual({ w: 0, x: 1, y: 0, z: 0 });
    expect(quat.norm(quat.fromMat3([5, 0, 0, 0, 5, 0, 0, 0, -100]))).toBeCloseTo(1, 15);
  });
});

describe('fromUnitVectors', () => {
  const check = (a: readonly [number, number, number], b: readonly [number, number, number], eps = 1e-15) => {
    const q = quat.fromUnitVectors(a, b);
    expect(quat.norm(q)).toBeCloseTo(1, 15);
    expectClose(quat.rotate(q, vec.normalize(a)), vec.normalize(b), eps);
    // smallest rotation: angle = angle between the vectors, axis ⟂ both
    expect(quat.toAxisAngle(q).angle).toBeCloseTo(vec.angleBetween(a, b), 12);
    return q;
  };

  it('parallel: identity', () => {
    expect(quat.fromUnitVectors([1, 0, 0], [1, 0, 0])).toEqual(quat.identity());
    check([0.3, -0.4, 0.5], [0.6, -0.8, 1]);
  });

  it('antiparallel: 180° about an axis ⟂ a', () => {
    for (const a of [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
      [1, 2, 3],
      [-3, 0.1, 2],
    ] as const) {
      const q = check(a, vec.negate(a));
      expect(Math.abs(q.w)).toBeLessThan(1e-16);
      expect(vec.dot([q.x, q.y, q.z], a)).toBeCloseTo(0, 15);
    }
  });

  it('nearly antiparallel (1e-9 … 1e-15 rad away): maps a onto b to 1e-15 with the exact angle', () => {
    for (const eps of [1e-6, 1e-9, 1e-12, 1e-15]) {
      const a: [number, number, number] = [1, 0, 0];
      const b: [number, number, number] = [-Math.cos(eps), Math.sin(eps), 0];
      const q = check(a, b);
      // axis must be ±z (the smallest rotation), angle π − eps: |z| = sin((π − eps)/2) = cos(eps/2)
      expectClose([Math.abs(q.x), Math.abs(q.y), Math.abs(q.z)], [0, 0, Math.cos(eps / 2)], 2.3e-16);
      expect(q.w).toBeCloseTo(Math.sin(eps / 2), 15);
    }
  });

  it('nearly parallel: exact angle where acos would lose half the digits', () => {
    const e = 1e-9;
    const q = check([1, 0, 0], [Math.cos(e), Math.sin(e), 0]);
    expect(q.z).toBeCloseTo(Math.sin(e / 2), 20);
    expect(Math.abs(q.z - e / 2) / (e / 2)).toBeLessThan(1e-12);
  });

  it('zero input gives the identity', () => {
    expect(quat.fromUnitVectors([0, 0, 0], [1, 0, 0])).toEqual(quat.identity());
  });
});

describe('slerp', () => {
  it('hits its endpoints and the midpoint of a 90° turn', () => {
    const a = quat.identity(),
      b = quat.fromAxisAngle([0, 0, 1], deg(90));
    expectQuatClose(quat.slerp(a, b, 0), a, 1e-16);
    expectQuatClose(quat.slerp(a, b, 1), b, 1e-15);
    expectQuatClose(quat.slerp(a, b, 0.5), quat.fromAxisAngle([0, 0, 1], deg(45)), 1e-15);
  });

  it('takes the shortest path; slerpNoFlip takes the long way', () => {
    const a = quat.fromAxisAngle([0, 0, 1], deg(10));
    const b = quat.negate(quat.fromAxisAngle([0, 0, 1], deg(50))); // same rotation as +50°
    expectSameRotation(quat.slerp(a, b, 0.5), quat.fromAxisAngle([0, 0, 1], deg(30)), 1e-15);
    // the long way: 10° → 50° − 360° through −150°
    expectSameRotation(quat.slerpNoFlip(a, b, 0.5), quat.fromAxisAngle([0, 0, 1], deg(-150)), 1e-15);
  });

  it('identical and nearly identical inputs move smoothly (no jump, no NaN)', () => {
    const a = quat.fromAxisAngle([1, 2, 3], 0.7);
    expectQuatClose(quat.slerp(a, a, 0.3), a, 1e-16);
    for (const e of [1e-6, 1e-9, 1e-12, 1e-15]) {
      const b = quat.mul(a, quat.fromAxisAngle([0, 1, 0], e));
      for (const t of [0.25, 0.5, 0.75]) {
        const expected = quat.mul(a, quat.fromAxisAngle([0, 1, 0], t * e));
        expectQuatClose(quat.slerp(a, b, t), expected, 1e-15);
      }
    }
  });

  it('slerpNoFlip of exactly opposite quaternions stays on the unit sphere', () => {
    const a = quat.fromAxisAngle([0, 1, 0], 0.4);
    for (const t of [0, 0.25, 0.5, 1]) {
      const q = quat.slerpNoFlip(a, quat.negate(a), t);
      expect(quat.norm(q)).toBeCloseTo(1, 15);
    }
    expectQuatClose(quat.slerpNoFlip(a, quat.negate(a), 1), quat.negate(a), 1e-15);
  });

  it('nlerp follows the same path as slerp (same rotation axis) but not at constant speed', () => {
    const a = quat.identity(),
      b = quat.fromAxisAngle([0, 0, 1], deg(170));
    const n = quat.nlerp(a, b, 0.25),
      s = quat.slerp(a, b, 0.25);
    expect(quat.norm(n)).toBeCloseTo(1, 15);
    expect(n.x).toBe(0);
    expect(quat.toAxisAngle(s).angle).toBeCloseTo(deg(42.5), 14);
    expect(Math.abs(quat.toAxisAngle(n).angle - deg(42.5))).toBeGreaterThan(deg(1));
  });
});

describe('exp, log, pow, squad', () => {
  it('exp(log q) = q and pow(q, t) scales the angle', () => {
    const r = rng(5);
    for (let i = 0; i < 200; i++) {
      const q = randomQuat(r);
      expectQuatClose(quat.exp(quat.log(q)), q, 1e-14);
      const { axis, angle } = quat.toAxisAngle(q);
      expectQuatClose(quat.pow(q, 0.3), quat.fromAxisAngle(axis, 0.3 * angle), 1e-14);
    }
    expect(quat.log(quat.identity())).toEqual({ w: 0, x: 0, y: 0, z: 0 });
    expectQuatClose(quat.exp({ w: 0, x: 1e-9, y: 0, z: 0 }), { w: 1, x: 1e-9, y: 0, z: 0 }, 1e-18);
    expectQuatClose(quat.pow(quat.create(2, 0, 0, 0), 2), quat.create(4, 0, 0, 0), 1e-15);
    expect(quat.log(quat.create(0, 0, 0, 0)).w).toBe(-Infinity);
  });

  it('slerp(a, b, t) = a (a⁻¹ b)^t (@slide complex-slerp-derivation: q_t = q0 (q0⁻¹ q1)^t)', () => {
    const r = rng(9);
    for (let i = 0; i < 200; i++) {
      const a = randomQuat(r);
      let b = randomQuat(r);
      if (quat.dot(a, b) < 0) b = quat.negate(b);
      const t = r();
      expectQuatClose(quat.slerp(a, b, t), quat.mul(a, quat.pow(quat.mul(quat.inverse(a), b), t)), 1e-13);
    }
  });

  it('squad interpolates the keys and is smooth across a key (C¹)', () => {
    const keys = [quat.identity(), quat.fromAxisAngle([0, 0, 1], 1), quat.fromAxisAngle([1, 1, 0], 2), quat.fromAxisAngle([0, 1, 0], 0.5)];
    for (let i = 0; i < keys.length; i++) expectSameRotation(quat.squadCurve(keys, i / 3), keys[i], 1e-14);
    // angular velocity just before and after key 1 (t = 1/3) agrees
    const h = 1e-7,
      t1 = 1 / 3;
    const vel = (ta: number, tb: number) => {
      const d = quat.mul(quat.squadCurve(keys, tb), quat.inverse(quat.squadCurve(keys, ta)));
      const { axis, angle } = quat.toAxisAngle(quat.dot(d, quat.identity()) < 0 ? quat.negate(d) : d);
      return vec.scale(axis, angle / (tb - ta));
    };
    expectClose(vel(t1 - h, t1), vel(t1, t1 + h), 1e-5);
    // while piecewise slerp has a kink there
    const velS = (ta: number, tb: number) => {
      const d = quat.mul(quat.slerpCurve(keys, tb), quat.inverse(quat.slerpCurve(keys, ta)));
      const { axis, angle } = quat.toAxisAngle(d.w < 0 ? quat.negate(d) : d);
      return vec.scale(axis, angle / (tb - ta));
    };
    expect(vec.distance(velS(t1 - 2 * h, t1 - h), velS(t1 + h, t1 + 2 * h))).toBeGreaterThan(0.1);
  });

  it('angleBetween is the rotation angle of a⁻¹b in [0, π], ignoring the sign', () => {
    const a = quat.fromAxisAngle([0, 0, 1], 0.2),
      b = quat.fromAxisAngle([0, 0, 1], 0.2 + 1e-10);
    const exact = 0.2 + 1e-10 - 0.2; // the representable difference of the two angles
    expect(Math.abs(quat.angleBetween(a, b) - exact) / exact).toBeLessThan(1e-6);
    expect(Math.abs(quat.angleBetween(a, quat.negate(b)) - exact) / exact).toBeLessThan(1e-6);
    expect(quat.angleBetween(quat.identity(), quat.fromAxisAngle([1, 0, 0], deg(270)))).toBeCloseTo(deg(90), 14);
  });
});

describe('slerp ends exactly on its keys (three.js guarantees it; before the fix 91.6% of random pairs missed t = 1 by an ulp)', () => {
  /** Bit for bit, signed zeros included. */
  const same = (a: Quat, b: Quat) => Object.is(a.w, b.w) && Object.is(a.x, b.x) && Object.is(a.y, b.y) && Object.is(a.z, b.z);
  const N = 10_000;

  it('slerp(a, b, 1) is b or −b (the sign choice) and slerp(a, b, 0) is a, for 10⁴ random pairs', () => {
    const r = rng(4242);
    let miss = 0;
    for (let n = 0; n < N; n++) {
      const a = randomQuat(r),
        b = randomQuat(r);
      const expected = quat.dot(a, b) < 0 ? quat.negate(b) : b;
      if (!same(quat.slerp(a, b, 1), expected)) miss++;
      if (!same(quat.slerp(a, b, 0), a)) miss++;
    }
    expect(miss).toBe(0);
  });

  it('slerpNoFlip(a, b, 1) is b itself, also for b = −a; slerpCurve and squadCurve end on the last key (±)', () => {
    const r = rng(4343);
    let miss = 0;
    for (let n = 0; n < N; n++) {
      const a = randomQuat(r),
        b = randomQuat(r),
        c = randomQuat(r);
      if (!same(quat.slerpNoFlip(a, b, 1), b) || !same(quat.slerpNoFlip(a, b, 0), a)) miss++;
      if (!same(quat.slerpNoFlip(a, quat.negate(a), 1), quat.negate(a))) miss++;
      const last = (k: Quat) => (x: Quat) => same(x, k) || same(x, quat.negate(k));
      if (!last(c)(quat.slerpCurve([a, b, c], 1)) || !last(c)(quat.squadCurve([a, b, c], 1))) miss++;
      if (!last(a)(quat.squadCurve([a, b, c], 0)) || !last(b)(quat.squadCurve([a, b, c], 0.5))) miss++;
    }
    expect(miss).toBe(0);
  });

  it('walking the circle back from the far end changes nothing visible: continuous across t = 1/2, constant speed', () => {
    const r = rng(4444);
    for (let n = 0; n < 1000; n++) {
      const a = randomQuat(r),
        b = randomQuat(r);
      expectQuatClose(quat.slerp(a, b, 0.5), quat.slerp(a, b, 0.5 + 1e-12), 1e-11);
      const total = quat.angleBetween(a, b);
      for (const t of [0.25, 0.5, 0.51, 0.75, 0.999]) expect(quat.angleBetween(a, quat.slerp(a, b, t))).toBeCloseTo(t * total, 12);
      // extrapolation keeps the same great circle beyond either end
      expect(quat.angleBetween(quat.slerp(a, b, 1.2), quat.slerp(a, b, 1))).toBeCloseTo(0.2 * total, 12);
    }
    // the antipodal no-flip case keeps its one direction (−x, w, −z, y) on both halves
    const i = quat.identity();
    expectClose(q4(quat.slerpNoFlip(i, quat.negate(i), 0.75)), [Math.cos(0.75 * Math.PI), Math.sin(0.75 * Math.PI), 0, 0], 1e-15);
  });
});
