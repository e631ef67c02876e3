import { describe, expect, it } from 'vitest';
import { Euler, Matrix4, type EulerOrder as ThreeOrder } from 'three';
import { euler, mat3, type EulerKind, type EulerOrder, type Mat3, type Vec3 } from '../../src/math';
import {
  demoAngles,
  gimbalModel,
  ghostAngles,
  lockPose,
  partialAngles,
  ringsOf,
  sameOrientationPairs,
  EQUIVALENCE,
  lockMeasureText,
  NEAR_LOCK,
} from '../../src/scenes/euler-gimbal/logic';
import { productCaption, sliderName } from '../../src/scenes/euler-gimbal/text';
import { SCENES } from '../../src/scenes/catalog';

const ORDERS = euler.ORDERS;
const KINDS: EulerKind[] = ['euler', 'fixed'];
const d2r = Math.PI / 180;
const close = (a: readonly number[], b: readonly number[], digits = 12) => a.forEach((x, i) => expect(x).toBeCloseTo(b[i], digits));
const maxDiff = (a: Mat3, b: Mat3) => Math.max(...a.map((x, i) => Math.abs(x - b[i])));
const upper3 = (m: Matrix4): Mat3 => {
  const e = m.elements;
  return [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
};
/** three's Euler is intrinsic, one angle per axis. */
const threeEulerMat = (a: Vec3, order: ThreeOrder): Mat3 => {
  const per = [0, 0, 0];
  for (let i = 0; i < 3; i++) per['XYZ'.indexOf(order[i])] = a[i] * d2r;
  return upper3(new Matrix4().makeRotationFromEuler(new Euler(per[0], per[1], per[2], order)));
};
let seed = 7;
const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 360 - 180;

describe('euler-gimbal scene model', () => {
  it('XYZ euler (30, 30, 30) is R_x R_y R_z (three.js Euler XYZ as oracle) (@slide euler-angles)', () => {
    const m = gimbalModel({ order: 'XYZ', kind: 'euler', angles: [30, 30, 30], demo: 'none' });
    close(m.R, threeEulerMat([30, 30, 30], 'XYZ'));
    // First column = the turned x axis: (cos b cos c, cos a sin c + sin a sin b cos c, …)
    expect(m.R[0]).toBeCloseTo(0.75, 12);
    expect(m.lock).toBe('free');
  });

  it('ZYX euler (45, 30, 20) = R_z(45) R_y(30) R_x(20) (@slide euler-zyx)', () => {
    const m = gimbalModel({ order: 'ZYX', kind: 'euler', angles: [45, 30, 20], demo: 'none' });
    const expected = mat3.mul(mat3.mul(mat3.rotationZ(45 * d2r), mat3.rotationY(30 * d2r)), mat3.rotationX(20 * d2r));
    close(m.R, expected);
    close(m.R, threeEulerMat([45, 30, 20], 'ZYX'));
  });

  it('the innermost ring frame is R, and each ring turns about its parent-carried axis (all 12 orders × 2 kinds)', () => {
    for (const order of ORDERS)
      for (const kind of KINDS)
        for (let n = 0; n < 8; n++) {
          const angles: Vec3 = [rnd(), rnd(), rnd()];
          const m = gimbalModel({ order, kind, angles, demo: 'none' });
          close(m.rings[2].frame, m.R, 12);
          // ring k frame = parent frame · R_axis(angle): its axisWorld is fixed by its own turn.
          for (let k = 0; k < 3; k++) {
            const ring = m.rings[k];
            const parent = k === 0 ? mat3.identity() : m.rings[k - 1].frame;
            const e: Vec3 = [ring.axis === 0 ? 1 : 0, ring.axis === 1 ? 1 : 0, ring.axis === 2 ? 1 : 0];
            const rot = [mat3.rotationX, mat3.rotationY, mat3.rotationZ][ring.axis](ring.angleDeg * d2r);
            close(ring.frame, mat3.mul(parent, rot), 12);
            close(ring.axisWorld, mat3.apply(parent, e), 12);
            expect(ring.angleDeg).toBe(angles[ring.slider]);
          }
        }
  });

  it('fixed angles: the outer ring turns by a2 about o2 (the last fixed turn is the outermost)', () => {
    const rings = ringsOf('XYZ', 'fixed', [10, 20, 30]);
    expect(rings.map((r) => r.axis)).toEqual([2, 1, 0]);
    expect(rings.map((r) => r.slider)).toEqual([2, 1, 0]);
    // three.js oracle: XYZ fixed = R_z R_y R_x = three's intrinsic 'ZYX' with (z, y, x) angles.
    close(rings[2].frame, threeEulerMat([30, 20, 10], 'ZYX'));
  });

  it('ghost XYZ euler (30, 45, 60) = ZYX fixed (60, 45, 30) (@slide euler-fixed-conversion)', () => {
    const m = gimbalModel({ order: 'XYZ', kind: 'euler', angles: [30, 45, 60], demo: 'ghost' });
    expect(m.ghost).not.toBeNull();
    expect(m.ghost!.order).toBe('ZYX');
    expect(m.ghost!.kind).toBe('fixed');
    expect(m.ghost!.angles).toEqual([60, 45, 30]);
    expect(m.ghost!.same).toBe(true);
    expect(m.ghost!.difference).toBeLessThan(1e-12);
  });

  it('ZYX euler (90, 90, 90) = (0, 90, 0); also XYZ fixed; not XYZ euler nor ZYX fixed (@slide gimbal-lock)', () => {
    const zyx = gimbalModel({ order: 'ZYX', kind: 'euler', angles: [90, 90, 90], demo: 'equivalence' });
    expect(zyx.ghost!.angles).toEqual([0, 90, 0]);
    expect(zyx.ghost!.same).toBe(true);
    expect(zyx.lock).toBe('locked');
    expect(zyx.lockSign).toBe(-1);
    expect(zyx.lockNote).toContain('($a_0 - a_2$ 만 의미');
    expect(gimbalModel({ order: 'XYZ', kind: 'fixed', angles: [90, 90, 90], demo: 'equivalence' }).ghost!.same).toBe(true);
    expect(gimbalModel({ order: 'XYZ', kind: 'euler', angles: [90, 90, 90], demo: 'equivalence' }).ghost!.same).toBe(false);
    const zyxFixed = gimbalModel({ order: 'ZYX', kind: 'fixed', angles: [90, 90, 90], demo: 'equivalence' });
    expect(zyxFixed.ghost!.same).toBe(false);
    expect(zyxFixed.ghost!.difference).toBeCloseTo(2, 12); // the erratum: (90, 90, 90) = (0, 90, 180) there
    expect(maxDiff(zyxFixed.R, euler.toMat3([0, Math.PI / 2, Math.PI], 'ZYX', 'fixed'))).toBeLessThan(1e-12);
  });

  it('at lock the first and third sliders turn the object about the same world axis (every order, both kinds)', () => {
    for (const order of ORDERS)
      for (const kind of KINDS)
        for (const mid of euler.isProper(order) ? [0, 180] : [90, -90]) {
          const a: Vec3 = [rnd(), mid, rnd()];
          const m = gimbalModel({ order, kind, angles: a, demo: 'none' });
          expect(m.lock).toBe('locked');
          expect(m.outerInnerAngle).toBeLessThan(1e-6);
          // Turning the outer ring's slider by δ equals turning the inner ring's by lockSign·δ.
          const outer = m.rings[0].slider,
            inner = m.rings[2].slider;
          const b = [...a] as [number, number, number];
          const c = [...a] as [number, number, number];
          b[outer] += 17;
          c[inner] += m.lockSign * 17;
          expect(
            maxDiff(
              euler.toMat3(b.map((x) => x * d2r) as unknown as Vec3, order, kind),
              euler.toMat3(c.map((x) => x * d2r) as unknown as Vec3, order, kind),
            ),
          ).toBeLessThan(1e-12);
          // …and away from lock they do not.
          const f = [...a] as [number, number, number];
          f[1] = mid + 40;
          const g = [...f] as [number, number, number];
          const h = [...f] as [number, number, number];
          g[outer] += 17;
          h[inner] += m.lockSign * 17;
          expect(
            maxDiff(
              euler.toMat3(g.map((x) => x * d2r) as unknown as Vec3, order, kind),
              euler.toMat3(h.map((x) => x * d2r) as unknown as Vec3, order, kind),
            ),
          ).toBeGreaterThan(1e-3);
        }
  });

  it('lock levels: free at 30°, near within 10° of the singularity, locked exactly there', () => {
    expect(gimbalModel({ order: 'ZYX', kind: 'euler', angles: [0, 30, 0], demo: 'none' }).lock).toBe('free');
    expect(gimbalModel({ order: 'ZYX', kind: 'euler', angles: [0, 85, 0], demo: 'none' }).lock).toBe('near');
    expect(gimbalModel({ order: 'ZYX', kind: 'euler', angles: [0, 79, 0], demo: 'none' }).lock).toBe('free');
    expect(gimbalModel({ order: 'ZXZ', kind: 'euler', angles: [0, 5, 0], demo: 'none' }).lock).toBe('near');
    expect(gimbalModel({ order: 'ZXZ', kind: 'euler', angles: [0, 90, 0], demo: 'none' }).lock).toBe('free');
    expect(NEAR_LOCK).toBeCloseTo(Math.sin(10 * d2r), 15);
    expect(gimbalModel({ order: 'ZYX', kind: 'euler', angles: [0, 30, 0], demo: 'none' }).lockNote).toContain('gimbal lock 아님');
  });

  it('lock pose: 90° for Tait-Bryan, 0° for proper Euler orders', () => {
    expect(lockPose('ZYX', [45, 30, 20])).toEqual([45, 90, 20]);
    expect(lockPose('ZXZ', [45, 30, 20])).toEqual([45, 0, 20]);
    for (const order of ORDERS)
      expect(gimbalModel({ order, kind: 'euler', angles: lockPose(order, [12, 34, 56]), demo: 'lock' }).lock).toBe('locked');
  });

  it('step-through: angle i moves during t in [i, i + 1]', () => {
    expect(partialAngles([30, 45, 60], 0)).toEqual([0, 0, 0]);
    expect(partialAngles([30, 45, 60], 0.5)).toEqual([15, 0, 0]);
    expect(partialAngles([30, 45, 60], 1.5)).toEqual([30, 22.5, 0]);
    expect(partialAngles([30, 45, 60], 3)).toEqual([30, 45, 60]);
  });

  it('no ghost without a demo; ghost and equivalence give one', () => {
    expect(ghostAngles({ order: 'XYZ', kind: 'euler', angles: [1, 2, 3], demo: 'none' })).toBeNull();
    expect(ghostAngles({ order: 'XYZ', kind: 'euler', angles: [1, 2, 3], demo: 'lock' })).toBeNull();
    expect(gimbalModel({ order: 'XYZ', kind: 'euler', angles: [1, 2, 3], demo: 'none' }).ghost).toBeNull();
  });

  it('never NaN', () => {
    for (const order of ORDERS as readonly EulerOrder[]) {
      const m = gimbalModel({ order, kind: 'fixed', angles: [180, -180, 180], demo: 'ghost' });
      [...m.R, m.lockDistance, m.outerInnerAngle, ...m.rings.flatMap((r) => [...r.axisWorld])].forEach((x) =>
        expect(Number.isFinite(x)).toBe(true),
      );
    }
  });
  describe('the "90,90,90 = 0,90,0" demo (issue 11)', () => {
    /** Oracle: three.js rotations multiplied in the kind's order (Euler: R_o0 R_o1 R_o2, Fixed: R_o2 R_o1 R_o0). */
    const oracle = (a: Vec3, order: EulerOrder, kind: EulerKind): Mat3 => {
      const rot = (axis: string, deg: number) =>
        new Matrix4()[axis === 'X' ? 'makeRotationX' : axis === 'Y' ? 'makeRotationY' : 'makeRotationZ'](deg * d2r);
      const ms = [0, 1, 2].map((i) => rot(order[i], a[i]));
      const [m0, m1, m2] = kind === 'euler' ? ms : [ms[2], ms[1], ms[0]];
      return upper3(m0.multiply(m1).multiply(m2));
    };
    it('picking it in the menu sets the sliders to (90, 90, 90), as the button does', () => {
      expect(EQUIVALENCE.from).toEqual([90, 90, 90]);
      expect(demoAngles('equivalence', 'XYZ', [30, 30, 30])).toEqual([90, 90, 90]);
      expect(demoAngles('equivalence', 'ZYX', [0, 0, 0])).toEqual([90, 90, 90]);
      expect(demoAngles('lock', 'ZYX', [30, 45, 20])).toEqual([30, 90, 20]);
      expect(demoAngles('lock', 'ZXZ', [30, 45, 20])).toEqual([30, 0, 20]);
      expect(demoAngles('ghost', 'XYZ', [30, 45, 60])).toEqual([30, 45, 60]);
    });
    it('the equality holds for exactly the order/kind pairs the hint lists (matrix products of three.js as the oracle)', () => {
      const pairs = sameOrientationPairs(EQUIVALENCE.from, EQUIVALENCE.to);
      const expected = ORDERS.flatMap((order) =>
        KINDS.filter((kind) => maxDiff(oracle(EQUIVALENCE.from, order, kind), oracle(EQUIVALENCE.to, order, kind)) < 1e-9).map((kind) => ({
          order,
          kind,
        })),
      );
      expect(pairs).toEqual(expected);
      // The slide's case and its mirror; not z-y-x fixed (the erratum), and no proper order.
      expect(pairs).toContainEqual({ order: 'ZYX', kind: 'euler' });
      expect(pairs).toContainEqual({ order: 'XYZ', kind: 'fixed' });
      expect(pairs).not.toContainEqual({ order: 'ZYX', kind: 'fixed' });
      expect(pairs.some((p) => euler.isProper(p.order))).toBe(false);
      expect(pairs.length).toBe(6);
    });
  });
});

describe('euler-gimbal captions near the lock', () => {
  it('a₁ = 89.9999°: "R_y(89.9999°)", |cos a₁| = 1.7×10⁻⁶ and "근접" — not "R_y(90°)" with |cos a₁| = 0.000 (all inline TeX)', () => {
    const angles: [number, number, number] = [30, 89.9999, 20];
    const m = gimbalModel({ order: 'ZYX', kind: 'euler', angles, demo: 'none' });
    expect(m.lock).toBe('near');
    expect(m.lockDistance).toBeCloseTo(Math.cos((89.9999 * Math.PI) / 180), 15);
    expect(m.lockNote).toBe(
      'gimbal lock 근접 ($|\\cos a_1| = 1.7 \\times 10^{-6}$, lock 은 $a_1 = \\pm 90^\\circ$): 바깥 링(z)과 안쪽 링(x)의 축이 거의 겹칩니다.',
    );
    expect(productCaption('ZYX', 'euler', angles)).toBe('ZYX Euler (moving axes): $R = R_z(30^\\circ) R_y(89.9999^\\circ) R_x(20^\\circ)$');
    // exactly at the lock: locked, and the caption says 90°
    const at = gimbalModel({ order: 'ZYX', kind: 'euler', angles: [30, 90, 20], demo: 'none' });
    expect(at.lock).toBe('locked');
    expect(at.lockNote).toMatch(/^gimbal lock \(\$\|\\cos a_1\| = 0\.000\$\)/);
    expect(productCaption('ZYX', 'euler', [30, 90, 20])).toBe(
      'ZYX Euler (moving axes): $R = R_z(30^\\circ) R_y(90^\\circ) R_x(20^\\circ)$',
    );
    // proper orders: |sin a₁| near 0°
    const zxz = gimbalModel({ order: 'ZXZ', kind: 'euler', angles: [10, 0.0001, 20], demo: 'none' });
    expect(zxz.lock).toBe('near');
    expect(zxz.lockNote).toContain('$|\\sin a_1| = 1.7 \\times 10^{-6}$, lock 은 $a_1 = 0^\\circ$ 또는 $180^\\circ$');
    expect(lockMeasureText(0.25, 'free')).toBe('0.250');
  });

  it('the sliders are named a₀, a₁, a₂ as on the slides and in the converter', () => {
    expect(sliderName('ZYX', 'euler', 1)).toBe('a₁: y′ 축 (°)');
    expect(sliderName('XYZ', 'fixed', 0)).toBe('a₀: 고정 X 축 (°)');
    expect(SCENES['euler-gimbal'].params.a0.label).toEqual({ ko: 'a₀ (°)', en: 'a₀ (°)' });
  });
});
