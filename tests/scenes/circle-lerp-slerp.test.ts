import { describe, expect, it } from 'vitest';
import { MathUtils, Vector2 } from 'three';
import { circleModel, runsOf, tOnArc, tOnChord } from '../../src/scenes/circle-lerp-slerp/logic';
import { fmt } from '../../src/scenes/kit/format';
import { SCENES } from '../../src/scenes/catalog';
import { paramsFromQuery, queryFromParams } from '../../src/scenes/url-state';
import { lengthsLine } from '../../src/scenes/circle-lerp-slerp/text';
import { DIGITS, frameLabel, lengthLabel, lerpNote, printedNote, stepsText } from '../../src/scenes/circle-lerp-slerp/text';

const slide = { a0: -45, a1: 90, t: 0.5, n: 4, mode: 'lerp' as const };
const deg = (v: Vector2) => MathUtils.radToDeg(Math.atan2(v.y, v.x));

describe('circle-lerp-slerp scene model', () => {
  it('lerp of R(−45°) and R(90°) at t = 0.5: the basis shrinks to cos 67.5° = 0.383, still at right angles', () => {
    const m = circleModel(slide);
    expect(m.lenX).toBeCloseTo(Math.cos(MathUtils.degToRad(67.5)), 12);
    expect(m.lenX).toBeCloseTo(0.3826834, 6);
    expect(m.lenY).toBeCloseTo(m.lenX, 12);
    expect(m.angleXY).toBeCloseTo(90, 10);
    expect(m.dirX).toBeCloseTo(22.5, 10);
    expect(m.mt[0]).toBeCloseTo(0.5 * Math.SQRT1_2, 12);
    expect(m.mt[2]).toBeCloseTo(0.5 - 0.5 * Math.SQRT1_2, 12);
    // The slide's 0.5·I + 0.5·R90 example: length √0.5.
    const e = circleModel({ ...slide, a0: 0, a1: 90 });
    expect(e.lenX).toBeCloseTo(Math.SQRT1_2, 12);
    expect(e.mt.map((x) => Math.round(x * 1e12) / 1e12)).toEqual([0.5, -0.5, 0.5, 0.5]);
  });

  it('the chord cut into 4 equal parts gives unequal angles 17.14°, 50.36°, 50.36°, 17.14° (three.js Vector2 lerp as oracle)', () => {
    const m = circleModel({ ...slide, mode: 'chord' });
    const expected = [17.13927, 50.36073, 50.36073, 17.13927];
    m.chordParts.forEach((p, k) => expect(p).toBeCloseTo(expected[k], 4));
    const a = new Vector2(Math.SQRT1_2, -Math.SQRT1_2),
      b = new Vector2(0, 1);
    for (let k = 0; k <= 4; k++) {
      const v = a.clone().lerp(b, k / 4);
      expect(m.chord[k][0]).toBeCloseTo(v.x, 12);
      expect(m.chord[k][1]).toBeCloseTo(v.y, 12);
    }
    expect(m.chordParts.reduce((s, x) => s + x, 0)).toBeCloseTo(135, 10);
  });

  it('slerp cuts the arc into equal angles 135°/4 = 33.75°, for every n', () => {
    for (let n = 2; n <= 12; n++) {
      const m = circleModel({ ...slide, n, mode: 'slerp' });
      expect(m.arcParts).toHaveLength(n);
      m.arcParts.forEach((p) => expect(p).toBeCloseTo(135 / n, 10));
      m.arc.forEach((p, k) => expect(deg(new Vector2(p[0], p[1]))).toBeCloseTo(-45 + (135 * k) / n, 10));
    }
  });

  it('the SLERP steps: M1 M0⁻¹ = R(135°), θ = atan2(M10, M00) = 135°, the printed atan2(M01, M00) = −135°, result R(22.5°)', () => {
    const m = circleModel({ ...slide, mode: 'steps' });
    expect(m.diff[0]).toBeCloseTo(-Math.SQRT1_2, 12);
    expect(m.diff[2]).toBeCloseTo(Math.SQRT1_2, 12);
    expect(m.theta).toBeCloseTo(135, 10);
    expect(m.thetaPrinted).toBeCloseTo(-135, 10);
    const r = MathUtils.degToRad(22.5);
    expect(m.result[0]).toBeCloseTo(Math.cos(r), 12);
    expect(m.result[2]).toBeCloseTo(Math.sin(r), 12);
    m.result.forEach((x, i) => expect(x).toBeCloseTo(m.slerp[i], 12));
    expect(m.slerpTurn).toBeCloseTo(67.5, 10);
  });

  it('normalized chord point vs slerp: equal at t = 0.5, the chord ahead of the arc after (angle against t)', () => {
    const m = circleModel({ ...slide, t: 0.5 });
    expect(m.chordTurn).toBeCloseTo(67.5, 10);
    const late = circleModel({ ...slide, t: 0.7 });
    expect(late.chordTurn).toBeGreaterThan(late.slerpTurn);
    const early = circleModel({ ...slide, t: 0.2 });
    expect(early.chordTurn).toBeLessThan(early.slerpTurn);
  });

  it('degenerate frames: opposite (lerp collapses to 0 at t = 0.5) and equal frames stay finite', () => {
    const o = circleModel({ ...slide, a0: 0, a1: 180 });
    expect(o.collapsed).toBe(true);
    expect(o.opposite).toBe(true);
    expect(Number.isFinite(o.chordTurn) && Number.isFinite(o.dirX)).toBe(true);
    expect(o.angleXY).toBeNull(); // zero axes have no angle between them (defined, never NaN)
    const same = circleModel({ ...slide, a0: 30, a1: 30, mode: 'chord' });
    expect(same.theta).toBe(0);
    same.chordParts.forEach((p) => expect(p).toBeCloseTo(0, 12));
    same.arcParts.forEach((p) => expect(Number.isFinite(p)).toBe(true));
    expect(tOnArc(same, 1, 1)).toBe(0);
  });

  it('dragging: the pointer projects to t on the chord and on the arc', () => {
    const m = circleModel(slide);
    const mid = m.chord[2];
    expect(tOnChord(m, mid[0], mid[1])).toBeCloseTo(0.5, 12);
    expect(tOnChord(m, 5, 5)).toBeLessThanOrEqual(1);
    const r = MathUtils.degToRad(-45 + 135 * 0.25);
    expect(tOnArc(m, Math.cos(r), Math.sin(r))).toBeCloseTo(0.25, 10);
    // Outside the arc (pointing at −90°, near M0's end): the nearer end, t = 0.
    expect(tOnArc(m, 0, -1)).toBe(0);
    expect(tOnArc(m, -1, 0.2)).toBe(1);
  });
});

describe('circle-lerp-slerp steps against the rotation by tθ', () => {
  it('(M1 M0⁻¹)^t is the rotation by tθ for many t and frame pairs', () => {
    for (const [a0, a1] of [
      [-45, 90],
      [10, -170],
      [0, 0],
      [120, -100],
    ]) {
      for (const t of [0, 0.3, 0.5, 1]) {
        const m = circleModel({ a0, a1, t, n: 4, mode: 'steps' });
        const r = MathUtils.degToRad(t * m.theta);
        expect(m.mTheta[0]).toBeCloseTo(Math.cos(r), 12);
        expect(m.mTheta[2]).toBeCloseTo(Math.sin(r), 12);
      }
    }
  });
});

// Frames 180° apart, whichever way round: M = M1 M0ᵀ has M10 = ±1e-16 (printed 0.000).
const OPPOSITE = [
  [0, 180],
  [0, -180],
  [90, -90],
  [-90, 90],
  [-45, 135],
  [135, -45],
  [180, 0],
  [10, -170],
  [-180, 0],
];

describe('circle-lerp-slerp, opposite frames: θ = atan2(M10, M00) as printed', () => {
  it.each(OPPOSITE)('M0 at %d°, M1 at %d°: atan2(0.000, −1.000) = +180°, and slerp turns that way', (a0, a1) => {
    const m = circleModel({ a0, a1, t: 0.5, n: 4, mode: 'steps' });
    expect(m.opposite).toBe(true);
    // The readout prints the arguments rounded: atan2 of those is +180°, and so is θ.
    expect(fmt(m.diff[2], 3)).toBe('0.000');
    expect(fmt(m.diff[0], 3)).toBe('−1.000');
    expect(m.theta).toBe(MathUtils.radToDeg(Math.atan2(0, -1)));
    // Everything drawn from θ turns counter-clockwise by it: the slerp frame, the result, the arc's parts.
    for (const t of [0.25, 0.5, 0.75]) {
      const mt = circleModel({ a0, a1, t, n: 4, mode: 'slerp' });
      expect(mt.slerpTurn).toBeCloseTo(180 * t, 9);
      const r = MathUtils.degToRad(a0 + 180 * t);
      expect(mt.result[0]).toBeCloseTo(Math.cos(r), 12);
      expect(mt.result[2]).toBeCloseTo(Math.sin(r), 12);
      expect(mt.slerp[2]).toBeCloseTo(Math.sin(r), 12);
    }
    m.arcParts.forEach((p) => expect(p).toBeCloseTo(45, 9));
  });
});

describe('circle-lerp-slerp, lerp of opposite frames at t = 0.5: M_t = 0', () => {
  it.each(OPPOSITE)('M0 at %d°, M1 at %d°: x_t = y_t = 0, so ∠(x_t, y_t) is undefined, and the readout says so', (a0, a1) => {
    const m = circleModel({ a0, a1, t: 0.5, n: 4, mode: 'lerp' });
    expect(m.collapsed).toBe(true);
    expect(m.angleXY).toBeNull();
    const line = lengthsLine(m);
    expect(line.caption).toContain('정의되지 않');
    expect(line.tex).not.toMatch(/\\angle\(x_t, y_t\) =/);
    // Elsewhere the angle is a number (90° in 2D) and is shown.
    const ok = circleModel({ a0, a1, t: 0.3, n: 4, mode: 'lerp' });
    expect(ok.angleXY).toBeCloseTo(90, 9);
    expect(lengthsLine(ok).tex).toContain('\\angle(x_t, y_t) = 90^\\circ');
  });
});

describe('circle-lerp-slerp, the chord of opposite frames cut into n parts', () => {
  it.each(OPPOSITE)(
    'M0 at %d°, M1 at %d°: the direction flips by +180° in the part that crosses the origin; the others turn 0°',
    (a0, a1) => {
      for (let n = 2; n <= 12; n++) {
        const m = circleModel({ a0, a1, t: 0.5, n, mode: 'chord' });
        // The origin is a cut point for even n (no direction there: the part after it takes the flip).
        const flip = Math.floor(n / 2);
        expect(
          m.chordParts.map((p) => Math.round(p * 1e9) / 1e9),
          `n = ${n}`,
        ).toEqual(Array.from({ length: n }, (_, k) => (k === flip ? 180 : 0)));
      }
    },
  );
});

describe('circle-lerp-slerp state in the URL', () => {
  it('"인쇄된 atan2 보기" is a catalog parameter: a link keeps it (#/29?printed=true)', () => {
    const spec = SCENES['circle-lerp-slerp'].params as Record<
      string,
      { type: string; label?: { ko: string; en: string }; default?: unknown }
    >;
    expect(spec.printed).toMatchObject({
      type: 'boolean',
      label: { ko: '인쇄된 atan2 보기', en: 'Show the printed atan2' },
      default: false,
    });
    const directive = { mode: 'steps', t: 0.5 };
    const state = paramsFromQuery('circle-lerp-slerp', directive, { printed: 'true' });
    expect(state.printed).toBe(true);
    expect(queryFromParams('circle-lerp-slerp', state, paramsFromQuery('circle-lerp-slerp', directive, null))).toEqual({ printed: 'true' });
  });
});

describe('circle-lerp-slerp, the list of parts', () => {
  it('writes equal parts in a row once with their count (n = 12 fits the panel)', () => {
    expect(runsOf(Array(12).fill(15))).toEqual([[15, 12]]);
    expect(runsOf([0, 0, 0, 180, 0, 0])).toEqual([
      [0, 3],
      [180, 1],
      [0, 2],
    ]);
    expect(runsOf([22.499999, 22.5, 30])).toEqual([
      [22.5, 2],
      [30, 1],
    ]);
    expect(runsOf([])).toEqual([]);
  });
});

describe('circle-lerp-slerp "slerp 단계" captions (@slide slerp-three-steps)', () => {
  it('step ③ shows t with the digits it has: t = 0.115 is "0.115" and tθ = 0.115·135° = 15.53°', () => {
    const m = circleModel({ ...slide, mode: 'steps', t: 0.115 });
    const { lines } = stepsText(m, 0.115);
    expect(lines[2][0]).toBe('③ $t = 0.115$: $M_{t\\theta} M_0$');
    expect(lines[2][1]).toMatch(/^M_\{15\.53\^\\circ\}M_0 = /);
    expect(stepsText(m, 0.5).lines[2][0]).toBe('③ $t = 0.5$: $M_{t\\theta} M_0$');
    expect(stepsText(m, 0.1234).lines[2][0]).toBe('③ $t = 0.1234$: $M_{t\\theta} M_0$');
    // The formulas in the captions are TeX, never a plain "atan2(M₁₀, M₀₀)" or "M₀⁻¹".
    expect(lines[0][0]).toBe('① 곱셈 $M = M_1 M_0^{-1}$ $(M_0^{-1} = M_0^T)$');
    expect(lines[1][0]).toBe('② 각도 $\\theta = \\operatorname{atan2}(M_{10}, M_{00})$');
  });

  it('the printed atan2(M01, M00) is −θ, "반대 방향" — but at θ = 0° it is 0° too, not an opposite direction', () => {
    const turn = circleModel({ ...slide, mode: 'steps' }); // θ = 135°
    expect(printedNote(turn)).toBe(
      '인쇄된 $\\operatorname{atan2}(M_{01}, M_{00})$ 는 −135°, 곧 $-\\theta$ (반대 방향): $M_{01} = -\\sin\\theta$.',
    );
    const same = circleModel({ ...slide, mode: 'steps', a0: 30, a1: 30 });
    expect(same.theta).toBe(0);
    expect(same.thetaPrinted).toBeCloseTo(0, 12);
    expect(printedNote(same)).not.toContain('반대 방향');
    expect(printedNote(same)).toContain('0°');
    const opposite = circleModel({ ...slide, mode: 'steps', a0: 0, a1: 180 });
    expect(printedNote(opposite)).toMatch(/^\$\\theta = 180\^\\circ\$/);
  });

  it('the "행렬 lerp" label, note and readout show the shrunken length at the same DIGITS (3): 0.383 in all three', () => {
    expect(DIGITS).toBe(3);
    const m = circleModel({ ...slide, mode: 'lerp', t: 0.5 }); // −45° to 90°: cos 67.5° = 0.3827
    expect(lengthLabel('x', m.lenX)).toBe('|x_t| = 0.383');
    expect(lerpNote(m)).toContain('basis 가 0.383 로 짧아져');
    expect(lengthsLine(m).tex).toContain('|x_t| = |y_t| = 0.383');
    expect(frameLabel('lerp', 0.5)).toBe('lerp t = 0.5');
  });
});
