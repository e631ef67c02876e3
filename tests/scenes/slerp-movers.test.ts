import { describe, expect, it } from 'vitest';
import { Quaternion, Vector3 } from 'three';
import { A_Q, C_Q, MODES, slerpMoversModel, type SlerpState } from '../../src/scenes/slerp-movers/logic';
import { DIGITS, note, values } from '../../src/scenes/slerp-movers/text';
import { fmt } from '../../src/scenes/kit/format';
import { mat4, quat } from '../../src/math';

const st = (t: number, over: Partial<SlerpState> = {}): SlerpState => ({ t, mode: 'slerp', flip: true, negate: false, ...over });
const close = (q: { w: number; x: number; y: number; z: number }, e: { w: number; x: number; y: number; z: number }, d = 12) => {
  expect(q.w).toBeCloseTo(e.w, d);
  expect(q.x).toBeCloseTo(e.x, d);
  expect(q.y).toBeCloseTo(e.y, d);
  expect(q.z).toBeCloseTo(e.z, d);
};
const c8 = Math.cos(Math.PI / 8),
  s8 = Math.sin(Math.PI / 8);

describe("slerp-movers scene model: the slides' initial values", () => {
  it('A = −45° about x at (0, 1.5, 0); C = 45° about (1, 1, 0) at (0, 10.5, 0)', () => {
    close(A_Q, { w: c8, x: -s8, y: 0, z: 0 });
    close(C_Q, { w: c8, x: s8 / Math.SQRT2, y: s8 / Math.SQRT2, z: 0 });
    const m = slerpMoversModel(st(0.5));
    expect(mat4.getTranslation(m.aMatrix)).toEqual([0, 1.5, 0]);
    expect(mat4.getTranslation(m.cMatrix)).toEqual([0, 10.5, 0]);
  });
  it('v = 0: B = A exactly (orientation and position)', () => {
    const m = slerpMoversModel(st(0));
    close(m.bQuat!, A_Q, 15);
    expect(m.bPos).toEqual([0, 1.5, 0]);
    expect(mat4.approxEqual(m.bMatrix, m.aMatrix, 1e-15)).toBe(true);
  });
  it('v = 1: B = C; v = 0.5: B halfway, (0.988, −0.060, 0.145, 0) at (0, 6, 0)', () => {
    const m1 = slerpMoversModel(st(1));
    close(m1.bQuat!, C_Q);
    expect(m1.bPos[1]).toBeCloseTo(10.5, 12);
    const m = slerpMoversModel(st(0.5));
    expect(m.bPos).toEqual([0, 6, 0]);
    expect(m.bQuat!.w).toBeCloseTo(0.98767, 5);
    expect(m.bQuat!.x).toBeCloseTo(-0.05991, 5);
    expect(m.bQuat!.y).toBeCloseTo(0.14464, 5);
    expect(m.bQuat!.z).toBeCloseTo(0, 12);
    // Half the way in angle: A→B = B→C = 41.4°.
    expect(m.fromADeg).toBeCloseTo(m.pathDeg / 2, 9);
    expect(m.pathDeg).toBeCloseTo(82.8192, 4);
  });
  it('agrees with three.js Quaternion.slerpQuaternions over v', () => {
    const a = new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), -Math.PI / 4);
    const c = new Quaternion().setFromAxisAngle(new Vector3(1, 1, 0).normalize(), Math.PI / 4);
    for (const t of [0, 0.1, 0.25, 0.5, 0.8, 1]) {
      const e = new Quaternion().slerpQuaternions(a, c, t);
      close(slerpMoversModel(st(t)).bQuat!, e);
    }
  });
  it('A·C = 0.75 > 0 for the slide values, so dropping the flip changes nothing there', () => {
    const m = slerpMoversModel(st(0.5, { flip: false }));
    expect(m.dot).toBeCloseTo(0.75, 14);
    expect(m.flipped).toBe(false);
    close(m.bQuat!, slerpMoversModel(st(0.5)).bQuat!);
  });
  it('with −C (A·(−C) = −0.75): the flip takes the short way (82.8°), without it the long way (277.2°)', () => {
    const short = slerpMoversModel(st(0.5, { negate: true }));
    expect(short.dot).toBeCloseTo(-0.75, 14);
    expect(short.flipped).toBe(true);
    expect(quat.approxEqualRotation(short.bQuat!, slerpMoversModel(st(0.5)).bQuat!)).toBe(true);
    const long = slerpMoversModel(st(0.5, { negate: true, flip: false }));
    expect(long.longWay).toBe(true);
    expect(long.pathDeg).toBeCloseTo(360 - 82.8192, 4);
    expect(long.travelledDeg).toBeCloseTo(long.pathDeg / 2, 9);
    // Halfway along the long way is 180° away from the short-way B.
    expect(long.vsSlerpDeg).toBeCloseTo(180, 6);
    // Both still end on C's orientation.
    expect(quat.approxEqualRotation(slerpMoversModel(st(1, { negate: true, flip: false })).bQuat!, C_Q)).toBe(true);
  });
  it('matrix-lerp is not a rotation at v = 0.5: det 0.5625, shrunk and skewed columns', () => {
    const m = slerpMoversModel(st(0.5, { mode: 'matrix-lerp' }));
    expect(m.isRotation).toBe(false);
    expect(m.det).toBeCloseTo(0.5625, 12);
    expect(m.columnLengths[0]).toBeLessThan(1);
    expect(m.xyAngleDeg).toBeLessThan(89);
    expect(slerpMoversModel(st(0, { mode: 'matrix-lerp' })).isRotation).toBe(true);
  });
  it('nlerp stays on the slerp path but not at constant speed; euler-lerp leaves it', () => {
    const n = slerpMoversModel(st(0.25, { mode: 'nlerp' }));
    expect(n.isRotation).toBe(true);
    expect(n.vsSlerpDeg).toBeGreaterThan(0.01);
    expect(slerpMoversModel(st(0.5, { mode: 'nlerp' })).vsSlerpDeg).toBeCloseTo(0, 9); // symmetric midpoint
    const e = slerpMoversModel(st(0.5, { mode: 'euler-lerp' }));
    expect(e.isRotation).toBe(true);
    expect(e.vsSlerpDeg).toBeGreaterThan(1);
    e.eulerA.forEach((v, i) => expect(v).toBeCloseTo([-45, 0, 0][i], 9));
  });
  it('every mode is finite, hits A at 0 and C at 1, and clamps t', () => {
    for (const mode of MODES)
      for (const flip of [true, false])
        for (const negate of [true, false]) {
          const m0 = slerpMoversModel({ t: 0, mode, flip, negate });
          const m1 = slerpMoversModel({ t: 1, mode, flip, negate });
          expect(mat4.approxEqual(m0.bMatrix, m0.aMatrix, 1e-9)).toBe(true);
          expect(mat4.approxEqual(m1.bMatrix, m1.cMatrix, 1e-9)).toBe(true);
          slerpMoversModel({ t: NaN, mode, flip, negate }).bMatrix.forEach((v) => expect(Number.isFinite(v)).toBe(true));
        }
    expect(slerpMoversModel(st(7)).t).toBe(1);
  });
});

describe('slerp-movers readout text: inline TeX and one DIGITS', () => {
  it('the note writes A·C as TeX with the readout’s DIGITS (3): "$A \\cdot C = 0.750 \\geq 0$" (slerp view, t = 0.5)', () => {
    expect(DIGITS).toBe(3);
    const s = st(0.5);
    const m = slerpMoversModel(s);
    expect(fmt(m.dot, DIGITS)).toBe('0.750');
    expect(note(s, m)).toMatch(/^\$A \\cdot C = 0\.750 \\geq 0\$: /);
    expect(note(s, m)).not.toMatch(/[·≥]/);
    const far = st(0.5, { negate: true, flip: false });
    expect(note(far, slerpMoversModel(far))).toMatch(/^\$A \\cdot \(-C\) = −0\.750 < 0\$ 인데 뒤집지 않음/);
  });

  it('matrix lerp: det M_B is the same number in the values line and in the note', () => {
    const s = st(0.5, { mode: 'matrix-lerp' });
    const m = slerpMoversModel(s);
    expect(m.isRotation).toBe(false);
    const det = fmt(m.det, DIGITS);
    expect(det).toMatch(/^\d\.\d{3}$/);
    expect(values(s, m)).toContain(`\\det M_B = ${det},`);
    expect(note(s, m)).toContain(`$\\det = ${det} \\neq 1$`);
    expect(values(s, m)).toContain('t = 0.5:');
  });
});
