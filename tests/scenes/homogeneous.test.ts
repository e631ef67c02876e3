import { describe, expect, it } from 'vitest';
import { homogeneousModel } from '../../src/scenes/homogeneous/logic';
import { Matrix4, Quaternion, Vector3, Vector4 } from 'three';

describe('homogeneous scene model', () => {
  it('moves the point (w = 1) and only turns the vector (w = 0)', () => {
    const m = homogeneousModel({ angle: 90, translate: [2, 0, 1] });
    // R_y(90°) sends (2, 0, 0) to (0, 0, −2).
    expect(m.vectorOut[0]).toBeCloseTo(0, 12);
    expect(m.vectorOut[2]).toBeCloseTo(-2, 12);
    expect(m.pointOut[0]).toBeCloseTo(2, 12);
    expect(m.pointOut[1]).toBeCloseTo(0, 12);
    expect(m.pointOut[2]).toBeCloseTo(-1, 12);
  });
  it('agrees with three.js Matrix4 on (x, y, z, 1) and (x, y, z, 0)', () => {
    for (const angle of [-170, -45, 0, 30, 123]) {
      const t: [number, number, number] = [1.5, -0.5, 2.25];
      const m = homogeneousModel({ angle, translate: t });
      const three = new Matrix4().compose(
        new Vector3(...t),
        new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), (angle * Math.PI) / 180),
        new Vector3(1, 1, 1),
      );
      const p = new Vector4(...m.point, 1).applyMatrix4(three);
      const v = new Vector4(...m.vector, 0).applyMatrix4(three);
      [p.x, p.y, p.z].forEach((x, i) => expect(m.pointOut[i]).toBeCloseTo(x, 12));
      [v.x, v.y, v.z].forEach((x, i) => expect(m.vectorOut[i]).toBeCloseTo(x, 12));
      expect(v.w).toBe(0);
    }
  });
});
