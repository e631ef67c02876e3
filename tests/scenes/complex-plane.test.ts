import { describe, expect, it } from 'vitest';
import { MathUtils, Quaternion, Vector2, Vector3 } from 'three';
import { complexModel, turnCurves, tOnSlerpArc } from '../../src/scenes/complex-plane/logic';
import { conjugateNote, cosText, cx, DIGITS, multiplyLines, slerpText } from '../../src/scenes/complex-plane/text';

const base = { theta: 30, phi: 60, t: 0.5, r: 1, view: 'multiply' as const };
const rad = MathUtils.degToRad;

describe('complex-plane scene model', () => {
  it('multiply: e^{i30°}·e^{i60°} = i (angles add, length 1); the dot product is a scalar ac + bd', () => {
    const m = complexModel(base);
    expect(m.prod.re).toBeCloseTo(0, 14);
    expect(m.prod.im).toBeCloseTo(1, 14);
    expect(m.prodAngle).toBeCloseTo(90, 12);
    expect(m.prodAbs).toBeCloseTo(1, 14);
    expect(m.dot12).toBeCloseTo(Math.cos(rad(30)), 14); // cos(60° − 30°)
    // The product rotates like R(φ) applied to (cos θ, sin θ) (three.js Vector2 as oracle).
    const v = new Vector2(Math.cos(rad(30)), Math.sin(rad(30))).rotateAround(new Vector2(), rad(60));
    expect(m.prod.re).toBeCloseTo(v.x, 14);
    expect(m.prod.im).toBeCloseTo(v.y, 14);
  });

  it('conjugate and inverse: equal for r = 1; z⁻¹ = z*/r² otherwise; z z* = r², z z⁻¹ = 1', () => {
    const u = complexModel({ ...base, view: 'conjugate', theta: 40 });
    expect(u.zinv.re).toBeCloseTo(u.zc.re, 14);
    expect(u.zinv.im).toBeCloseTo(u.zc.im, 14);
    // The slide's question: z = 3 + 4i has r = 5 — here r = 2 at 53.13°: z z* = 4.
    const m = complexModel({ ...base, view: 'conjugate', theta: MathUtils.radToDeg(Math.atan2(4, 3)), r: 2 });
    expect(m.z.re).toBeCloseTo(1.2, 12);
    expect(m.z.im).toBeCloseTo(1.6, 12);
    expect(m.zzc.re).toBeCloseTo(4, 12);
    expect(m.zzc.im).toBeCloseTo(0, 12);
    expect(m.zinv.re).toBeCloseTo(m.zc.re / 4, 12);
    expect(m.zzinv.re).toBeCloseTo(1, 12);
    expect(m.zzinv.im).toBeCloseTo(0, 12);
  });

  it('slerp (θ = 20°, φ = 80°): α = 60°, q1′ ⟂ q0 of unit length, q_t three ways agree, at 50°', () => {
    const m = complexModel({ ...base, view: 'slerp', theta: 20, phi: 80 });
    expect(m.alpha).toBeCloseTo(60, 12);
    expect(m.cosAlpha).toBeCloseTo(0.5, 14);
    expect(Math.hypot(m.q1p.re, m.q1p.im)).toBeCloseTo(1, 14);
    expect(m.q1p.re * m.q0.re + m.q1p.im * m.q0.im).toBeCloseTo(0, 14);
    // q1′ is q0 turned by +90° (the slide's hint).
    expect(m.q1p.re).toBeCloseTo(Math.cos(rad(110)), 14);
    // The printed / sin²α version is longer than 1: 1 / sin α.
    expect(Math.hypot(m.q1pPrinted.re, m.q1pPrinted.im)).toBeCloseTo(1 / Math.sin(rad(60)), 12);
    for (const q of [m.qt, m.qtBasis, m.qtPow]) {
      expect(q.re).toBeCloseTo(Math.cos(rad(50)), 12);
      expect(q.im).toBeCloseTo(Math.sin(rad(50)), 12);
    }
    expect(m.slerpTurn).toBeCloseTo(30, 12);
    expect(m.perp.re * m.q0.re + m.perp.im * m.q0.im).toBeCloseTo(0, 14);
  });

  it('slerp agrees with three.js Quaternion.slerp of z rotations (the 2D case of the quaternion slerp)', () => {
    for (const [theta, phi] of [
      [0, 120],
      [20, 80],
      [-150, 170],
      [10, 300],
      [45, -90],
    ]) {
      for (const t of [0, 0.25, 0.5, 0.8, 1]) {
        const m = complexModel({ ...base, view: 'slerp', theta, phi, t });
        // A unit complex e^{iα} ↔ rotation about z by α; the quaternion uses half angles.
        const qa = new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), rad(theta));
        const qb = new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), rad(phi));
        const q = qa.clone().slerp(qb, t);
        const angle = 2 * Math.atan2(q.z, q.w);
        expect(m.qt.re).toBeCloseTo(Math.cos(angle), 10);
        expect(m.qt.im).toBeCloseTo(Math.sin(angle), 10);
      }
    }
  });

  it('the plot (θ = 0°, φ = 120°): slerp is a straight line, normalized lerp an S curve that meets it at t = 0.5', () => {
    const n = 65;
    const sl = new Float64Array(n),
      nl = new Float64Array(n);
    turnCurves({ ...base, view: 'slerp', theta: 0, phi: 120 }, n, sl, nl);
    for (let k = 0; k < n; k++) expect(sl[k]).toBeCloseTo((120 * k) / (n - 1), 9);
    expect(nl[0]).toBeCloseTo(0, 12);
    expect(nl[n - 1]).toBeCloseTo(120, 10);
    expect(nl[32]).toBeCloseTo(60, 10);
    // Slower than slerp at the ends, faster in the middle.
    expect(nl[8]).toBeLessThan(sl[8]);
    expect(nl[40] - nl[24]).toBeGreaterThan(sl[40] - sl[24]);
  });

  it('degenerate: q0 = q1 (α = 0) and opposite (α = 180°) stay finite and are flagged', () => {
    const s = complexModel({ ...base, view: 'slerp', theta: 50, phi: 50 });
    expect(s.same).toBe(true);
    expect(s.q1p.re).toBeCloseTo(Math.cos(rad(140)), 14); // q0 turned by +90°
    expect(s.qt.re).toBeCloseTo(s.q0.re, 14);
    const o = complexModel({ ...base, view: 'slerp', theta: 0, phi: 180, t: 0.5 });
    expect(o.opposite).toBe(true);
    expect(Number.isFinite(o.nlerpTurn)).toBe(true);
    expect(Math.hypot(o.qt.re, o.qt.im)).toBeCloseTo(1, 14);
    expect(tOnSlerpArc(s, 1, 0)).toBe(0);
  });

  it('half-angle (θ = 60°): q = e^{i30°}, −q = e^{i210°}, q p q = (−q) p (−q) = p e^{i60°}', () => {
    const m = complexModel({ ...base, view: 'half-angle', theta: 60 });
    expect(m.q.re).toBeCloseTo(Math.cos(rad(30)), 14);
    expect(m.negq.re).toBeCloseTo(Math.cos(rad(210)), 14);
    for (const z of [m.qpq, m.nqpnq]) {
      expect(z.re).toBeCloseTo(0.75 * 0.5, 14);
      expect(z.im).toBeCloseTo(0.75 * Math.sin(rad(60)), 14);
    }
    expect(m.nqp.re).toBeCloseTo(-m.qp.re, 14);
    // θ and θ + 360° give opposite q but the same rotation (double cover).
    const w = complexModel({ ...base, view: 'half-angle', theta: 60 - 360 });
    expect(w.q.re).toBeCloseTo(-m.q.re, 12);
    expect(w.qpq.re).toBeCloseTo(m.qpq.re, 12);
    expect(w.qpq.im).toBeCloseTo(m.qpq.im, 12);
  });

  it('dragging q_t: the pointer direction projects to t on the arc', () => {
    const m = complexModel({ ...base, view: 'slerp', theta: 0, phi: 120 });
    expect(tOnSlerpArc(m, Math.cos(rad(30)), Math.sin(rad(30)))).toBeCloseTo(0.25, 10);
    expect(tOnSlerpArc(m, Math.cos(rad(-20)), Math.sin(rad(-20)))).toBe(0);
  });
});

describe('complex-plane slerp view, opposite inputs: one direction for everything drawn', () => {
  // θ and φ 180° apart: the cross product q0 × q1 is ±1e-16, which must not pick the side.
  const opposite = [
    [0, -180],
    [90, -90],
    [0, 180],
    [-90, 90],
    [30, 210],
    [-150, 30],
  ];
  it.each(opposite)(
    'θ = %d°, φ = %d°: q_t, the path and α arcs, q₁′ (and its label) and the plot all turn counter-clockwise',
    (theta, phi) => {
      const s = { ...base, view: 'slerp' as const, theta, phi };
      const n = 33;
      const sl = new Float64Array(n),
        nl = new Float64Array(n);
      turnCurves(s, n, sl, nl);
      for (const t of [0, 0.1, 0.25, 0.5, 0.75, 0.9, 1]) {
        const m = complexModel({ ...s, t });
        expect(m.opposite).toBe(true);
        // The arcs are drawn from θ by alphaSigned (α arc) and by t·alphaSigned (path of q_t).
        expect(m.alphaSigned).toBe(180);
        // q_t is q0 turned by t·α counter-clockwise: e^{i(θ + 180° t)}.
        expect(m.qt.re).toBeCloseTo(Math.cos(rad(theta + 180 * t)), 12);
        expect(m.qt.im).toBeCloseTo(Math.sin(rad(theta + 180 * t)), 12);
        // q₁′ = +i·q0, as the label ("q₁′ = i·q₀", no minus for alphaSigned ≥ 0) says.
        expect(m.q1p.re).toBeCloseTo(-m.q0.im, 14);
        expect(m.q1p.im).toBeCloseTo(m.q0.re, 14);
        expect(m.slerpTurn).toBeCloseTo(180 * t, 10);
      }
      // The plot's y range is [min(0, α), max(0, α)] = [0°, 180°]: both lines stay inside it.
      for (let k = 0; k < n; k++) {
        expect(sl[k]).toBeGreaterThanOrEqual(-1e-9);
        expect(sl[k]).toBeLessThanOrEqual(180 + 1e-9);
        expect(nl[k]).toBeGreaterThanOrEqual(-1e-9);
        expect(nl[k]).toBeLessThanOrEqual(180 + 1e-9);
      }
      expect(sl[n - 1]).toBeCloseTo(180, 10);
      expect(nl[n - 1]).toBeCloseTo(180, 10);
    },
  );
});

describe('complex-plane slerp view, α = 0 reached by whole turns', () => {
  // φ = θ ± 360° is q1 = q0 up to sin 2π ≈ −2.4e-16: the note says q₁′ is q₀ turned by +90°.
  it.each([
    [0, 360],
    [0, -360],
    [90, -270],
    [-180, 180],
    [45, 45],
    [-300, 60],
  ])('θ = %d°, φ = %d°: α = 0, q₁′ = +i·q₀ and q_t stays at q₀', (theta, phi) => {
    for (const t of [0, 0.5, 1]) {
      const m = complexModel({ ...base, view: 'slerp', theta, phi, t });
      expect(m.same).toBe(true);
      expect(m.alphaSigned).toBe(0);
      expect(m.q1p.re).toBeCloseTo(-m.q0.im, 14);
      expect(m.q1p.im).toBeCloseTo(m.q0.re, 14);
      expect(m.qt.re).toBeCloseTo(m.q0.re, 12);
      expect(m.qt.im).toBeCloseTo(m.q0.im, 12);
    }
  });
});

describe('complex-plane captions say exactly what the numbers are', () => {
  it('arg(z₁z₂) = −1 is 180°, in the range (−180°, 180°], never −180° (θ = φ = −90°)', () => {
    const m = complexModel({ ...base, theta: -90, phi: -90 });
    expect(m.prod.im).toBeLessThan(0); // −1 − 1.2e−16 i
    expect(m.prodAngle).toBe(180);
    expect(multiplyLines(m, -90, -90)[1][1]).toBe('|z_1 z_2| = 1.000,\\quad \\arg(z_1z_2) = 180^\\circ');
    for (const [theta, phi] of [
      [-180, 0],
      [0, -180],
      [-270, 90],
      [90, 90],
      [-360, 180],
    ])
      expect(complexModel({ ...base, theta, phi }).prodAngle, `${theta} + ${phi}`).toBe(180);
  });

  it('α = 180°: the formula (q₁ − cos α q₀)/sin α is 0/0 — the readout shows the convention i·q₀ used', () => {
    const m = complexModel({ ...base, view: 'slerp', theta: 0, phi: 180, t: 0.3 });
    expect(m.opposite).toBe(true);
    expect(m.q1p.re).toBeCloseTo(0, 15);
    expect(m.q1p.im).toBeCloseTo(1, 15); // i·q₀ = i
    const { lines, note } = slerpText(m);
    expect(lines[1][0]).toContain('0/0');
    expect(lines[1][1]).toBe("q_1' = i\\,q_0 = 0.000 + 1.000i");
    expect(lines[1][1]).not.toContain('\\frac');
    expect(note).toContain('약속으로 $i\\,q_0$');
    expect(lines[1][0]).toContain('$(q_1 - \\cos\\alpha\\, q_0)/\\sin\\alpha = 0/0$');
    // An ordinary pair still shows the formula.
    expect(slerpText(complexModel({ ...base, view: 'slerp', theta: 20, phi: 80 })).lines[1][1]).toMatch(/^q_1' = \\frac/);
  });

  it('"켤레와 역" (@slide complex-properties, θ = 40°): label and readout show z at the same DIGITS, "0.766 + 0.643i"; r and 1/r in TeX', () => {
    expect(DIGITS).toBe(3);
    const m = complexModel({ ...base, view: 'conjugate', theta: 40 });
    // The label writes `z = ${cx(m.z)}`, the readout's first line `z = ${cx(m.z)}`: one string, 0.766 (never 0.77 beside 0.766).
    expect(cx(m.z)).toBe('0.766 + 0.643i');
    expect(cx(m.zc)).toBe('0.766 − 0.643i');
    expect(conjugateNote(1)).toBe('$r = 1$ 이면 $z^* = z^{-1}$ (역회전). $r$ 을 바꾸면 $z^{-1}$ 은 길이 $1/r$ 로 갈라집니다.');
    expect(conjugateNote(0.8)).toBe('$r = 0.800$: $z^*$ 는 길이 $r$, $z^{-1}$ 은 같은 방향에 길이 $1/r = 1.250$.');
    expect(multiplyLines(complexModel({ ...base, view: 'multiply', theta: 30, phi: 60 }), 30, 60)[0][0]).toBe(
      '곱셈 $(a + bi)(c + di) = (ac - bd) + (bc + ad)i$',
    );
  });

  it('the normalised-lerp point is not labelled where nlerp is undefined (opposite inputs at t = 0.5)', () => {
    expect(complexModel({ ...base, view: 'slerp', theta: 0, phi: 180, t: 0.5 }).nlerpDefined).toBe(false);
    expect(complexModel({ ...base, view: 'slerp', theta: 0, phi: 180, t: 0.4 }).nlerpDefined).toBe(true);
    expect(complexModel({ ...base, view: 'slerp', theta: 40, phi: 40, t: 0.5 }).nlerpDefined).toBe(false); // q₀ = q₁: nothing beside q_t
    expect(complexModel({ ...base, view: 'slerp', theta: 20, phi: 80, t: 0.5 }).nlerpDefined).toBe(true);
  });

  it('α = acos(q₀·q₁) shows the digits its α needs: acos(−0.999848) = 179°, not acos(−1.000) = 179°', () => {
    const m = complexModel({ ...base, view: 'slerp', theta: 0, phi: 179 });
    expect(m.alpha).toBeCloseTo(179, 12);
    const line = slerpText(m).lines[0][1];
    expect(line).toBe('\\alpha = \\operatorname{acos}(q_0 \\cdot q_1) = \\operatorname{acos}(−0.999848) = 179^\\circ');
    expect(Math.round(((Math.acos(-0.999848) * 180) / Math.PI) * 100) / 100).toBe(179); // acos(−0.99985) would be 179.01°
    expect(cosText(Math.cos(rad(60)), 60)).toBe('0.500');
    expect(cosText(Math.cos(rad(1)), 1)).toBe('0.999848');
    for (let a = 0; a <= 180; a += 1) {
      const shown = Number(cosText(Math.cos(rad(a)), a).replace('−', '-'));
      expect(Math.round(MathUtils.radToDeg(Math.acos(shown)) * 100) / 100, `α = ${a}°`).toBe(a);
    }
    expect(cosText(-1, 180)).toBe('−1.000');
    expect(cosText(1, 0)).toBe('1.000');
  });
});
