import { describe, expect, it } from 'vitest';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { BOX_POSITION, P, quaternionBoxModel } from '../../src/scenes/quaternion-box/logic';

const close = (a: readonly number[], b: readonly number[], digits = 12) => a.forEach((x, i) => expect(x).toBeCloseTo(b[i], digits));
const q4 = (q: { w: number; x: number; y: number; z: number }) => [q.w, q.x, q.y, q.z];

describe('quaternion-box scene model', () => {
  it('slide "Example) Creating Rotation Quaternion": z 90° → (√2/2, 0, 0, √2/2); upper-left 2×2 = [[0, −1], [1, 0]]', () => {
    const m = quaternionBoxModel({ angle: 90, axis: [0, 0, 1], negate: false });
    close(q4(m.q), [Math.SQRT1_2, 0, 0, Math.SQRT1_2]);
    close([m.m[0], m.m[1], m.m[4], m.m[5]], [0, -1, 1, 0]);
    close([m.m[3], m.m[7], m.m[11], m.m[15]], [...BOX_POSITION, 1]);
    close(m.pRot, [-2.5, 2.5, 0]);
  });

  it('cyclone slides: Y 45° → (0.924, 0, 0.383, 0); Y 60° → (√3/2, 0, 1/2, 0)', () => {
    close(q4(quaternionBoxModel({ angle: 45, axis: [0, 1, 0], negate: false }).q), [Math.cos(Math.PI / 8), 0, Math.sin(Math.PI / 8), 0]);
    expect(quaternionBoxModel({ angle: 45, axis: [0, 1, 0], negate: false }).q.w).toBeCloseTo(0.924, 3);
    close(q4(quaternionBoxModel({ angle: 60, axis: [0, 1, 0], negate: false }).q), [Math.sqrt(3) / 2, 0, 0.5, 0]);
    // Axis (0, 2, 0) is normalized (the slide's question "축을 (0, 2, 0) 으로 주면?").
    close(q4(quaternionBoxModel({ angle: 60, axis: [0, 2, 0], negate: false }).q), [Math.sqrt(3) / 2, 0, 0.5, 0]);
  });

  it('slide "Negating 사원수": 120° about z and its negation give one matrix and one p′', () => {
    const a = quaternionBoxModel({ angle: 120, axis: [0, 0, 1], negate: false });
    const b = quaternionBoxModel({ angle: 120, axis: [0, 0, 1], negate: true });
    close(q4(b.shown), [-0.5, 0, 0, -Math.sqrt(3) / 2]);
    close(q4(b.q), [0.5, 0, 0, Math.sqrt(3) / 2]);
    close(b.m, a.m, 15);
    close(b.pRot, a.pRot, 14);
    expect(b.negateDifference).toBe(0);
    close(b.mNeg, b.mq, 15);
  });

  it('agrees with three.js (Matrix4.compose, applyQuaternion) and the slide’s closed form (2w² − 1)p + …', () => {
    let s = 11;
    const r = () => ((s = (s * 16807) % 2147483647) / 2147483647) * 2 - 1;
    for (let n = 0; n < 200; n++) {
      const axis: [number, number, number] = [r(), r(), r()];
      const angle = r() * 360;
      const negate = n % 2 === 1;
      const m = quaternionBoxModel({ angle, axis, negate });
      const tq = new Quaternion().setFromAxisAngle(new Vector3(...axis).normalize(), (angle * Math.PI) / 180);
      const e = new Matrix4().compose(new Vector3(...BOX_POSITION), tq, new Vector3(1, 1, 1)).elements;
      for (let row = 0; row < 4; row++) for (let c = 0; c < 4; c++) expect(m.m[row * 4 + c]).toBeCloseTo(e[c * 4 + row], 12);
      const p = new Vector3(...P).applyQuaternion(tq);
      close(m.pRot, [p.x, p.y, p.z], 12);
      close(m.pRotClosedForm, m.pRot, 12);
    }
  });

  it('zero axis: the identity, a Korean note, no NaN', () => {
    const m = quaternionBoxModel({ angle: 90, axis: [0, 0, 0], negate: false });
    close(q4(m.q), [1, 0, 0, 0]);
    close(m.pRot, P);
    expect(m.note).toContain('축의 길이가 0');
    [...m.m, ...m.pRot, ...m.rHat].forEach((x) => expect(Number.isFinite(x)).toBe(true));
  });
});
