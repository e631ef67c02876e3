import { describe, expect, it } from 'vitest';
import { Vector3 } from 'three';
import { vec, type Vec3 } from '../../src/math';
import { axisAngleModel, sweepPoints } from '../../src/scenes/axis-angle/logic';
import { axisAngleText } from '../../src/scenes/axis-angle/text';
import { fromAzEl, toAzEl } from '../../src/scenes/kit/3d/direction';

const close = (a: readonly number[], b: readonly number[], digits = 12) => a.forEach((x, i) => expect(x).toBeCloseTo(b[i], digits));

describe('axis-angle scene model', () => {
  it('p = (1, 1, 0) about y by 60°: a = (0, 1, 0), b = (1, 0, 0), p′ = (1/2, 1, −√3/2) (@slide axis-angle-intro)', () => {
    const m = axisAngleModel({ theta: 60, axis: [0, 1, 0], p: [1, 1, 0] });
    close(m.a, [0, 1, 0]);
    close(m.b, [1, 0, 0]);
    close(m.rxb, [0, 0, -1]); // ŷ × x̂ = −ẑ
    close(m.pRot, [0.5, 1, -Math.sqrt(3) / 2]);
    close(m.pRotByParts, m.pRot);
    expect(m.radius).toBeCloseTo(1, 12);
    expect(m.cos).toBeCloseTo(0.5, 12);
    expect(m.pDotR).toBeCloseTo(1, 12);
    expect(m.note).toBe('');
  });

  it('90° gives a + r̂ × b = (0, 1, −1) (@slide axis-angle-rotate-vector)', () => {
    const m = axisAngleModel({ theta: 90, axis: [0, 1, 0], p: [1, 1, 0] });
    close(m.pRot, [0, 1, -1]);
    close(m.bRot, m.rxb);
  });

  it('the quaternion exercise: (1, 1, 1) about (1, 0, −1) by 60° ≈ (1.112, −0.725, 1.112) (axis normalized)', () => {
    const m = axisAngleModel({ theta: 60, axis: [1, 0, -1], p: [1, 1, 1] });
    close(m.pRot, [0.5 + Math.sqrt(6) / 4, 0.5 - Math.sqrt(6) / 2, 0.5 + Math.sqrt(6) / 4]);
    close(m.r, [Math.SQRT1_2, 0, -Math.SQRT1_2]);
    close(m.a, [0, 0, 0]); // p ⟂ axis here
  });

  it('agrees with three.js Vector3.applyAxisAngle and the three Rodrigues terms sum to p′', () => {
    let s = 3;
    const r = () => ((s = (s * 16807) % 2147483647) / 2147483647) * 4 - 2;
    for (let n = 0; n < 200; n++) {
      const axis: Vec3 = [r(), r(), r()];
      const p: Vec3 = [r(), r(), r()];
      const theta = r() * 180;
      const m = axisAngleModel({ theta, axis, p });
      const t = new Vector3(...p).applyAxisAngle(new Vector3(...axis).normalize(), (theta * Math.PI) / 180);
      close(m.pRot, [t.x, t.y, t.z], 12);
      const sum = vec.add(vec.add(vec.scale(p, m.cos), vec.scale(m.r, (1 - m.cos) * m.pDotR)), vec.scale(m.rxp, m.sin));
      close(sum, m.pRot, 12);
      expect(vec.dot(m.b, m.r)).toBeCloseTo(0, 12);
      close(vec.add(m.a, m.b), p, 12);
    }
  });

  it('the swept circle: starts at p, ends at p′, stays at |b| from a in the plane ⟂ r̂', () => {
    const m = axisAngleModel({ theta: 75, axis: [1, 2, 2], p: [0.3, -1, 2] });
    const pts = sweepPoints(m, 0, 75, 30);
    expect(pts).toHaveLength(31);
    close(pts[0], m.p, 12);
    close(pts[30], m.pRot, 12);
    for (const q of pts) {
      expect(vec.distance(q, m.a)).toBeCloseTo(m.radius, 12);
      expect(vec.dot(vec.sub(q, m.a), m.r)).toBeCloseTo(0, 12);
    }
  });

  it('degenerate input: zero axis, p on the axis, p = 0 give finite results and a Korean note', () => {
    const z = axisAngleModel({ theta: 60, axis: [0, 0, 0], p: [1, 1, 0] });
    close(z.pRot, [1, 1, 0]);
    expect(z.zeroAxis).toBe(true);
    expect(z.note).toContain('축의 길이가 0');
    const par = axisAngleModel({ theta: 60, axis: [0, 2, 0], p: [0, 3, 0] });
    expect(par.radius).toBe(0);
    expect(par.note).toContain('평행');
    expect(sweepPoints(par, 0, 60, 10)).toEqual([]);
    const zero = axisAngleModel({ theta: 60, axis: [0, 1, 0], p: [0, 0, 0] });
    expect(zero.note).toContain('$p = 0$');
    for (const m of [z, par, zero]) [...m.pRot, ...m.a, ...m.b, ...m.bRot, ...m.r].forEach((x) => expect(Number.isFinite(x)).toBe(true));
  });

  it('slider directions: azimuth/elevation round trip, poles keep their azimuth', () => {
    close(fromAzEl(0, 0), [1, 0, 0]);
    close(fromAzEl(0, 90), [0, 1, 0]);
    close(fromAzEl(90, 0), [0, 0, -1]);
    expect(fromAzEl(0, 90)).toEqual([0, 1, 0]); // exact zeros, no 6e-17
    for (const [a, e] of [
      [30, 20],
      [-150, -60],
      [179, 89],
    ]) {
      const v = fromAzEl(a, e);
      const back = toAzEl(v);
      expect(back.azimuth).toBeCloseTo(a, 10);
      expect(back.elevation).toBeCloseTo(e, 10);
    }
    expect(toAzEl([0, 2, 0], 33)).toEqual({ azimuth: 33, elevation: 90 });
    expect(toAzEl([0, 0, 0], 12)).toEqual({ azimuth: 12, elevation: 0 });
  });
});

describe('axis-angle readout text', () => {
  it('a zero axis is "회전 없음 (축이 정의되지 않음)": p′ = p, no Rodrigues terms, nothing sweeps', () => {
    const m = axisAngleModel({ theta: 60, axis: [0, 0, 0], p: [1, 1, 0] });
    expect(m.radius).toBe(0); // no circle and no θ sector
    const t = axisAngleText(m, 60);
    expect(t.lines[0].caption).toBe('회전 없음 (축이 정의되지 않음)');
    expect(t.lines[0].tex).toBe("p' = p = (1,\\,1,\\,0)");
    expect(t.lines[1]).toBeNull();
    expect(t.lines[2]).toBeNull();
    expect(t.note).toContain('축의 길이가 0');
  });

  it("an axis shows R = cos θ·p + (1 − cos θ)(p·r̂)·r̂ + sin θ·(r̂ × p) with the slide's numbers", () => {
    const m = axisAngleModel({ theta: 60, axis: [0, 1, 0], p: [1, 1, 0] });
    const t = axisAngleText(m, 60);
    expect(t.lines[0].caption).toBe(
      '$\\cos\\theta\\,p + (1 - \\cos\\theta)(p \\cdot \\hat r)\\,\\hat r + \\sin\\theta\\,(\\hat r \\times p)$',
    );
    expect(t.lines[2]!.caption).toBe('$a = (p \\cdot \\hat r)\\,\\hat r$ 는 그대로, $b = p - a$ 는 $\\theta$ 회전');
    // 0.5 p + 0.5 r̂ + 0.87 (r̂ × p) = (0.5, 1, −0.87)
    expect(t.lines[0].tex).toContain('R = {} & 0.5\\begin{bmatrix}1\\\\1\\\\0\\end{bmatrix} + 0.5');
    // The result on a line of its own, so a long formula never cuts it off.
    expect(t.lines[1]?.tex).toBe("\\theta = 60^\\circ:\\quad p' = (0.5,\\,1,\\,−0.87)");
    expect(t.lines[2]?.tex).toBe('\\begin{aligned} a &= (0,\\,1,\\,0) \\\\ b &= (1,\\,0,\\,0) \\end{aligned}');
  });

  it('a negative term is written with a minus sign (θ = −90°: sin θ = −1), one minus sign everywhere', () => {
    const t = axisAngleText(axisAngleModel({ theta: -90, axis: [0, 1, 0], p: [1, 1, 0] }), -90);
    expect(t.lines[0].tex).toContain('&− 1\\begin{bmatrix}');
    expect(t.lines[0].tex).not.toContain('+ −');
    expect(t.lines[1]?.tex).toBe("\\theta = −90^\\circ:\\quad p' = (0,\\,1,\\,1)");
  });
});
