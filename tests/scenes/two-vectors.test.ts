import { describe, expect, it } from 'vitest';
import { Quaternion, Vector3 } from 'three';
import { quat, type Vec3 } from '../../src/math';
import { FORMULAS, twoVectorsModel } from '../../src/scenes/two-vectors/logic';
import { twoVectorsText } from '../../src/scenes/two-vectors/text';

const close = (a: readonly number[], b: readonly number[], digits = 12) => a.forEach((x, i) => expect(x).toBeCloseTo(b[i], digits));
const q4 = (q: { w: number; x: number; y: number; z: number }) => [q.w, q.x, q.y, q.z];

describe('two-vectors scene model', () => {
  it('slide example: (1, 0, 0) → (0, 1, 0): r̂ = z, θ = 90°, q = (√2/2, 0, 0, √2/2) by every formula', () => {
    for (const formula of ['basic', 'stable', 'robust'] as const) {
      const m = twoVectorsModel({ v1: [1, 0, 0], v2: [0, 1, 0], formula });
      close(m.rHat, [0, 0, 1]);
      expect(m.thetaDeg).toBeCloseTo(90, 12);
      close(q4(m.q), [Math.SQRT1_2, 0, 0, Math.SQRT1_2]);
      close(m.landed, [0, 1, 0]);
      expect(m.case).toBe('general');
      expect(m.s).toBeCloseTo(Math.SQRT2, 12);
    }
  });

  it('v2 = (1, 0.05, 0) is nearly parallel; stable q = (s/2, r/s) is a unit quaternion landing on v2 (@slide quat-two-vectors-parallel)', () => {
    const m = twoVectorsModel({ v1: [1, 0, 0], v2: [1, 0.05, 0], formula: 'stable' });
    expect(m.case).toBe('near-parallel');
    const th = Math.atan(0.05);
    close(q4(m.q), [Math.cos(th / 2), 0, 0, Math.sin(th / 2)]);
    expect(Math.abs(m.chosen.normError)).toBeLessThan(1e-15);
    expect(m.chosen.error).toBeLessThan(1e-15);
    expect(m.note).toContain('거의 평행');
  });

  it('caption: near parallel, the robust formula’s note describes the robust formula (|v₁ ± v₂|/2), not the stable one’s s', () => {
    const v: Pick<Parameters<typeof twoVectorsModel>[0], 'v1' | 'v2'> = { v1: [1, 0, 0], v2: [1, 0.05, 0] };
    const robust = twoVectorsModel({ ...v, formula: 'robust' }).note;
    const stable = twoVectorsModel({ ...v, formula: 'stable' }).note;
    expect(robust).toContain('fromUnitVectors');
    expect(robust).toContain('$\\cos(\\theta/2) = |v_1 + v_2|/2$');
    expect(robust).not.toContain('s = ');
    expect(stable).toContain('$s = \\sqrt{2(1 + v_1 \\cdot v_2)} \\approx 2$');
    expect(stable).not.toContain('√');
    expect(robust).not.toBe(stable);
    // Its claim holds: robust lands on v₂ to rounding, without acos.
    expect(twoVectorsModel({ ...v, formula: 'robust' }).chosen.error).toBeLessThan(1e-15);
  });

  it('agrees with three.js setFromUnitVectors for random directions (all three formulas, well conditioned)', () => {
    let s = 5;
    const r = () => ((s = (s * 16807) % 2147483647) / 2147483647) * 2 - 1;
    for (let n = 0; n < 300; n++) {
      const v1: Vec3 = [r(), r(), r()];
      const v2: Vec3 = [r(), r(), r()];
      const t = new Quaternion().setFromUnitVectors(new Vector3(...v1).normalize(), new Vector3(...v2).normalize());
      for (const formula of ['basic', 'stable', 'robust'] as const) {
        const m = twoVectorsModel({ v1, v2, formula });
        if (m.case !== 'general') continue;
        expect(quat.approxEqualRotation(m.q, { w: t.w, x: t.x, y: t.y, z: t.z }, 1e-10)).toBe(true);
        expect(m.chosen.error).toBeLessThan(1e-12);
      }
    }
  });

  it('antiparallel: basic degenerates to the identity (v1 stays: error 2); stable and robust turn 180° about an axis ⟂ v1', () => {
    const b = twoVectorsModel({ v1: [1, 0, 0], v2: [-1, 0, 0], formula: 'basic' });
    expect(b.case).toBe('antiparallel');
    close(q4(b.q), [1, 0, 0, 0]);
    expect(b.chosen.error).toBeCloseTo(2, 12);
    expect(b.note).toContain('틀림');
    for (const formula of ['stable', 'robust'] as const) {
      const m = twoVectorsModel({ v1: [1, 0, 0], v2: [-1, 0, 0], formula });
      expect(m.chosen.error).toBeLessThan(1e-15);
      expect(Math.abs(m.q.w)).toBeLessThan(1e-15);
      expect(Math.abs(m.qAxis[0])).toBeLessThan(1e-15); // axis ⟂ v1
      close(m.landed, [-1, 0, 0]);
    }
  });

  it('nearly antiparallel: the stable formula loses digits (s → 0), fromUnitVectors stays exact', () => {
    const v1: Vec3 = [1, 0, 0];
    const v2: Vec3 = [-1, 1e-7, 0];
    const stable = twoVectorsModel({ v1, v2, formula: 'stable' });
    const robust = twoVectorsModel({ v1, v2, formula: 'robust' });
    expect(stable.case).toBe('near-antiparallel');
    expect(robust.chosen.error).toBeLessThan(1e-15);
    expect(stable.chosen.error + Math.abs(stable.chosen.normError)).toBeGreaterThan(
      100 * (robust.chosen.error + Math.abs(robust.chosen.normError) + 1e-18),
    );
    expect(stable.note).toContain('자릿수');
  });

  it('nearly parallel: basic θ = acos(v1·v2) is less accurate than the stable formula', () => {
    const v1: Vec3 = [1, 0, 0];
    const v2: Vec3 = [1, 1e-6, 0];
    const m = twoVectorsModel({ v1, v2, formula: 'basic' });
    expect(m.case).toBe('near-parallel');
    expect(m.results.basic.error).toBeGreaterThan(m.results.stable.error);
    expect(m.results.basic.error).toBeGreaterThan(1e-13);
  });

  it('parallel and zero inputs: the identity, Korean notes, no NaN', () => {
    const p = twoVectorsModel({ v1: [0, 2, 0], v2: [0, 1, 0], formula: 'basic' });
    expect(p.case).toBe('parallel');
    close(q4(p.q), [1, 0, 0, 0]);
    const z = twoVectorsModel({ v1: [0, 0, 0], v2: [0, 1, 0], formula: 'stable' });
    expect(z.case).toBe('zero');
    close(q4(z.q), [1, 0, 0, 0]);
    expect(z.note).toContain('길이가 0');
    expect(z.thetaDeg).toBe(0); // no direction, no angle (not acos(0) = 90°)
    for (const m of [p, z])
      [...q4(m.q), ...m.landed, m.thetaDeg, m.s, ...m.rHat, m.chosen.error].forEach((x) => expect(Number.isFinite(x)).toBe(true));
  });
});

describe('two-vectors readout text', () => {
  it('a zero vector is "회전 없음 (v₁ 의 방향이 정의되지 않음)": no θ = acos(v₁·v₂) = 0° (acos 0 is 90°), no landing check', () => {
    for (const formula of FORMULAS) {
      const m = twoVectorsModel({ v1: [0, 0, 0], v2: [0, 1, 0], formula });
      const t = twoVectorsText(m, formula);
      expect(t.lines[0].caption).toBe('회전 없음 ($v_1$ 의 방향이 정의되지 않음)');
      expect(t.lines[0].tex).toBe('|v_1| = 0');
      expect(t.lines[1].tex).toContain('q &= (1,\\ 0,\\ 0,\\ 0)');
      expect(t.check).toBe('');
    }
    const both = twoVectorsText(twoVectorsModel({ v1: [0, 0, 0], v2: [0, 0, 0], formula: 'basic' }), 'basic');
    expect(both.lines[0].caption).toBe('회전 없음 ($v_1, v_2$ 의 방향이 정의되지 않음)');
    expect(both.lines[0].tex).toBe('|v_1| = |v_2| = 0');
  });

  it('parallel or opposite: r̂ = r/|r| is 0/0 (no value), not (0, 0, 0); θ is 0° or 180°', () => {
    const opp = twoVectorsText(twoVectorsModel({ v1: [1, 0, 0], v2: [-1, 0, 0], formula: 'basic' }), 'basic');
    expect(opp.lines[0].tex).toContain('\\hat r = \\mathbf 0/0');
    expect(opp.lines[0].tex).toContain('\\theta = 180^\\circ');
    const par = twoVectorsText(twoVectorsModel({ v1: [1, 0, 0], v2: [2, 0, 0], formula: 'basic' }), 'basic');
    expect(par.lines[0].tex).toContain('\\hat r = \\mathbf 0/0');
    const general = twoVectorsText(twoVectorsModel({ v1: [1, 0, 0], v2: [0, 1, 0], formula: 'basic' }), 'basic');
    expect(general.lines[0].tex).toContain('\\hat r = (0,\\ 0,\\ 1)');
    expect(general.check).toContain('basic');
    // The landing check is inline TeX, its small errors as 2.2 \times 10^{-16}, never a plain "10⁻¹⁶".
    expect(general.check).toMatch(/^\$\|q v_1 q\^\{-1\} - v_2\|\$: basic \$/);
    expect(general.check).not.toMatch(/[⁻¹⁰²³⁴⁵⁶⁷⁸⁹]/);
    const stable = twoVectorsText(twoVectorsModel({ v1: [1, 0, 0], v2: [1, 0.05, 0], formula: 'stable' }), 'stable');
    expect(stable.lines[0].caption).toContain('$s = \\sqrt{2(1 + v_1 \\cdot v_2)}$');
  });
});
