import { describe, expect, it } from 'vitest';
import { CatmullRomCurve3, CubicBezierCurve3, Vector3 } from 'three';
import {
  CURVES,
  DEFAULT_POINTS,
  DEFAULT_TANGENTS,
  KEY_QUATS,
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
});
