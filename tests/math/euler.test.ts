// Euler / fixed angles in all 12 orders × 2 kinds, including at and near gimbal lock.
import { describe, expect, it } from 'vitest';
import { euler, mat3, quat, type EulerKind, type EulerOrder, type Mat3, type Vec3 } from '../../src/math';
import { deg, expectClose, expectSameRotation, rng } from './helpers';

const R = [mat3.rotationX, mat3.rotationY, mat3.rotationZ];
/** Reference: the product of the three elementary matrices, spelled out per the conventions. */
function reference(a: Vec3, order: EulerOrder, kind: EulerKind): Mat3 {
  const [i, j, k] = euler.axes(order);
  const m0 = R[i](a[0]),
    m1 = R[j](a[1]),
    m2 = R[k](a[2]);
  return kind === 'euler' ? mat3.mul(mat3.mul(m0, m1), m2) : mat3.mul(mat3.mul(m2, m1), m0);
}

describe('euler.toMat3 / toQuat', () => {
  it('match the elementary-matrix products for all 12 orders × 2 kinds', () => {
    const r = rng(1);
    for (const order of euler.ORDERS)
      for (const kind of euler.KINDS)
        for (let n = 0; n < 100; n++) {
          const a: Vec3 = [(2 * r() - 1) * 4, (2 * r() - 1) * 4, (2 * r() - 1) * 4];
          const m = euler.toMat3(a, order, kind);
          expectClose(m, reference(a, order, kind), 1e-15);
          expectClose(quat.toMat3(euler.toQuat(a, order, kind)), m, 1e-15);
        }
  });

  it('intrinsic = extrinsic with the order reversed (slide: x-y-z Euler == z-y-x Fixed)', () => {
    const a: Vec3 = [0.4, -0.9, 1.7];
    expectClose(euler.toMat3(a, 'XYZ', 'euler'), euler.toMat3([a[2], a[1], a[0]], 'ZYX', 'fixed'), 1e-15);
    // but not with the same angle list in the same slots
    expect(mat3.approxEqual(euler.toMat3(a, 'XYZ', 'euler'), euler.toMat3(a, 'ZYX', 'fixed'), 1e-3)).toBe(false);
    // intrinsic XYZ is R_x R_y R_z; extrinsic XYZ is R_z R_y R_x
    expectClose(
      euler.toMat3(a, 'XYZ', 'euler'),
      mat3.mul(mat3.mul(mat3.rotationX(a[0]), mat3.rotationY(a[1])), mat3.rotationZ(a[2])),
      1e-15,
    );
    expectClose(
      euler.toMat3(a, 'XYZ', 'fixed'),
      mat3.mul(mat3.mul(mat3.rotationZ(a[2]), mat3.rotationY(a[1])), mat3.rotationX(a[0])),
      1e-15,
    );
  });
});

describe('(90, 90, 90) = (0, 90, 0) (@slide gimbal-lock)', () => {
  /**
   * Finding: (90°, 90°, 90°) and (0°, 90°, 0°) are one orientation exactly for the product
   * R_z(90)·R_y(90)·R_x(90) — that is order ZYX kind 'euler' (z-y-x Euler) = order XYZ kind 'fixed'
   * (x-y-z fixed) — and for its two cyclic relatives R_x R_z R_y (XZY euler = YZX fixed) and
   * R_y R_x R_z (YXZ euler = ZXY fixed). Under the slides' own rule (x-y-z Euler == z-y-x fixed),
   * "z-y-x fixed" means R_x R_y R_z, for which the two triples differ. No proper order qualifies.
   */
  it('holds for ZYX euler (= XYZ fixed, R = Rz·Ry·Rx), not for the slides\' "z-y-x fixed" (= XYZ euler, R = Rx·Ry·Rz)', () => {
    const a = deg(90);
    const m1 = euler.toMat3([a, a, a], 'ZYX', 'euler');
    const m0 = euler.toMat3([0, a, 0], 'ZYX', 'euler');
    expectClose(m1, m0, 1e-15);
    expectClose(euler.toMat3([a, a, a], 'XYZ', 'fixed'), euler.toMat3([0, a, 0], 'XYZ', 'fixed'), 1e-15);
    expectClose(m1, mat3.rotationY(a), 1e-15);
    // the slides' "z-y-x fixed" (our ZYX fixed: R = R_x R_y R_z) — not the same orientation
    const f1 = euler.toMat3([a, a, a], 'ZYX', 'fixed'),
      f0 = euler.toMat3([0, a, 0], 'ZYX', 'fixed');
    expect(mat3.approxEqual(f1, f0, 1e-3)).toBe(false);
    expectClose(f1, mat3.mul(mat3.mul(mat3.rotationX(a), mat3.rotationY(a)), mat3.rotationZ(a)), 1e-15);
    // and fromMat3 at the lock recovers exactly (0, 90°, 0) from the (90, 90, 90) matrix
    expectClose(euler.fromMat3(m1, 'ZYX', 'euler'), [0, a, 0], 1e-15);
  });

  it('complete list over 12 orders × 2 kinds: exactly XZY/YXZ/ZYX euler and XYZ/YZX/ZXY fixed', () => {
    const a = deg(90);
    const found: string[] = [];
    for (const order of euler.ORDERS)
      for (const kind of euler.KINDS) {
        if (mat3.approxEqual(euler.toMat3([a, a, a], order, kind), euler.toMat3([0, a, 0], order, kind), 1e-12))
          found.push(`${order} ${kind}`);
      }
    expect(found.sort()).toEqual(['XYZ fixed', 'XZY euler', 'YXZ euler', 'YZX fixed', 'ZXY fixed', 'ZYX euler']);
  });

  it('at the lock a0 and a2 turn about the same axis: only a0 + a2 (or a0 − a2) matters', () => {
    const b = deg(90);
    // XYZ euler: R_x(a) R_y(90) R_z(c) = R_y(90) R_z(a + c)  (R_x(a) R_y(90) = R_y(90) R_z(a))
    expectClose(euler.toMat3([0.3, b, 0.5], 'XYZ', 'euler'), euler.toMat3([0, b, 0.8], 'XYZ', 'euler'), 1e-15);
    expect(euler.isNearGimbalLock([0.3, b, 0.5], 'XYZ')).toBe(true);
    expect(euler.isNearGimbalLock([0.3, b - 0.01, 0.5], 'XYZ')).toBe(false);
    expect(euler.isNearGimbalLock([0.3, 0, 0.5], 'ZXZ')).toBe(true);
    expect(euler.lockDistance([0, deg(60), 0], 'ZYZ')).toBeCloseTo(Math.sqrt(3) / 2, 15);
    expect(euler.lockAngles('XYZ')).toEqual([-Math.PI / 2, Math.PI / 2]);
  });
});

describe('euler.fromMat3 / fromQuat round trips', () => {
  const kinds = euler.KINDS;
  const check = (a: Vec3, order: EulerOrder, kind: EulerKind, eps = 1e-9) => {
    const m = euler.toMat3(a, order, kind);
    const back = euler.fromMat3(m, order, kind);
    for (const x of back) expect(Number.isFinite(x)).toBe(true);
    expectClose(euler.toMat3(back, order, kind), m, eps);
    const fromQ = euler.fromQuat(euler.toQuat(a, order, kind), order, kind);
    expectClose(euler.toMat3(fromQ, order, kind), m, eps);
    return back;
  };

  it('random angles: the matrix is reproduced to 1e-14, and in-range angles come back unchanged', () => {
    const r = rng(2);
    for (const order of euler.ORDERS)
      for (const kind of kinds)
        for (let n = 0; n < 200; n++) {
          const proper = euler.isProper(order);
          const a: Vec3 = [(2 * r() - 1) * Math.PI, proper ? r() * Math.PI : (2 * r() - 1) * (Math.PI / 2), (2 * r() - 1) * Math.PI];
          const back = check(a, order, kind, 1e-14);
          if (euler.lockDistance(a, order) > 1e-3) expectClose(back, a, 1e-11);
        }
  });

  it('exactly at gimbal lock and 1e-7 rad from it, for all 12 orders × 2 kinds: matrix to 1e-9 (actually 1e-14)', () => {
    const r = rng(3);
    for (const order of euler.ORDERS)
      for (const kind of kinds) {
        for (const lock of euler.lockAngles(order))
          for (const off of [0, 1e-7, -1e-7, 1e-12, -1e-12])
            for (let n = 0; n < 20; n++) {
              const a: Vec3 = [(2 * r() - 1) * Math.PI, lock + off, (2 * r() - 1) * Math.PI];
              check(a, order, kind, 1e-14);
            }
        // exactly locked: the first angle (second for 'fixed') is set to 0, the other carries the sum
        const lock = euler.lockAngles(order)[1];
        const back = euler.fromMat3(euler.toMat3([0.5, lock, 0.25], order, kind), order, kind);
        expect(back[kind === 'euler' ? 0 : 2]).toBe(0);
      }
  });

  it('angles stay in the documented ranges', () => {
    const r = rng(4);
    for (const order of euler.ORDERS)
      for (const kind of kinds)
        for (let n = 0; n < 200; n++) {
          const a: Vec3 = [(2 * r() - 1) * 10, (2 * r() - 1) * 10, (2 * r() - 1) * 10];
          const back = check(a, order, kind, 1e-13);
          expect(Math.abs(back[0])).toBeLessThanOrEqual(Math.PI);
          expect(Math.abs(back[2])).toBeLessThanOrEqual(Math.PI);
          if (euler.isProper(order)) {
            expect(back[1]).toBeGreaterThanOrEqual(0);
            expect(back[1]).toBeLessThanOrEqual(Math.PI);
          } else expect(Math.abs(back[1])).toBeLessThanOrEqual(Math.PI / 2);
        }
  });

  it('fromQuat(q) gives a rotation equal to q', () => {
    const r = rng(5);
    for (const order of euler.ORDERS)
      for (const kind of kinds)
        for (let n = 0; n < 50; n++) {
          const q = quat.fromAxisAngle([r() - 0.5, r() - 0.5, r() - 0.5], 6 * r());
          expectSameRotation(euler.toQuat(euler.fromQuat(q, order, kind), order, kind), q, 1e-13);
        }
  });
});
