import { describe, expect, it } from 'vitest';
import { MathUtils, Matrix3, Vector2 } from 'three';
import { rotation2dModel } from '../../src/scenes/rotation-2d/logic';
import { DIGITS, rotation2dNote, xy } from '../../src/scenes/rotation-2d/text';

describe('rotation-2d scene model', () => {
  it('turns the basis: (1, 0) → (cos θ, sin θ), (0, 1) → (−sin θ, cos θ) (θ = 45°, @slide matrix-2d)', () => {
    const m = rotation2dModel({ theta: 45, x: 1, y: 0 });
    const h = Math.SQRT1_2;
    expect(m.ex[0]).toBeCloseTo(h, 15);
    expect(m.ex[1]).toBeCloseTo(h, 15);
    expect(m.ey[0]).toBeCloseTo(-h, 15);
    expect(m.ey[1]).toBeCloseTo(h, 15);
    // p = (1, 0) lands on x′.
    expect(m.pOut[0]).toBeCloseTo(m.ex[0], 15);
    expect(m.pOut[1]).toBeCloseTo(m.ex[1], 15);
  });

  it('rotates (1, 0.5) by 30° to (0.616, 0.933), and the slide formula agrees with R p', () => {
    const m = rotation2dModel({ theta: 30, x: 1, y: 0.5 });
    const c = Math.cos(Math.PI / 6),
      s = 0.5;
    expect(m.pOut[0]).toBeCloseTo(c - 0.5 * s, 14);
    expect(m.pOut[1]).toBeCloseTo(s + 0.5 * c, 14);
    expect(m.pOut[0]).toBeCloseTo(0.6160254, 6);
    expect(m.pOut[1]).toBeCloseTo(0.9330127, 6);
    expect(m.pFormula[0]).toBeCloseTo(m.pOut[0], 14);
    expect(m.pFormula[1]).toBeCloseTo(m.pOut[1], 14);
    // The slide's question: (1, 0.5) by 90° is (−0.5, 1).
    const q = rotation2dModel({ theta: 90, x: 1, y: 0.5 });
    expect(q.pOut[0]).toBeCloseTo(-0.5, 14);
    expect(q.pOut[1]).toBeCloseTo(1, 14);
  });

  it('R⁻¹ = Rᵀ and RᵀR = I, det R = 1, against three.js Matrix3 and Vector2 for many angles', () => {
    for (let k = 0; k < 200; k++) {
      const theta = -360 + (720 * k) / 199;
      const x = Math.sin(k) * 1.5,
        y = Math.cos(3 * k) * 1.5;
      const m = rotation2dModel({ theta, x, y });
      for (let i = 0; i < 4; i++) {
        expect(m.rt[i]).toBeCloseTo(m.inverse[i], 12);
        expect(m.rtr[i]).toBeCloseTo(i === 0 || i === 3 ? 1 : 0, 12);
      }
      expect(m.det).toBeCloseTo(1, 12);
      expect(m.orthogonal).toBe(true); // the readout then writes RᵀR = I
      const v = new Vector2(x, y).rotateAround(new Vector2(), MathUtils.degToRad(theta));
      expect(m.pOut[0]).toBeCloseTo(v.x, 12);
      expect(m.pOut[1]).toBeCloseTo(v.y, 12);
      const three = new Matrix3().makeRotation(MathUtils.degToRad(theta)); // column-major elements
      expect(m.r[0]).toBeCloseTo(three.elements[0], 12);
      expect(m.r[2]).toBeCloseTo(three.elements[1], 12);
      expect(m.r[1]).toBeCloseTo(three.elements[3], 12);
      expect(m.radius).toBeCloseTo(Math.hypot(m.pOut[0], m.pOut[1]), 12);
    }
  });

  it('p at the origin stays there and is flagged', () => {
    const m = rotation2dModel({ theta: 77, x: 0, y: 0 });
    expect(m.atOrigin).toBe(true);
    expect(m.pOut.every((c) => Math.abs(c) < 1e-15)).toBe(true);
    expect(Number.isFinite(m.pAngle)).toBe(true);
  });
});

describe('rotation-2d caption', () => {
  it('Rp = x x′ + y y′ is inline TeX and puts a negative operand in parentheses: "+ (−1.00)\\,y\'", never "+ −1.00"', () => {
    const s = { theta: 30, x: 0.5, y: -1 };
    expect(rotation2dNote(s, rotation2dModel(s))).toContain("$Rp = 0.50\\,x' + (−1.00)\\,y'$ (점선)");
    const t = { theta: 30, x: -0.5, y: 1 };
    expect(rotation2dNote(t, rotation2dModel(t))).toContain("$Rp = −0.50\\,x' + 1.00\\,y'$ (점선)");
    const o = { theta: 30, x: 0, y: 0 };
    expect(rotation2dNote(o, rotation2dModel(o))).toBe('$p$ 가 원점이면 어떤 $\\theta$ 로 돌려도 그대로 원점입니다.');
  });

  it('labels and the note show p at the same DIGITS (2): the label "p = (0.50, −1.00)" and the note "0.50", "(−1.00)"', () => {
    expect(DIGITS).toBe(2);
    const s = { theta: 30, x: 0.5, y: -1 };
    const m = rotation2dModel(s);
    expect(xy(m.p)).toBe('(0.50, −1.00)');
    expect(xy(m.ex)).toBe('(0.87, 0.50)');
    const note = rotation2dNote(s, m);
    expect(note).toContain('0.50');
    expect(note).toContain('(−1.00)');
  });
});
