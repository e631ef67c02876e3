import { describe, expect, it } from 'vitest';
import { Quaternion, Vector3 } from 'three';
import { composeModel, Q_X, Q_X_Q_Y, Q_Y, Q_Y_Q_X, CENTER } from '../../src/scenes/quaternion-compose/logic';
import { mat4, quat } from '../../src/math';

const close = (q: { w: number; x: number; y: number; z: number }, w: number, x: number, y: number, z: number, d = 12) => {
  expect(q.w).toBeCloseTo(w, d);
  expect(q.x).toBeCloseTo(x, d);
  expect(q.y).toBeCloseTo(y, d);
  expect(q.z).toBeCloseTo(z, d);
};
const c = Math.cos(Math.PI / 8),
  s = Math.sin(Math.PI / 8),
  h = Math.SQRT1_2;

describe('quaternion-compose scene model', () => {
  it("builds the slide's two quaternions: q_y = Y 45°, q_x = X 90°", () => {
    close(Q_Y, c, 0, s, 0);
    close(Q_X, h, h, 0, 0);
  });
  it('step 2: q_x q_y ≈ (0.653, 0.653, 0.271, 0.271) against q_y q_x ≈ (0.653, 0.653, 0.271, −0.271)', () => {
    const m = composeModel(2);
    close(m.yThenX.q, h * c, h * c, h * s, h * s);
    close(m.xThenY.q, h * c, h * c, h * s, -h * s);
    expect(m.yThenX.q.w).toBeCloseTo(0.653, 3);
    expect(m.yThenX.q.y).toBeCloseTo(0.271, 3);
    expect(quat.approxEqual(m.yThenX.q, Q_X_Q_Y)).toBe(true);
    expect(quat.approxEqual(m.xThenY.q, Q_Y_Q_X)).toBe(true);
    // They differ (not even ±): the angle between them is 2·acos(0.8536) ≈ 62.8°.
    expect(quat.approxEqualRotation(m.yThenX.q, m.xThenY.q, 1e-3)).toBe(false);
    expect(m.same).toBe(false);
    expect(m.differenceDeg).toBeCloseTo(62.7994, 3);
  });
  it('agrees with three.js multiplyQuaternions (a·b applies b first)', () => {
    const tx = new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), Math.PI / 2);
    const ty = new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), Math.PI / 4);
    const yx = new Quaternion().multiplyQuaternions(tx, ty);
    close(composeModel(2).yThenX.q, yx.w, yx.x, yx.y, yx.z);
    const xy = new Quaternion().multiplyQuaternions(ty, tx);
    close(composeModel(2).xThenY.q, xy.w, xy.x, xy.y, xy.z);
  });
  it('step 0 is the identity on both sides, step 1 only the first rotation', () => {
    const m0 = composeModel(0);
    close(m0.yThenX.q, 1, 0, 0, 0);
    close(m0.xThenY.q, 1, 0, 0, 0);
    expect(m0.same).toBe(true);
    expect(m0.yThenX.active).toBeNull();
    const m1 = composeModel(1);
    close(m1.yThenX.q, c, 0, s, 0);
    close(m1.xThenY.q, h, h, 0, 0);
    expect(m1.yThenX.active?.axis).toBe('y');
    expect(m1.xThenY.active?.axis).toBe('x');
  });
  it("moves the box's own x axis: Y then X sends it to (0.707, 0.707, 0); X then Y to (0.707, 0, −0.707)", () => {
    const m = composeModel(2);
    const a = mat4.transformDirection(m.yThenX.matrix, [1, 0, 0]);
    const b = mat4.transformDirection(m.xThenY.matrix, [1, 0, 0]);
    [h, h, 0].forEach((v, i) => expect(a[i]).toBeCloseTo(v, 12));
    [h, 0, -h].forEach((v, i) => expect(b[i]).toBeCloseTo(v, 12));
    expect(mat4.getTranslation(m.yThenX.matrix)).toEqual(CENTER);
  });
  it('part-way (play): 1.5 = the full first rotation and half the second, ghost = after the first', () => {
    const m = composeModel(1.5);
    expect(m.yThenX.first.deg).toBe(45);
    expect(m.yThenX.second.deg).toBe(45);
    expect(m.xThenY.second.deg).toBeCloseTo(22.5, 12);
    expect(quat.approxEqual(m.yThenX.before, Q_Y)).toBe(true);
    expect(m.yThenX.active?.axis).toBe('x');
  });
  it('clamps garbage progress to [0, 2] without NaN', () => {
    for (const p of [NaN, -5, 7, Infinity]) {
      const m = composeModel(p);
      expect(Number.isFinite(m.differenceDeg)).toBe(true);
      expect(m.progress).toBeGreaterThanOrEqual(0);
      expect(m.progress).toBeLessThanOrEqual(2);
    }
  });
});
