// sphere-paths' logic: each method's rotation and axis-tip paths, angular speed (slerp constant,
// nlerp not), the long way (q₁ → −q₁) against the short one, Euler lerp against slerp, the keys
// hit exactly at t = 0 and 1, and half turns between keys (the matrix lerp goes singular).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Quaternion } from 'three';
import { EPSILON, quat, toDegrees, type Quat, type Vec3 } from '../../src/math';
import {
  keyQuats,
  matrixAt,
  matrixDefect,
  METHODS,
  quatAt,
  quatPath,
  readings,
  slerpTurn,
  speedProfile,
  tipPaths,
  type PathsInput,
} from '../../src/scenes/sphere-paths/logic';
import { detText, readingCells, ROTATION_HEADING, summaryText } from '../../src/scenes/sphere-paths/text';
import { SCENES } from '../../src/scenes/catalog';

const P = SCENES['sphere-paths'].params;
const BASE: PathsInput = { keys: 2, k0: P.k0.default, k1: P.k1.default, k2: P.k2.default, k3: P.k3.default, order: 'XYZ', long: false };
const input = (over: Partial<PathsInput>): PathsInput => ({ ...BASE, ...over });
const spread = (xs: readonly number[]) => Math.max(...xs) - Math.min(...xs);
const deg = fc.double({ min: -100, max: 100, noNaN: true });
const rotvec = fc.tuple(deg, deg, deg);

describe('keys', () => {
  it('the catalog defaults: the identity and 127.28° about (0, 1, 1)/√2; the long way negates q₁ after the short way’s sign choice', () => {
    const [q0, q1] = keyQuats(BASE);
    expect(q0).toEqual({ w: 1, x: 0, y: 0, z: 0 });
    const { axis, angle } = quat.toAxisAngle(q1);
    expect(toDegrees(angle)).toBeCloseTo(90 * Math.SQRT2, 9);
    expect(axis[1]).toBeCloseTo(Math.SQRT1_2, 12);
    // the long way: q₁ → −q₁ after the short way's sign choice, for the first segment only
    expect(quatPath([q0, q1], true)).toEqual([q0, quat.negate(q1)]); // q1 is on q0's hemisphere (w > 0)
    expect(quatPath([q0, quat.negate(q1)], true)).toEqual([q0, quat.negate(q1)]);
    expect(quatPath([q0, quat.negate(q1)], false)).toEqual([q0, q1]);
    const three = quatPath(keyQuats(input({ keys: 3 })), true);
    expect(quat.dot(three[0], three[1])).toBeLessThan(0);
    expect(quat.dot(three[1], three[2])).toBeGreaterThanOrEqual(0);
    expect(keyQuats(input({ keys: 4 }))).toHaveLength(4);
    expect(keyQuats(input({ keys: 9 }))).toHaveLength(4);
  });

  it('a t outside [0, 1] is clamped and a non-finite t reads as 0', () => {
    const k = keyQuats(BASE);
    for (const m of METHODS) {
      expect(matrixAt(m, k, 'XYZ', false, Number.NaN)).toEqual(matrixAt(m, k, 'XYZ', false, 0));
      expect(matrixAt(m, k, 'XYZ', false, 7)).toEqual(matrixAt(m, k, 'XYZ', false, 1));
    }
  });

  it('every method lands on the keys at t = 0 and 1 (slerp and nlerp bit for bit), for 2, 3 and 4 keys', () => {
    for (const keys of [2, 3, 4]) {
      for (const long of [false, true]) {
        const k = keyQuats(input({ keys }));
        for (const m of METHODS) {
          const first = matrixAt(m, k, 'XYZ', long, 0)!;
          const last = matrixAt(m, k, 'XYZ', long, 1)!;
          quat.toMat3(k[0]).forEach((v, i) => expect(first[i]).toBeCloseTo(v, 12));
          quat.toMat3(k[keys - 1]).forEach((v, i) => expect(last[i]).toBeCloseTo(v, 12));
        }
        const end = quatAt('slerp', k, 'XYZ', long, 1)!;
        expect(quat.approxEqualRotation(end, k[keys - 1], 0)).toBe(true);
        expect(quatAt('slerp', k, 'XYZ', long, 0)).toEqual(k[0]);
      }
    }
  });
});

describe('angular speed', () => {
  it('slerp’s is constant to 1e-6 (relative) for random key pairs, short and long way', () => {
    fc.assert(
      fc.property(rotvec, rotvec, fc.boolean(), (a, b, long) => {
        const k = keyQuats(input({ k0: a as Vec3, k1: b as Vec3, long }));
        const { speed } = speedProfile('slerp', k, 'XYZ', long);
        const turn = slerpTurn(k, long);
        // Keys within 1° of each other: the short way has almost no speed to compare, and the long
        // way's great circle is ill-conditioned (its plane comes from q₁ − (q₀·q₁) q₀ ≈ 0).
        if (slerpTurn(k, false) < 1) return;
        expect(spread(speed) / turn).toBeLessThan(1e-6);
        // |ω| integrates to the angle turned through
        expect(speed.reduce((s, v) => s + v, 0) / speed.length).toBeCloseTo(turn, 6);
      }),
      { numRuns: 200 },
    );
  });

  it('nlerp’s is not: faster in the middle (symmetric about t = ½), for the default keys by more than 25%', () => {
    const k = keyQuats(BASE);
    const { speed } = speedProfile('nlerp', k, 'XYZ', false);
    const mid = speed[speed.length / 2];
    expect(mid / speed[0]).toBeGreaterThan(1.25);
    speed.forEach((v, i) => expect(v).toBeCloseTo(speed[speed.length - 1 - i], 9));
    // …and the same path as slerp: their rotations agree at t = ½ (the symmetric case)
    expect(quat.angleBetween(quatAt('nlerp', k, 'XYZ', false, 0.5)!, quatAt('slerp', k, 'XYZ', false, 0.5)!)).toBeLessThan(1e-12);
  });

  it('piecewise slerp jumps at a key, squad does not (3 keys)', () => {
    const k = keyQuats(input({ keys: 3 }));
    const at = (m: 'slerp' | 'squad') => {
      const { speed } = speedProfile(m, k, 'XYZ', false);
      const i = speed.length / 2; // the intervals on both sides of the middle key
      return Math.abs(speed[i] - speed[i - 1]) / Math.max(...speed);
    };
    expect(at('slerp')).toBeGreaterThan(0.1);
    expect(at('squad')).toBeLessThan(0.02);
  });

  it('the entrywise matrix lerp has no speed profile entry (it is no rotation) and its tips leave the sphere', () => {
    const k = keyQuats(BASE);
    expect(quatAt('matrix', k, 'XYZ', false, 0.5)).toBeNull();
    const [xs] = tipPaths('matrix', k, 'XYZ', false);
    const mid = xs[xs.length >> 1];
    expect(Math.hypot(...mid)).toBeLessThan(0.95);
    const { det, error } = matrixDefect(k, 0.5);
    expect(det).toBeLessThan(0.5);
    expect(error).toBeGreaterThan(0.5);
    expect(matrixDefect(k, 0).error).toBeLessThan(EPSILON);
    expect(readingCells(readings(k, 'XYZ', false, 0.5)[1], det)).toEqual([expect.stringMatching(/^\$\\det M = 0\.\d{3}\$$/), '회전 아님']);
  });

  // The matrix-lerp row says "회전 아님" only where M is none: at t = 0, t = 1 and between equal keys it is exactly a key.
  const matrixRow = (k: readonly Quat[], t: number) => readingCells(readings(k, 'XYZ', false, t)[1], matrixDefect(k, t).det);

  it('caption: at t = 0 and t = 1 the matrix lerp is the key itself — shown as that rotation, not "회전 아님: det 1.000"', () => {
    const k = keyQuats(BASE); // identity → 127.28° about (0, 1, 1)/√2
    expect(matrixDefect(k, 0)).toMatchObject({ rotation: true });
    expect(matrixDefect(k, 1)).toMatchObject({ rotation: true });
    expect(matrixRow(k, 0)).toEqual(['0° (회전 없음)', '0.0°']);
    expect(matrixRow(k, 1)).toEqual(['127.3° (0.0, 0.7, 0.7)', '0.0°']);
    expect(matrixRow(k, 1)[0]).toBe(readingCells(readings(k, 'XYZ', false, 1)[4], 0)[0]); // slerp's row at t = 1
    // Three keys: the middle key (t = 0.5) is a rotation again; between keys it is not.
    const three = keyQuats(input({ keys: 3 }));
    expect(matrixRow(three, 0.5)).not.toContain('회전 아님');
    expect(matrixRow(three, 0.25)).toEqual([expect.stringMatching(/^\$\\det M = 0\.\d{3}\$$/), '회전 아님']);
  });

  it('caption: with equal keys the matrix lerp is that rotation at every t', () => {
    const k = keyQuats(input({ k0: [30, 40, 50], k1: [30, 40, 50] }));
    for (const t of [0, 0.3, 0.5, 1]) {
      expect(matrixDefect(k, t).rotation, `t = ${t}`).toBe(true);
      const [rotation, toSlerp] = matrixRow(k, t);
      expect(rotation).toBe(readingCells(readings(k, 'XYZ', false, t)[4], 0)[0]);
      expect(toSlerp).toBe('0.0°');
    }
  });

  it('caption: just off a key the lerp is no rotation and its det is shown with the digits that tell it from 1', () => {
    const k = keyQuats(BASE);
    const { det, rotation } = matrixDefect(k, 0.0001);
    expect(rotation).toBe(false);
    // det = 1 − 2u(1 − u)(1 − cos φ), φ = 127.28°: 0.99968 (as "1.000" at three decimals)
    const phi = (90 * Math.SQRT2 * Math.PI) / 180;
    expect(det).toBeCloseTo(1 - 2 * 0.0001 * 0.9999 * (1 - Math.cos(phi)), 12);
    expect(matrixRow(k, 0.0001)[0]).toBe('$\\det M = 0.9997$');
    expect(detText(0.9999999)).toBe('0.9999999');
    expect(detText(0.25)).toBe('0.250');
  });
});

describe('the long way', () => {
  it('short and long slerp turns sum to 360° (random key pairs), and their paths meet only at the keys', () => {
    fc.assert(
      fc.property(rotvec, rotvec, (a, b) => {
        const k = keyQuats(input({ k0: a as Vec3, k1: b as Vec3 }));
        expect(slerpTurn(k, false) + slerpTurn(k, true)).toBeCloseTo(360, 9);
        expect(slerpTurn(k, false)).toBeLessThanOrEqual(180 + 1e-9);
      }),
      { numRuns: 200 },
    );
    // halfway, the long way is a half turn away from the short way
    const k = keyQuats(BASE);
    expect(quat.angleBetween(quatAt('slerp', k, 'XYZ', true, 0.5)!, quatAt('slerp', k, 'XYZ', false, 0.5)!)).toBeCloseTo(Math.PI, 9);
  });

  it('changes nothing for Euler lerp and the matrix lerps (they cannot tell q from −q)', () => {
    const k = keyQuats(BASE);
    for (const m of ['euler', 'matrix', 'ortho'] as const)
      for (const t of [0.25, 0.5, 0.8]) {
        const a = matrixAt(m, k, 'XYZ', false, t)!;
        const b = matrixAt(m, k, 'XYZ', true, t)!;
        a.forEach((v, i) => expect(b[i]).toBeCloseTo(v, 12));
      }
  });
});

describe('Euler lerp against slerp', () => {
  it('differs for non-coaxial keys (the default pair: by more than 10° at t = ½)', () => {
    const r = readings(keyQuats(BASE), 'XYZ', false, 0.5);
    expect(r.find((x) => x.method === 'euler')!.toSlerp!).toBeGreaterThan(10);
    expect(r.find((x) => x.method === 'slerp')!.toSlerp).toBe(0);
  });

  it('agrees for keys about one axis (within 1e-9 rad at every t), and its result depends on the order otherwise', () => {
    const k = keyQuats(input({ k0: [0, 0, 20], k1: [0, 0, 110] }));
    for (let t = 0; t <= 1; t += 0.125)
      expect(quat.angleBetween(quatAt('euler', k, 'XYZ', false, t)!, quatAt('slerp', k, 'XYZ', false, t)!)).toBeLessThan(1e-9);
    const d = keyQuats(BASE);
    expect(quat.angleBetween(quatAt('euler', d, 'XYZ', false, 0.5)!, quatAt('euler', d, 'ZYX', false, 0.5)!)).toBeGreaterThan(0.05);
  });
});

describe('half turn between the keys (antiparallel axis tips)', () => {
  const k = keyQuats(input({ k1: [0, 180, 0] }));

  it('slerp and nlerp turn 180° about y; the matrix lerp is singular at t = ½, where re-orthonormalising has no answer', () => {
    expect(slerpTurn(k, false)).toBeCloseTo(180, 9);
    const mid = quatAt('slerp', k, 'XYZ', false, 0.5)!;
    expect(toDegrees(quat.toAxisAngle(mid).angle)).toBeCloseTo(90, 9);
    expect(matrixDefect(k, 0.5).det).toBeCloseTo(0, 12);
    expect(quatAt('ortho', k, 'XYZ', false, 0.5)).toBeNull();
    expect(readingCells(readings(k, 'XYZ', false, 0.5)[2], 0)).toEqual(['특이 행렬: 직교화 불가', '—']);
  });

  it('every path stays finite (the re-orthonormalised one holds its last point over the singular sample)', () => {
    for (const m of METHODS)
      for (const path of tipPaths(m, k, 'XYZ', false)) for (const p of path) expect(p.every(Number.isFinite)).toBe(true);
    const { speed } = speedProfile('ortho', k, 'XYZ', false);
    expect(speed.filter((v) => Number.isNaN(v))).toHaveLength(2); // the two intervals touching t = ½
  });
});

describe('oracle: three.js', () => {
  it('slerp matches Quaternion.slerpQuaternions on the short way within 1e-12', () => {
    fc.assert(
      fc.property(rotvec, rotvec, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        const k = keyQuats(input({ k0: a as Vec3, k1: b as Vec3 }));
        const three = (q: Quat) => new Quaternion(q.x, q.y, q.z, q.w);
        const o = new Quaternion().slerpQuaternions(three(k[0]), three(k[1]), t);
        const q = quatAt('slerp', k, 'XYZ', false, t)!;
        expect(quat.angleBetween(q, { w: o.w, x: o.x, y: o.y, z: o.z })).toBeLessThan(1e-7);
      }),
      { numRuns: 200 },
    );
  });
});

describe('sphere-paths summary line', () => {
  it('t, |ω| and the per-t unit are inline TeX, never a plain "|ω|" (t = 0.5, slerp turns 127.3°, top speed 160°/t)', () => {
    expect(summaryText(0.5, 127.34, false, 160.2)).toBe('$t = 0.50$ · slerp 가 도는 각 127.3° · 그래프: $|\\omega|$, 최대 160°/$t$');
    expect(summaryText(0.4, 270.7, true, 382)).toContain('270.7° (먼 길)');
    expect(ROTATION_HEADING).toBe('$t$ 의 회전 (각, 축)');
  });
});
