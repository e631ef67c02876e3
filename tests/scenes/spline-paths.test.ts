import { describe, expect, it } from 'vitest';
import { CatmullRomCurve3, CubicBezierCurve3, Quaternion, Vector3 } from 'three';
import {
  CURVES,
  DEFAULT_POINTS,
  DEFAULT_TANGENTS,
  KEY_QUATS,
  angularSpeed,
  angularSpeedJumps,
  clampPoint,
  hermiteCurve,
  interpolates,
  joints,
  kinks,
  pose,
  position,
  sampleCurve,
  speedProfile,
  velocity,
} from '../../src/scenes/spline-paths/logic';
import { quat, spline, vec, type Vec3 } from '../../src/math';
import { CAPTIONS, DIGITS } from '../../src/scenes/spline-paths/text';

const P = DEFAULT_POINTS;
const M = DEFAULT_TANGENTS;
const expectVec = (a: Vec3, b: Vec3, d = 9) => a.forEach((v, i) => expect(v).toBeCloseTo(b[i], d));

describe('spline-paths scene model', () => {
  it('end points: linear, Hermite, Catmull-Rom and Bézier start at p0 and end at p4; the B-spline does not', () => {
    for (const c of ['linear', 'hermite', 'catmull-rom', 'bezier'] as const) {
      expectVec(position(c, P, M, 0), P[0]);
      expectVec(position(c, P, M, 1), P[4]);
    }
    expect(vec.distance(position('bspline', P, M, 0), P[0])).toBeGreaterThan(0.1);
    // Uniform cubic B-spline starts at (p0 + 4p1 + p2)/6.
    expectVec(position('bspline', P, M, 0), vec.scale(vec.add(vec.add(P[0], vec.scale(P[1], 4)), P[2]), 1 / 6));
  });
  it('interpolating curves pass through every keyframe at t = i/4; Bézier misses the inner ones', () => {
    for (const c of CURVES.filter(interpolates)) P.forEach((p, i) => expectVec(position(c, P, M, i / 4), p));
    expect(vec.distance(position('bezier', P, M, 0.5), P[2])).toBeGreaterThan(0.1);
    expect(interpolates('bspline')).toBe(false);
  });
  it('linear has kinks at the keys (direction turns ~100°, speed jumps); the splines are C¹ there', () => {
    const lin = kinks('linear', P, M);
    expect(lin.map((k) => k.t)).toEqual([0.25, 0.5, 0.75]);
    lin.forEach((k) => expect(k.turnDeg).toBeGreaterThan(60));
    expect(Math.max(...lin.map((k) => Math.abs(k.speedJump)))).toBeGreaterThan(1);
    for (const c of ['hermite', 'bspline', 'catmull-rom'] as const) {
      for (const k of kinks(c, P, M)) {
        expect(k.turnDeg).toBeLessThan(0.01);
        expect(Math.abs(k.speedJump)).toBeLessThan(1e-3);
      }
    }
    expect(joints('bezier', 5)).toEqual([]);
    expect(joints('bspline', 5)).toEqual([0.5]);
  });
  it('speed |dp/dt| from the math derivatives matches a finite difference of the position', () => {
    for (const c of CURVES)
      for (const t of [0.1, 0.37, 0.62, 0.9]) {
        const h = 1e-6;
        const fd = vec.scale(vec.sub(position(c, P, M, t + h), position(c, P, M, t - h)), 1 / (2 * h));
        expectVec(velocity(c, P, M, t), fd, 4);
      }
    const prof = speedProfile('linear', P, M, 'slerp');
    // The polyline's speed is piecewise constant: 4·|p_{i+1} − p_i| on segment i.
    expect(prof.speed[10]).toBeCloseTo(4 * vec.distance(P[0], P[1]), 9);
    expect(prof.speed[190]).toBeCloseTo(4 * vec.distance(P[3], P[4]), 9);
    expect(prof.maxSpeed).toBeCloseTo(Math.max(...[0, 1, 2, 3].map((i) => 4 * vec.distance(P[i], P[i + 1]))), 9);
  });
  it('agrees with three.js: CatmullRomCurve3 (uniform) inside, CubicBezierCurve3 for a 4-point Bézier', () => {
    const curve = new CatmullRomCurve3(
      P.map((p) => new Vector3(...p)),
      false,
      'catmullrom',
      0.5,
    );
    // getPoint(t) uses the uniform parameter (getPointAt would be arc length); its ends extrapolate p₋₁ = 2p₀ − p₁ as ours do.
    for (const t of [0.3, 0.5, 0.6]) {
      const e = curve.getPoint(t);
      expectVec(position('catmull-rom', P, M, t), [e.x, e.y, e.z], 9);
    }
    const four = P.slice(0, 4);
    const bz = new CubicBezierCurve3(...(four.map((p) => new Vector3(...p)) as [Vector3, Vector3, Vector3, Vector3]));
    for (const t of [0, 0.25, 0.7, 1]) {
      const e = bz.getPoint(t);
      expectVec(position('bezier', four, M, t), [e.x, e.y, e.z], 12);
    }
  });
  it('Hermite uses its own tangents: dp/du at the keys is m_i', () => {
    for (let i = 0; i < 5; i++) {
      const t = Math.min(i, 3) / 4 + (i === 4 ? 0.25 : 0);
      const v = velocity('hermite', P, M, t);
      expectVec(vec.scale(v, 1 / 4), M[i], 9);
    }
    expectVec(hermiteCurve(P, M, 0.125), spline.hermite(P[0], M[0], P[1], M[1], 0.5), 12);
  });
  it('orientation: keys at t = i/4 for slerp and squad; squad has no angular-speed jumps, slerp does', () => {
    for (const o of ['slerp', 'squad'] as const)
      KEY_QUATS.forEach((k, i) => expect(quat.approxEqualRotation(pose('linear', o, P, M, i / 4).orientation, k, 1e-9)).toBe(true));
    const js = angularSpeedJumps('slerp', KEY_QUATS);
    const jq = angularSpeedJumps('squad', KEY_QUATS);
    expect(Math.max(...js.map(Math.abs))).toBeGreaterThan(10);
    expect(Math.max(...jq.map(Math.abs))).toBeLessThan(1);
    // Consecutive keys are less than 180° apart, so the short way is unambiguous.
    for (let i = 0; i < 4; i++) expect(quat.angleBetween(KEY_QUATS[i], KEY_QUATS[i + 1])).toBeLessThan(Math.PI * 0.75);
  });
  it('pose: box matrix from the orientation and the position; sampled curves have fixed length', () => {
    const p = pose('catmull-rom', 'squad', P, M, 0.4);
    expect(p.matrix[3]).toBeCloseTo(p.position[0], 15);
    expect(p.speed).toBeGreaterThan(0);
    for (const c of CURVES) expect(sampleCurve(c, P, M)).toHaveLength(161);
  });
  it('garbage stays finite: clamped points, clamped t', () => {
    expect(clampPoint([NaN, 99, -99])).toEqual([0, 5, -5]);
    for (const c of CURVES) {
      const p = pose(c, 'slerp', P, M, NaN);
      p.matrix.forEach((v) => expect(Number.isFinite(v)).toBe(true));
    }
    // All points on top of each other: no NaN, speed 0.
    const same: Vec3[] = [
      [1, 1, 1],
      [1, 1, 1],
      [1, 1, 1],
      [1, 1, 1],
      [1, 1, 1],
    ];
    for (const c of CURVES) {
      expect(
        speedProfile(
          c,
          same,
          M.map(() => [0, 0, 0] as Vec3),
          'squad',
        ).maxSpeed,
      ).toBeCloseTo(0, 12);
    }
  });
  describe('piecewise slerp at a key: each side on its own, the jump drawn as a jump (issue 11)', () => {
    // Oracle: three.js's angle between the keys; slerp turns at a constant rate, 4 segments over t ∈ [0, 1].
    const three = (q: (typeof KEY_QUATS)[number]) => new Quaternion(q.x, q.y, q.z, q.w);
    const rates = [0, 1, 2, 3].map((i) => ((three(KEY_QUATS[i]).angleTo(three(KEY_QUATS[i + 1])) * 180) / Math.PI) * 4);
    it("|ω| just before and just after t = 0.25 are the two segments' rates (320°/t and 306°/t), not a blend", () => {
      expect(rates[0]).toBeCloseTo(320, 0);
      expect(rates[1]).toBeCloseTo(306, 0);
      for (let k = 1; k < 4; k++) {
        expect(angularSpeed('slerp', KEY_QUATS, k / 4, 'before')).toBeCloseTo(rates[k - 1], 3);
        expect(angularSpeed('slerp', KEY_QUATS, k / 4, 'after')).toBeCloseTo(rates[k], 3);
      }
      expect(pose('linear', 'slerp', P, M, 0.25).angularSpeedBefore).toBeCloseTo(rates[0], 3);
      expect(pose('linear', 'slerp', P, M, 0.25).angularSpeed).toBeCloseTo(rates[1], 3);
      // Sibling: the polyline's speed at a key, before and after (segment lengths × 4).
      expect(pose('linear', 'slerp', P, M, 0.25).speedBefore).toBeCloseTo(vec.distance(P[0], P[1]) * 4, 6);
      expect(pose('linear', 'slerp', P, M, 0.25).speed).toBeCloseTo(vec.distance(P[1], P[2]) * 4, 6);
      // Near a key (closer than the difference step), still the rate of t's own segment.
      expect(angularSpeed('slerp', KEY_QUATS, 0.25 - 1e-6)).toBeCloseTo(rates[0], 3);
      expect(angularSpeed('slerp', KEY_QUATS, 0.25 + 1e-6)).toBeCloseTo(rates[1], 3);
    });
    it('the plotted |ω| of piecewise slerp is piecewise constant: no false notch at the keys', () => {
      const prof = speedProfile('linear', P, M, 'slerp');
      prof.t.forEach((t, i) => {
        const seg = Math.min(3, Math.floor(t * 4 + (i + 1 < prof.t.length && prof.t[i + 1] === t ? -1e-9 : 0)));
        expect(prof.angular[i]).toBeCloseTo(rates[Math.max(0, seg)], 2);
      });
      expect(Math.min(...prof.angular)).toBeCloseTo(Math.min(...rates), 2);
    });
    it('each key and each joint is sampled twice, before and after, so the plot draws a vertical jump', () => {
      const prof = speedProfile('linear', P, M, 'slerp');
      for (const tk of [0.25, 0.5, 0.75]) {
        const at = prof.t.flatMap((t, i) => (t === tk ? [i] : []));
        expect(at.length).toBe(2);
        expect(at[1]).toBe(at[0] + 1);
        // The polyline's speed jumps there too: before = segment i−1's length·4, after = segment i's.
        const seg = (i: number) => vec.distance(P[i], P[i + 1]) * 4;
        expect(prof.speed[at[0]]).toBeCloseTo(seg(tk * 4 - 1), 6);
        expect(prof.speed[at[1]]).toBeCloseTo(seg(tk * 4), 6);
      }
      // t is sorted and covers [0, 1].
      expect(prof.t[0]).toBe(0);
      expect(prof.t[prof.t.length - 1]).toBe(1);
      prof.t.forEach((t, i) => i > 0 && expect(t).toBeGreaterThanOrEqual(prof.t[i - 1]));
      expect(prof.speed.length).toBe(prof.t.length);
    });
  });
});

describe('spline-paths captions', () => {
  it('the formulas in the captions are inline TeX: B = C t + A(1 − t), m_i, C², never plain "mᵢ" or "C²"', () => {
    expect(CAPTIONS.linear).toBe('linear: 키프레임을 직선으로 잇기 ($B = C\\,t + A(1 - t)$ 를 구간마다)');
    expect(CAPTIONS.hermite).toContain('접선 $m_i$ 로');
    expect(CAPTIONS.bspline).toContain('$C^2$ 로 매끄러움');
    expect(Object.values(CAPTIONS).join(' ')).not.toMatch(/[ᵢ²·]/);
    expect(DIGITS).toBe(2);
  });
});
