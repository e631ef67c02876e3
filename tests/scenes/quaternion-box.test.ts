import { describe, expect, it } from 'vitest';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { BOX_POSITION, P, negatedAngle, quaternionBoxModel } from '../../src/scenes/quaternion-box/logic';
import { boxLabels, boxLines, DIGITS } from '../../src/scenes/quaternion-box/text';

const close = (a: readonly number[], b: readonly number[], digits = 12) => a.forEach((x, i) => expect(x).toBeCloseTo(b[i], digits));
const q4 = (q: { w: number; x: number; y: number; z: number }) => [q.w, q.x, q.y, q.z];

describe('quaternion-box scene model', () => {
  it('z 90° → (√2/2, 0, 0, √2/2); upper-left 2×2 = [[0, −1], [1, 0]] (@slide quat-z-90)', () => {
    const m = quaternionBoxModel({ angle: 90, axis: [0, 0, 1], negate: false });
    close(q4(m.q), [Math.SQRT1_2, 0, 0, Math.SQRT1_2]);
    close([m.m[0], m.m[1], m.m[4], m.m[5]], [0, -1, 1, 0]);
    close([m.m[3], m.m[7], m.m[11], m.m[15]], [...BOX_POSITION, 1]);
    close(m.pRot, [-2.5, 2.5, 0]);
  });

  it('Y 45° → (0.924, 0, 0.383, 0); Y 60° → (√3/2, 0, 1/2, 0) (@slide quat-y-45-result, quat-y-60)', () => {
    close(q4(quaternionBoxModel({ angle: 45, axis: [0, 1, 0], negate: false }).q), [Math.cos(Math.PI / 8), 0, Math.sin(Math.PI / 8), 0]);
    expect(quaternionBoxModel({ angle: 45, axis: [0, 1, 0], negate: false }).q.w).toBeCloseTo(0.924, 3);
    close(q4(quaternionBoxModel({ angle: 60, axis: [0, 1, 0], negate: false }).q), [Math.sqrt(3) / 2, 0, 0.5, 0]);
    // Axis (0, 2, 0) is normalized (the slide's question "축을 (0, 2, 0) 으로 주면?").
    close(q4(quaternionBoxModel({ angle: 60, axis: [0, 2, 0], negate: false }).q), [Math.sqrt(3) / 2, 0, 0.5, 0]);
  });

  it('120° about z and its negation give one matrix and one p′ (@slide quat-negation)', () => {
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

describe('quaternion-box text', () => {
  const box = (angle: number, negate: boolean) => {
    const s = { angle, axis: [0, 0, 1] as [number, number, number], negate };
    return { s, m: quaternionBoxModel(s) };
  };

  it('−q is the rotation by φ about −r̂: φ = 360° − θ, or −360° − θ for θ < 0 (in the slider range, against three.js)', () => {
    expect(negatedAngle(120)).toBe(240);
    expect(negatedAngle(-90)).toBe(-270);
    expect(negatedAngle(0)).toBe(360);
    for (let theta = -360; theta <= 360; theta += 15) {
      const { m } = box(theta, true);
      expect(Math.abs(m.negAngle)).toBeLessThanOrEqual(360);
      const t = new Quaternion().setFromAxisAngle(new Vector3(0, 0, -1), (m.negAngle * Math.PI) / 180);
      close(q4(m.shown), [t.w, t.x, t.y, t.z], 12);
    }
  });

  it('in −q mode the labels and the caption speak of −q: p′ = (−q) p (−q)⁻¹, and −270° (not 450°) for θ = −90°', () => {
    const { s, m } = box(-90, true);
    const labels = boxLabels(m, s);
    expect(labels.turned).toBe('p′ = (−q) p (−q)⁻¹');
    expect(labels.axis).toMatch(/^−r̂, [−-]270°$/);
    const caption = boxLines(m, s)[0].caption;
    expect(caption).toContain('$\\phi = -2\\pi - \\theta$');
    expect(caption).toMatch(/[−-]270°/);
    expect(caption).not.toContain('450');
    expect(boxLines(m, s)[2].tex).toContain("p' = (-q)\\,p\\,(-q)^{-1}");
    const plus = box(90, false);
    expect(boxLabels(plus.m, plus.s)).toEqual({ axis: 'r̂, 90°', turned: 'p′ = q p q⁻¹', p: true });
  });

  it('labels and readout agree on angles and digits (θ = 45°: label "r̂, 45°", caption θ/2 = 22.5°); captions in TeX, p from the model', () => {
    expect(DIGITS).toBe(3);
    const { s, m } = box(45, false);
    expect(boxLabels(m, s).axis).toBe('r̂, 45°');
    const [q, mat, p] = boxLines(m, s);
    expect(q.caption).toBe(
      '$q = (\\cos\\frac{\\theta}{2}, \\sin\\frac{\\theta}{2}\\,\\hat r)$, $\\frac{\\theta}{2} = 22.5^\\circ$, $\\hat r = (0,\\ 0,\\ 1)$',
    );
    expect(q.tex).toBe('q = (w, x, y, z) = (0.924,\\ 0,\\ 0,\\ 0.383)');
    expect(mat.caption).toBe('$M =$ setOrientationAndPos($q$, $(0,\\ 3,\\ 0)$) $= [R_q \\mid \\text{위치}]$');
    expect(p.caption).toBe(`$p = (${m.p.join(',\\ ')})$: 박스와 함께 돎`);
    expect(p.caption).toBe('$p = (2.5,\\ 2.5,\\ 0)$: 박스와 함께 돎');
  });
});

describe('quaternion-box degenerate inputs', () => {
  it('a zero axis is "회전 없음 (축이 정의되지 않음)": no q = (cos θ/2, sin θ/2·r̂) filled with r̂ = 0, for q and −q', () => {
    for (const negate of [false, true]) {
      const s = { angle: 90, axis: [0, 0, 0] as [number, number, number], negate };
      const m = quaternionBoxModel(s);
      const line = boxLines(m, s)[0];
      expect(line.caption).toContain('회전 없음 (축이 정의되지 않음)');
      expect(line.caption).not.toContain('θ/2');
      expect(line.tex).toBe(`${negate ? '-q' : 'q'} = (w, x, y, z) = (${negate ? '−1' : '1'},\\ 0,\\ 0,\\ 0)`);
    }
  });

  it('where p′ = p (θ = 0, 360°, a zero axis) one label says p′ = … = p and p has none', () => {
    const cases = [
      { angle: 0, axis: [0, 1, 0], negate: false },
      { angle: 360, axis: [0, 1, 0], negate: true },
      { angle: 90, axis: [0, 0, 0], negate: false },
    ] as const;
    for (const c of cases) {
      const s = { ...c, axis: [...c.axis] as [number, number, number] };
      const l = boxLabels(quaternionBoxModel(s), s);
      expect(l.p).toBe(false);
      expect(l.turned).toMatch(/ = p$/);
    }
  });
});
