// three.js math as an independent oracle (tests only; src/math never imports three).
// Each check runs over N ≥ 1000 seeded random cases and asserts agreement to 1e-12 (or better)
// where the problem is well conditioned.
import { describe, expect, it } from 'vitest';
import { Euler, Matrix3, Matrix4, Quaternion, Vector3, type EulerOrder as ThreeOrder } from 'three';
import { euler, forms, mat3, quat, type EulerOrder, type Mat3, type Quat, type Vec3 } from '../../src/math';
import {
  expectClose,
  expectQuatClose,
  expectSameRotation,
  gauss,
  maxAbsDiff,
  q4,
  randomQuat,
  randomUnitVec,
  randomVec,
  rng,
} from './helpers';

const N = 1000;
const TB: readonly (EulerOrder & ThreeOrder)[] = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];

const toThree = (q: Quat) => new Quaternion(q.x, q.y, q.z, q.w); // three's constructor order is (x, y, z, w)
const fromThree = (q: Quaternion): Quat => ({ w: q.w, x: q.x, y: q.y, z: q.z });
/** three's Matrix4.elements is column-major: element (r, c) is elements[c * 4 + r]. */
const upper3 = (m: Matrix4): Mat3 => {
  const e = m.elements;
  return [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
};
/** Our angles[i] turns about order[i]; three's Euler holds one angle per axis (x, y, z) plus the order. */
const threeEuler = (a: Vec3, order: EulerOrder & ThreeOrder): Euler => {
  const per = [0, 0, 0];
  for (let i = 0; i < 3; i++) per['XYZ'.indexOf(order[i])] = a[i];
  return new Euler(per[0], per[1], per[2], order);
};
const ourAngles = (e: Euler, order: EulerOrder): Vec3 => {
  const per = [e.x, e.y, e.z];
  return [per['XYZ'.indexOf(order[0])], per['XYZ'.indexOf(order[1])], per['XYZ'.indexOf(order[2])]];
};
const randomAngles = (r: () => number): Vec3 => [(2 * r() - 1) * Math.PI, (2 * r() - 1) * Math.PI, (2 * r() - 1) * Math.PI];

describe('three.js oracle', () => {
  it('Quaternion.multiply = quat.mul (Hamilton a⊗b), 1000 random pairs', () => {
    const r = rng(101);
    for (let n = 0; n < N; n++) {
      const a = quat.scale(randomQuat(r), 0.5 + r()),
        b = randomQuat(r);
      expectQuatClose(quat.mul(a, b), fromThree(toThree(a).multiply(toThree(b))), 1e-15);
    }
  });

  it('three.js Euler is intrinsic: makeRotationFromEuler(XYZ) = R_x·R_y·R_z (and likewise for the 6 orders)', () => {
    const [a, b, c] = [0.3, -1.1, 2.4];
    const expected = mat3.mul(mat3.mul(mat3.rotationX(a), mat3.rotationY(b)), mat3.rotationZ(c));
    expectClose(upper3(new Matrix4().makeRotationFromEuler(new Euler(a, b, c, 'XYZ'))), expected, 1e-15);
    // ZYX: R_z·R_y·R_x — in three, Euler(x, y, z, 'ZYX')
    const zyx = mat3.mul(mat3.mul(mat3.rotationZ(c), mat3.rotationY(b)), mat3.rotationX(a));
    expectClose(upper3(new Matrix4().makeRotationFromEuler(new Euler(a, b, c, 'ZYX'))), zyx, 1e-15);
  });

  for (const order of TB) {
    it(`Euler ${order}: makeRotationFromEuler = euler.toMat3(…, 'euler'), setFromEuler = euler.toQuat, 1000 random`, () => {
      const r = rng(200 + TB.indexOf(order));
      for (let n = 0; n < N; n++) {
        const a = randomAngles(r);
        const e = threeEuler(a, order);
        expectClose(euler.toMat3(a, order, 'euler'), upper3(new Matrix4().makeRotationFromEuler(e)), 1e-15);
        expectQuatClose(euler.toQuat(a, order, 'euler'), fromThree(new Quaternion().setFromEuler(e)), 1e-15);
        // the fixed kind is the same rotation with order and angles reversed
        const rev = euler.convertKind(a, order, 'euler');
        expectClose(euler.toMat3(rev.angles, rev.order, rev.kind), upper3(new Matrix4().makeRotationFromEuler(e)), 1e-15);
      }
    });

    it(`Euler ${order}: setFromRotationMatrix = euler.fromMat3 away from gimbal lock, 1000 random`, () => {
      const r = rng(300 + TB.indexOf(order));
      let compared = 0;
      for (let n = 0; n < N; n++) {
        const a: Vec3 = [(2 * r() - 1) * Math.PI, (2 * r() - 1) * (Math.PI / 2), (2 * r() - 1) * Math.PI];
        const m = euler.toMat3(a, order, 'euler');
        const ours = euler.fromMat3(m, order, 'euler');
        expectClose(ours, a, 1e-12); // unique angles in range: we recover the input
        if (Math.abs(Math.cos(a[1])) < 1e-2) continue; // three's asin branch is ill-conditioned near lock
        const theirs = ourAngles(
          new Euler().setFromRotationMatrix(new Matrix4().makeRotationFromEuler(threeEuler(a, order)), order),
          order,
        );
        expectClose(ours, theirs, 1e-12);
        compared++;
      }
      expect(compared).toBeGreaterThan(970);
    });
  }

  it('Matrix4.makeRotationFromQuaternion = quat.toMat3 (column-major elements), 1000 random', () => {
    const r = rng(400);
    for (let n = 0; n < N; n++) {
      const q = randomQuat(r);
      const m = new Matrix4().makeRotationFromQuaternion(toThree(q));
      expectClose(quat.toMat3(q), upper3(m), 1e-14); // ours scales by 2/|q|², three by 2
      // and the 4×4 layout: row-major ours vs column-major theirs
      const ours = quat.toMat4(q);
      for (let row = 0; row < 4; row++)
        for (let col = 0; col < 4; col++) expect(Math.abs(ours[row * 4 + col] - m.elements[col * 4 + row])).toBeLessThan(1e-14);
    }
  });

  it('Quaternion.setFromRotationMatrix = ±quat.fromMat3, 1000 random', () => {
    const r = rng(401);
    for (let n = 0; n < N; n++) {
      const q = randomQuat(r);
      const m = new Matrix4().makeRotationFromQuaternion(toThree(q));
      expectSameRotation(quat.fromMat3(quat.toMat3(q)), fromThree(new Quaternion().setFromRotationMatrix(m)), 1e-14);
    }
  });

  it('Quaternion.setFromAxisAngle = quat.fromAxisAngle; Vector3.applyQuaternion = quat.rotate, 1000 random', () => {
    const r = rng(402);
    for (let n = 0; n < N; n++) {
      const axis = randomUnitVec(r),
        angle = (2 * r() - 1) * 2 * Math.PI;
      const q = quat.fromAxisAngle(axis, angle);
      expectQuatClose(q, fromThree(new Quaternion().setFromAxisAngle(new Vector3(...axis), angle)), 1e-15);
      const p = randomVec(r, 10);
      const v = new Vector3(...p).applyQuaternion(toThree(q));
      expectClose(quat.rotate(q, p), [v.x, v.y, v.z], 1e-13);
    }
  });

  it('Quaternion.setFromUnitVectors = quat.fromUnitVectors where well conditioned (1 + a·b > 1e-2), 1000 random', () => {
    const r = rng(403);
    let compared = 0;
    while (compared < N) {
      const a = randomUnitVec(r),
        b = randomUnitVec(r);
      if (1 + (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) <= 1e-2) continue;
      expectQuatClose(
        quat.fromUnitVectors(a, b),
        fromThree(new Quaternion().setFromUnitVectors(new Vector3(...a), new Vector3(...b))),
        1e-12,
      );
      compared++;
    }
    expect(compared).toBe(N);
  });

  it('Quaternion.slerp = quat.slerp for t in (0, 1) where three uses true slerp (|q0·q1| < 0.9995), 1000 random', () => {
    const r = rng(404);
    let compared = 0;
    while (compared < N) {
      const a = randomQuat(r),
        b = randomQuat(r),
        t = r();
      if (Math.abs(quat.dot(a, b)) >= 0.9995 || t === 0) continue;
      expectQuatClose(quat.slerp(a, b, t), fromThree(toThree(a).slerp(toThree(b), t)), 1e-12);
      compared++;
    }
    // and close pairs (three lerps + normalizes there; both agree to the nlerp error ~θ³)
    for (let n = 0; n < 100; n++) {
      const a = randomQuat(r);
      const b = quat.mul(a, quat.fromAxisAngle(randomUnitVec(r), 1e-3 * gauss(r)));
      expectQuatClose(quat.slerp(a, b, 0.3), fromThree(toThree(a).slerp(toThree(b), 0.3)), 1e-9);
    }
    expect(q4(quat.slerp(quat.identity(), quat.identity(), 0.5))).toEqual([1, 0, 0, 0]);
  });

  it('Quaternion.slerp ends on ±qb (after its sign choice) at t = 1 bit for bit, and so does quat.slerp, 1000 random', () => {
    const r = rng(405);
    for (let n = 0; n < N; n++) {
      const a = randomQuat(r),
        b = randomQuat(r);
      const end = q4(quat.dot(a, b) < 0 ? quat.negate(b) : b);
      expect(q4(fromThree(toThree(a).slerp(toThree(b), 1)))).toEqual(end);
      expect(q4(quat.slerp(a, b, 1))).toEqual(end);
    }
  });
});

describe('three.js oracle for the converter forms (src/math/forms.ts)', () => {
  const col = { order: 'XYZ', kind: 'euler', degrees: false, columnMajor: true } as const;

  it('quat-xyzw = Quaternion.toArray(); column-major mat3 / mat4 = Matrix3 / Matrix4 elements, 1000 random', () => {
    const r = rng(501);
    let worst = 0;
    for (let n = 0; n < N; n++) {
      const q = randomQuat(r);
      const m4 = new Matrix4().makeRotationFromQuaternion(toThree(q));
      worst = Math.max(worst, maxAbsDiff(forms.write(q, 'mat4', col), m4.elements));
      expectClose(forms.write(q, 'quat-xyzw', col), toThree(q).toArray(), 0);
      expectClose(forms.write(q, 'mat4', col), m4.elements, 4e-15);
      expectClose(forms.write(q, 'mat3', col), new Matrix3().setFromMatrix4(m4).elements, 4e-15);
      // reading three's column-major arrays back gives three's own quaternion (±)
      expectSameRotation(forms.read(m4.elements, 'mat4', col).q!, fromThree(new Quaternion().setFromRotationMatrix(m4)), 4e-15);
      expectSameRotation(forms.read(new Matrix3().setFromMatrix4(m4).toArray(), 'mat3', col).q!, q, 4e-15);
      // Matrix4.fromArray reads the same layout as our column-major toggle
      expect(mat3.fromColumnMajor(new Matrix3().setFromMatrix4(m4).elements)).toEqual(upper3(new Matrix4().fromArray(m4.elements)));
    }
    console.log(`[three oracle] column-major 4×4 vs Matrix4.makeRotationFromQuaternion: worst ${worst.toExponential(2)}`);
  });

  it('axis-angle (radians) = Quaternion.setFromAxisAngle; Euler in the 6 Tait-Bryan orders (intrinsic) = Euler.setFromQuaternion away from the lock', () => {
    const r = rng(502);
    let compared = 0;
    let worst = 0;
    for (let n = 0; n < N; n++) {
      const q = randomQuat(r);
      const [x, y, z, angle] = forms.write(q, 'axis-angle', col);
      expectSameRotation(fromThree(new Quaternion().setFromAxisAngle(new Vector3(x, y, z), angle)), q, 1e-14);
      for (const order of TB) {
        const ours = forms.write(q, 'euler', { ...col, order });
        if (Math.abs(Math.cos(ours[1])) < 1e-2) continue; // three's asin branch is ill-conditioned near the lock
        const theirs = ourAngles(new Euler().setFromQuaternion(toThree(q), order), order);
        worst = Math.max(worst, maxAbsDiff(ours, theirs));
        expectClose(ours, theirs, 1e-12);
        // and the fixed kind with the order reversed: three's 'XYZ' is our XYZ euler = ZYX fixed (angles reversed)
        const fixed = forms.write(q, 'euler', { ...col, order: euler.reverseOrder(order), kind: 'fixed' });
        expectClose([...fixed].reverse(), ours, 1e-12);
        compared++;
      }
    }
    expect(compared).toBeGreaterThan(0.95 * 6 * N);
    console.log(
      `[three oracle] Euler (6 Tait-Bryan orders, rad) vs Euler.setFromQuaternion: worst ${worst.toExponential(2)} over ${compared}`,
    );
  });
});
