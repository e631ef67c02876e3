import { describe, expect, it } from 'vitest';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { rotateAboutPointModel, T } from '../../src/scenes/rotate-about-point/logic';
import { mat4, quat, toRadians } from '../../src/math';

const h = Math.SQRT1_2;
const expectMat = (m: readonly number[], e: readonly number[]) => e.forEach((v, i) => expect(m[i]).toBeCloseTo(v, 12));

describe('rotate-about-point scene model', () => {
  it('m2·m (θ = −45° about y after T(1.5, 0, 1.5)) = R·T: translation column R t = (0, 0, 2.121)', () => {
    const r = rotateAboutPointModel(-45);
    expectMat(r.composed, [h, 0, -h, 0, 0, 1, 0, 0, h, 0, h, 3 * h, 0, 0, 0, 1]);
    expectMat(r.rotatedT, [0, 0, 1.5 * Math.SQRT2]);
    expect(r.rotatedT[2]).toBeCloseTo(2.1213, 4);
  });
  it('"at once" setOrientationAndPos(c, (1.5, 0, 1.5)) = [R | t] = T·R: same R, translation t', () => {
    const r = rotateAboutPointModel(-45);
    expectMat(r.atOnce, [h, 0, -h, 1.5, 0, 1, 0, 0, h, 0, h, 1.5, 0, 0, 0, 1]);
    expectMat(mat4.getMat3(r.atOnce), mat4.getMat3(r.composed));
    expect(r.same).toBe(false);
    // T·R built by hand equals it; R·T does not.
    expectMat(mat4.mul(mat4.translation(T), r.m2), r.atOnce);
    expect(mat4.approxEqual(mat4.mul(r.m2, mat4.translation(T)), r.atOnce)).toBe(false);
  });
  it('the corner edge stays on the rotation axis under R·T, and moves under T·R', () => {
    const r = rotateAboutPointModel(-45);
    expectMat(r.cornerGhost, [0, 0, 0]);
    expectMat(r.cornerComposed, [0, 0, 0]);
    expectMat(r.cornerAtOnce, [1.5, 0, 1.5 - 3 * h]);
    expectMat(r.centerAtOnce, [1.5, 0, 1.5]);
    expectMat(r.centerComposed, [0, 0, 3 * h]);
    // The arc of the centre runs from t to R t on the circle of radius |t| about the y axis.
    expectMat(r.arcComposed[0], T);
    expectMat(r.arcComposed[r.arcComposed.length - 1], r.centerComposed);
    for (const p of r.arcComposed) expect(Math.hypot(p[0], p[2])).toBeCloseTo(1.5 * Math.SQRT2, 12);
    // Under T·R the corner circles the box centre t instead, from the origin to its end.
    expectMat(r.arcAtOnce[0], [0, 0, 0]);
    expectMat(r.arcAtOnce[r.arcAtOnce.length - 1], r.cornerAtOnce);
    for (const p of r.arcAtOnce) expect(Math.hypot(p[0] - 1.5, p[2] - 1.5)).toBeCloseTo(1.5 * Math.SQRT2, 12);
  });
  it('one matrix does it when its position part is R t: setOrientationAndPos(c, R t) = m2·m', () => {
    for (const deg of [-170, -45, 10, 90, 180]) {
      const r = rotateAboutPointModel(deg);
      expectMat(mat4.fromOrientationAndPos(r.q, r.rotatedT), r.composed);
    }
  });
  it('agrees with three.js: makeRotationY(θ)·makeTranslation(t) and compose(t, q, 1)', () => {
    for (const deg of [-135, -45, 30, 120]) {
      const r = rotateAboutPointModel(deg);
      const rt = new Matrix4().makeRotationY(toRadians(deg)).multiply(new Matrix4().makeTranslation(1.5, 0, 1.5));
      expectMat(r.composed, mat4.fromColumnMajor(rt.elements));
      const tr = new Matrix4().compose(
        new Vector3(1.5, 0, 1.5),
        new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), toRadians(deg)),
        new Vector3(1, 1, 1),
      );
      expectMat(r.atOnce, mat4.fromColumnMajor(tr.elements));
    }
  });
  it("cyclone's own setOrientationAndPos writes Rᵀ (turns the other way); the deck uses R", () => {
    const r = rotateAboutPointModel(-45);
    expectMat(mat4.getMat3(r.cycloneAtOnce), mat4.getMat3(mat4.transpose(r.atOnce)));
    expect(mat4.approxEqual(r.cycloneAtOnce, r.atOnce)).toBe(false);
    expectMat(mat4.getMat3(r.cycloneAtOnce), quat.toMat3(quat.conjugate(r.q)));
  });
  it('θ = 0 (and 360): both results coincide; garbage gives a finite identity rotation', () => {
    expect(rotateAboutPointModel(0).same).toBe(true);
    expect(rotateAboutPointModel(360).same).toBe(true);
    const bad = rotateAboutPointModel(NaN);
    expect(bad.same).toBe(true);
    bad.composed.forEach((v) => expect(Number.isFinite(v)).toBe(true));
  });
});
