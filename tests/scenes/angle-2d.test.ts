import { describe, expect, it } from 'vitest';
import { MathUtils, Vector2 } from 'three';
import { angle2dModel, concatPath, frameAxes } from '../../src/scenes/angle-2d/logic';
import { dragAngleDeg, pickIndex } from '../../src/scenes/kit/2d/drag';
import { fmtAngle } from '../../src/scenes/kit/format';
import { ACCENT } from '../../src/scenes/kit/constants';
import { concatLines, lerpLines, lerpNote, naiveLine } from '../../src/scenes/angle-2d/text';

const base = { theta: 30, phi: 390, t: 0.5, mode: 'lerp' as const, shortest: false };

describe('angle-2d scene model', () => {
  it('concatenation: 30° then 60° is 90°, and 60° then 30° too (@slide angle-concat)', () => {
    const m = angle2dModel({ ...base, mode: 'concat', theta: 30, phi: 60 });
    expect(m.thetaThenPhi).toBeCloseTo(90, 12);
    expect(m.phiThenTheta).toBeCloseTo(90, 12);
    expect(m.concatWrapped).toBeCloseTo(90, 12);
    const big = angle2dModel({ ...base, mode: 'concat', theta: 300, phi: 150 });
    expect(big.thetaThenPhi).toBeCloseTo(450, 12);
    expect(big.concatWrapped).toBeCloseTo(90, 12);
  });

  it('the played path: θ first then φ, and the other order, meet at the end', () => {
    expect(concatPath(30, 60, 0)).toEqual([0, 0]);
    const [a, b] = concatPath(30, 60, 1);
    expect(a).toBeCloseTo(30, 12);
    expect(b).toBeCloseTo(60, 12);
    const [c, d] = concatPath(30, 60, 2);
    expect(c).toBeCloseTo(90, 12);
    expect(d).toBeCloseTo(90, 12);
    const [e] = concatPath(30, 60, 1.5);
    expect(e).toBeCloseTo(60, 12);
  });

  it('lerp from 30° to 90° at t = 0.5 is 60° (@slide angle-lerp-setup), all three ways agree', () => {
    const m = angle2dModel({ ...base, phi: 90 });
    expect(m.naive).toBeCloseTo(60, 12);
    expect(m.wrapped).toBeCloseTo(60, 12);
    expect(m.shortest).toBeCloseTo(60, 12);
    expect(m.wrapChanges).toBe(false);
    expect(m.sameOrientation).toBe(false);
  });

  it('30° → 390°: the naive lerp is at 210° at t = 0.5 and a whole turn at t = 1; wrapped and shortest stay at 30°', () => {
    const m = angle2dModel(base);
    expect(m.naive).toBeCloseTo(210, 12);
    expect(m.wrapFrom).toBeCloseTo(30, 12);
    expect(m.wrapTo).toBeCloseTo(30, 10);
    expect(m.wrapped).toBeCloseTo(30, 10);
    expect(m.shortest).toBeCloseTo(30, 10);
    expect(m.sameOrientation).toBe(true);
    expect(m.wrapChanges).toBe(true);
    expect(angle2dModel({ ...base, t: 1 }).naive - 30).toBeCloseTo(360, 12);
    // three.js as the oracle for the naive lerp and the wrap.
    for (const t of [0, 0.1, 0.25, 0.5, 0.9, 1]) {
      const mt = angle2dModel({ ...base, theta: -330, phi: 390, t });
      expect(mt.naive).toBeCloseTo(MathUtils.lerp(-330, 390, t), 10);
      expect(mt.wrapFrom).toBeCloseTo(MathUtils.euclideanModulo(-330, 360), 10);
    }
  });

  it('350° → 10°: [0, 360) still goes the long way (180° at t = 0.5), the shortest way is 0°/360°', () => {
    const m = angle2dModel({ ...base, theta: 350, phi: 10 });
    expect(m.wrapped).toBeCloseTo(180, 12);
    expect(m.delta).toBeCloseTo(20, 10);
    expect(m.shortest).toBeCloseTo(360, 10);
  });

  it('the frame axes are the columns of R(θ): x = (cos θ, sin θ), y = (−sin θ, cos θ)', () => {
    const f = frameAxes(30);
    const x = new Vector2(1, 0).rotateAround(new Vector2(), MathUtils.degToRad(30));
    const y = new Vector2(0, 1).rotateAround(new Vector2(), MathUtils.degToRad(30));
    expect(f.x[0]).toBeCloseTo(x.x, 12);
    expect(f.x[1]).toBeCloseTo(x.y, 12);
    expect(f.y[0]).toBeCloseTo(y.x, 12);
    expect(f.y[1]).toBeCloseTo(y.y, 12);
  });

  it('dragging round accumulates whole turns and clamps; the origin keeps the angle', () => {
    expect(dragAngleDeg(350, Math.cos(MathUtils.degToRad(10)), Math.sin(MathUtils.degToRad(10)))).toBeCloseTo(370, 10);
    // From 30° the pointer at 180.006° (= −179.994°) is 150° ahead, not 210° behind.
    expect(dragAngleDeg(30, -1, -0.0001)).toBeCloseTo(180.00573, 4);
    expect(dragAngleDeg(710, 1, 0.5, -720, 720)).toBe(720);
    expect(dragAngleDeg(42, 0, 0)).toBe(42);
  });

  it('labels never show −0 or NaN', () => {
    expect(fmtAngle(-0.001)).toBe('0°');
    expect(fmtAngle(33.75)).toBe('33.75°');
    expect(fmtAngle(22.5)).toBe('22.5°');
    expect(fmtAngle(NaN)).toBe('—');
  });
});

describe('angle-2d shortest way between opposite angles', () => {
  it('Δ = +180° (counter-clockwise, in (−180°, 180°] as the readout says) for every θ, φ = θ ± 180° (± 360° k) on the sliders', () => {
    const wrong: string[] = [];
    for (let theta = -720; theta <= 720; theta++) {
      for (const d of [-540, -180, 180, 540]) {
        const phi = theta + d;
        if (phi < -720 || phi > 720) continue;
        const m = angle2dModel({ ...base, theta, phi, shortest: true });
        if (m.delta !== 180 || Math.abs(m.shortest - (theta + 90)) > 1e-9) wrong.push(`${theta}→${phi}: Δ = ${m.delta}`);
      }
    }
    expect(wrong).toEqual([]);
  });
});

describe('picking drag handles drawn on one spot (slide 12: φ = 0 puts the end frame on the θ knob)', () => {
  // Pixel positions in the angle-2d order: θ knob, φ knob (disabled at φ = 0), end frame.
  const onTheta = [[200, 100], null, [200, 100]];
  it('a press takes the first handle of the stack (θ, the one the slide talks about), not the last', () => {
    expect(pickIndex(onTheta, 203, 102, 16)).toEqual({ index: 0, size: 2 });
  });
  it('a click on the stack makes the next press take the next handle, round and round', () => {
    expect(pickIndex(onTheta, 200, 100, 16, 0).index).toBe(2);
    expect(pickIndex(onTheta, 200, 100, 16, 2).index).toBe(0);
  });
  it('apart, the nearest handle wins; a click elsewhere does not cycle; out of reach or disabled is none', () => {
    const apart = [
      [200, 100],
      [260, 100],
      [212, 100],
    ];
    expect(pickIndex(apart, 209, 100, 16).index).toBe(2);
    expect(pickIndex(apart, 209, 100, 16, 1).index).toBe(2);
    expect(pickIndex(apart, 100, 100, 16)).toEqual({ index: -1, size: 0 });
    expect(pickIndex([null, null], 200, 100, 16).index).toBe(-1);
    // Equally near but not on one spot: the first in the list.
    expect(
      pickIndex(
        [
          [190, 100],
          [210, 100],
        ],
        200,
        100,
        16,
      ),
    ).toEqual({ index: 0, size: 1 });
  });
});

describe('angle-2d captions say exactly what the numbers are', () => {
  const concat = (theta: number, phi: number) => concatLines({ theta, phi }, angle2dModel({ ...base, mode: 'concat', theta, phi }));

  it('θ + φ = −720° is ≡ 0°, never ≡ 360° (the range is [0°, 360°))', () => {
    // −719° − 1°: −4π − 4e−16 rad after the degree → radian round trip
    expect(angle2dModel({ ...base, theta: -719, phi: -1 }).concatWrapped).toBe(0);
    expect(concat(-719, -1)[0]).toBe('\\theta + \\phi = -719^\\circ + (-1^\\circ) = -720^\\circ \\equiv 0^\\circ'.replace(/-/g, '−'));
    expect(concat(-360, -360)[0]).toMatch(/= −720\^\\circ \\equiv 0\^\\circ$/);
    expect(concat(-719, 359)[0]).toMatch(/= −360\^\\circ \\equiv 0\^\\circ$/);
    for (let theta = -720; theta <= 720; theta += 7)
      for (const phi of [-720, -361, -1, 0, 359, 720]) expect(concat(theta, phi)[0]).not.toContain('\\equiv 360');
  });

  it('a sum of 359.99999999999994° (shown as 360°) is ≡ 0°; a sum in [0°, 360°) has no ≡', () => {
    const m = angle2dModel({ ...base, mode: 'concat', theta: -354, phi: 714 });
    expect(m.thetaThenPhi).toBeLessThan(360); // 359.99999999999994
    expect(m.concatWrapped).toBe(0);
    expect(concat(-354, 714)[0]).toMatch(/= 360\^\\circ \\equiv 0\^\\circ$/);
    expect(concat(30, 60)[0]).toBe('\\theta + \\phi = 30^\\circ + 60^\\circ = 90^\\circ');
    expect(concat(300, 150)[0]).toMatch(/= 450\^\\circ \\equiv 90\^\\circ$/);
    expect(concat(30, -90)[0]).toBe('\\theta + \\phi = 30^\\circ + (−90^\\circ) = −60^\\circ \\equiv 300^\\circ');
  });

  it('the substituted weights add up: 0.885·30° + 0.115·240° = 54.15° (not 0.88·30° + 0.12·240°)', () => {
    const line = (t: number, theta = 30, phi = 240) => naiveLine({ theta, phi, t }, angle2dModel({ ...base, theta, phi, t }));
    expect(line(0.115)).toBe(`(1-t)\\theta + t\\phi = 0.885\\cdot 30^\\circ + 0.115\\cdot 240^\\circ = \\color{${ACCENT}}{54.15^\\circ}`);
    expect(0.885 * 30 + 0.115 * 240).toBeCloseTo(54.15, 12);
    expect(line(0.5, 30, 390)).toBe(`(1-t)\\theta + t\\phi = 0.5\\cdot 30^\\circ + 0.5\\cdot 390^\\circ = \\color{${ACCENT}}{210^\\circ}`);
    // A play's t = 0.1234: 0.8766·30° + 0.1234·240° = 55.914°, shown rounded: ≈.
    expect(line(0.1234)).toContain('0.8766\\cdot 30^\\circ + 0.1234\\cdot 240^\\circ \\approx');
    expect(line(0.1234)).toContain('{55.91^\\circ}');
    expect(line(0, -30, 90)).toBe(`(1-t)\\theta + t\\phi = 1\\cdot (−30^\\circ) + 0\\cdot 90^\\circ = \\color{${ACCENT}}{−30^\\circ}`);
  });

  it('the whole lerp readout at the slide’s 30° → 390°, t = 0.5', () => {
    const s = { ...base };
    const [a, b, c] = lerpLines(s, angle2dModel(s));
    expect(a).toContain('= \\color');
    expect(b).toContain('30^\\circ \\to 30^\\circ');
    expect(c).toBeNull();
    expect(lerpNote(s, angle2dModel(s))).toBe('30° 와 390° 는 같은 orientation 인데, lerp 는 360° 를 돕니다 (재생해 보세요).');
  });
});
