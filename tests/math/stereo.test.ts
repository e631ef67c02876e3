// Stereographic projection from −1 (src/math/stereo.ts): against independent formulas (three.js's
// Ray.intersectPlane for S², tan(θ/4)·r̂ from the axis-angle form for S³, tan(φ/2) for the circle),
// and property tests (fast-check): projection ∘ lift = identity both ways, great circles through ±1
// map to lines through the origin, other great circles to circles, w = 0 to the unit sphere.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Plane, Ray, Vector3 } from 'three';
import { complex, quat, stereo, vec, type Quat, type Vec3 } from '../../src/math';
import { deg, expectClose, q4, randomQuat, randomUnitVec, rng } from './helpers';

const RUNS = { numRuns: 500, seed: 7 };
const num = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
const vec3 = (s: number) => fc.tuple(num(-s, s), num(-s, s), num(-s, s)).map((v) => v as Vec3);
const unitVec3 = vec3(1)
  .filter((v) => vec.length(v) > 1e-3)
  .map(vec.normalize);
const unitQuat = fc
  .tuple(num(-1, 1), num(-1, 1), num(-1, 1), num(-1, 1))
  .map(([w, x, y, z]) => quat.create(w, x, y, z))
  .filter((q) => quat.norm(q) > 1e-3)
  .map(quat.normalize);

/** |a − b| relative to the larger of |a|, |b| and 1. */
const relErr = (a: readonly number[], b: readonly number[]) =>
  Math.hypot(...a.map((x, i) => x - b[i])) / Math.max(1, Math.hypot(...a), Math.hypot(...b));

describe('stereo: independent formulas', () => {
  it('S³: projectS3(cos θ/2, sin θ/2·r̂) = tan(θ/4)·r̂ (1000 random unit quaternions, by way of toAxisAngle)', () => {
    const r = rng(31);
    for (let n = 0; n < 1000; n++) {
      const q = randomQuat(r);
      if (q.w < -0.999) continue;
      const { axis, angle } = quat.toAxisAngle(q);
      const p = stereo.projectS3(q)!;
      expect(relErr(p, vec.scale(axis, Math.tan(angle / 4)))).toBeLessThan(1e-12);
    }
  });

  it('S²: the ray from −1 through the point meets the plane w = 0 where projectS2 says (three.js Ray.intersectPlane)', () => {
    const r = rng(32);
    // three's (x, y, z) hold our [w, x, y]: the plane w = 0 is x = 0, the pole −1 is (−1, 0, 0).
    const plane = new Plane(new Vector3(1, 0, 0), 0);
    const hit = new Vector3();
    for (let n = 0; n < 1000; n++) {
      const p = randomUnitVec(r);
      if (p[0] < -0.999) continue;
      const from = new Vector3(-1, 0, 0);
      const ray = new Ray(from, new Vector3(...p).sub(from).normalize());
      expect(ray.intersectPlane(plane, hit)).not.toBeNull();
      const s = stereo.projectS2(p)!;
      expect(relErr(s, [hit.y, hit.z])).toBeLessThan(1e-12);
      expectClose(stereo.liftS2(s), p, 1e-12);
    }
  });

  it('circle: e^{iφ} ↦ tan(φ/2); 1 ↦ 0, ±i ↦ ±1, −1 ↦ null (infinity)', () => {
    for (let d = -179; d <= 179; d += 7) expect(stereo.projectCircle(complex.fromAngle(deg(d)))).toBeCloseTo(Math.tan(deg(d) / 2), 12);
    expect(stereo.projectCircle(complex.create(1, 0))).toBe(0);
    expect(stereo.projectCircle(complex.create(0, 1))).toBe(1);
    expect(stereo.projectCircle(complex.create(0, -1))).toBe(-1);
    expect(stereo.projectCircle(complex.create(-1, 0))).toBeNull();
    expect(stereo.liftCircle(Infinity)).toEqual({ re: -1, im: 0 });
    expect(stereo.liftCircle(NaN)).toEqual({ re: -1, im: 0 });
    const big = stereo.liftCircle(1e200);
    expect(big.re).toBe(-1);
    expect(Number.isFinite(big.im)).toBe(true);
  });

  it('S³ landmarks: 1 ↦ 0, i, j, k ↦ the unit axes, −1 ↦ null, near −1 finite and far', () => {
    expect(stereo.projectS3(quat.identity())).toEqual([0, 0, 0]);
    expect(stereo.projectS3(quat.create(0, 1, 0, 0))).toEqual([1, 0, 0]);
    expect(stereo.projectS3(quat.create(0, 0, 1, 0))).toEqual([0, 1, 0]);
    expect(stereo.projectS3(quat.create(0, 0, 0, 1))).toEqual([0, 0, 1]);
    expect(stereo.projectS3(quat.create(-1, 0, 0, 0))).toBeNull();
    // θ = 360° about any axis: w = cos π = −1 exactly, so −1 (its sin π residue is rounding)
    expect(stereo.projectS3(quat.fromAxisAngle([0, 0, 1], deg(360)))).toBeNull();
    expect(stereo.projectS3(quat.fromAxisAngle([1, 2, 3], deg(-360)))).toBeNull();
    // θ = 720°: back to 1
    expectClose(stereo.projectS3(quat.fromAxisAngle([0, 0, 1], deg(720)))!, [0, 0, 0], 1e-15);
    // near −1: finite, far, along the axis (no cancellation in 1 + w)
    const near = stereo.projectS3(quat.fromAxisAngle([0, 1, 0], deg(359.999)))!;
    expect(near[1]).toBeCloseTo(Math.tan(deg(359.999) / 4), 3);
    expect(near[1]).toBeGreaterThan(1e5);
    expect(stereo.liftS3([Infinity, 0, 0])).toEqual({ w: -1, x: 0, y: 0, z: 0 });
    expect(stereo.liftS3([NaN, 0, 0])).toEqual({ w: -1, x: 0, y: 0, z: 0 });
    const huge = stereo.liftS3([1e300, -1e300, 0]);
    expect(q4(huge).every(Number.isFinite)).toBe(true);
    expect(huge.w).toBe(-1);
    expect(stereo.liftS2([1e300, 0])).toEqual([-1, 2e-300, 0]);
    expect(stereo.projectS2([-1, 0, 0])).toBeNull();
  });
});

describe('stereo: properties', () => {
  it('projection ∘ lift = identity (S³, S², circle), for |p| ≤ 1e6', () => {
    fc.assert(
      fc.property(vec3(1e6), (p) => {
        expect(relErr(stereo.projectS3(stereo.liftS3(p))!, p)).toBeLessThan(1e-9);
        expect(relErr(stereo.projectS2(stereo.liftS2([p[0], p[1]]))!, [p[0], p[1]])).toBeLessThan(1e-9);
        expect(Math.abs(stereo.projectCircle(stereo.liftCircle(p[2]))! - p[2]) / Math.max(1, Math.abs(p[2]))).toBeLessThan(1e-9);
      }),
      RUNS,
    );
  });

  it('lift ∘ projection = identity on S³ away from −1; lifts are unit', () => {
    fc.assert(
      fc.property(unitQuat, vec3(1e4), (q, p) => {
        expect(Math.abs(quat.norm(stereo.liftS3(p)) - 1)).toBeLessThan(1e-12);
        expect(vec.length(stereo.liftS2([p[0], p[1]]))).toBeCloseTo(1, 12);
        if (q.w < -1 + 1e-6) return;
        expectClose(q4(stereo.liftS3(stereo.projectS3(q)!)), q4(q), 1e-9);
      }),
      RUNS,
    );
  });

  it('great circles through ±1 (fromAxisAngle(r̂, θ), θ ∈ [−720°, 720°]) map to lines through the origin along r̂', () => {
    fc.assert(
      fc.property(unitVec3, num(-4 * Math.PI, 4 * Math.PI), (axis, theta) => {
        const p = stereo.projectS3(quat.fromAxisAngle(axis, theta));
        if (p === null) return; // θ = ±360°: −1, at infinity
        const len = vec.length(p);
        expect(vec.length(vec.cross(p, axis))).toBeLessThanOrEqual(1e-9 * Math.max(1, len));
        // the signed position along the line is tan(θ/4)
        if (len < 1e6) expect(vec.dot(p, axis)).toBeCloseTo(Math.tan(theta / 4), 6);
      }),
      RUNS,
    );
  });

  it('|q| = 1 with w = 0 maps to the unit sphere; w > 0 inside it, w < 0 outside', () => {
    fc.assert(
      fc.property(unitVec3, unitQuat, num(-Math.PI, Math.PI), (v, q, phi) => {
        expect(vec.length(stereo.projectS3(quat.create(0, ...v))!)).toBeCloseTo(1, 14);
        expect(Math.hypot(...stereo.projectS2([0, Math.cos(phi), Math.sin(phi)])!)).toBeCloseTo(1, 14);
        const p = stereo.projectS3(q);
        if (p && Math.abs(q.w) > 1e-9) expect(vec.length(p) < 1).toBe(q.w > 0);
      }),
      RUNS,
    );
  });

  it('a great circle not through −1 (a slerp arc) maps to a circle: its points are concyclic', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        if (Math.abs(quat.dot(a, b)) > 0.999) return;
        // four points of the great circle through a and b, kept away from −1
        const pts: Vec3[] = [];
        for (const t of [0, 0.37, 0.71, 1.13, 1.6, 2.3, 3.1]) {
          const q = quat.slerpNoFlip(a, b, t);
          if (q.w > -0.9 && pts.length < 4) pts.push(stereo.projectS3(q)!);
        }
        if (pts.length < 4) return;
        expect(concyclicError(pts)).toBeLessThan(1e-7);
      }),
      RUNS,
    );
  });

  it('left and right multiplication by a unit p move every point along circles (Clifford parallels)', () => {
    const r = rng(33);
    for (let n = 0; n < 200; n++) {
      const q = randomQuat(r),
        axis = randomUnitVec(r);
      for (const side of ['left', 'right'] as const) {
        const pts: Vec3[] = [];
        for (const phi of [0, 0.9, 2.1, 3.3, 4.4, 5.2, 6.0, 7.1, 9.4, 11.5]) {
          const p: Quat = quat.fromAxisAngle(axis, phi);
          const m = side === 'left' ? quat.mul(p, q) : quat.mul(q, p);
          if (m.w > -0.9 && pts.length < 4) pts.push(stereo.projectS3(m)!);
        }
        if (pts.length === 4) expect(concyclicError(pts)).toBeLessThan(1e-7);
      }
    }
  });
});

/**
 * How far four points are from lying on one circle (or one line), scale-free: 0 when the 4th lies on
 * the circle through the first three (coplanar and at the circumradius), relative to the figure's size.
 */
function concyclicError([a, b, c, d]: readonly Vec3[]): number {
  const ab = vec.sub(b, a),
    ac = vec.sub(c, a),
    ad = vec.sub(d, a);
  const n = vec.cross(ab, ac);
  const size = Math.max(vec.length(ab), vec.length(ac), vec.length(ad));
  const nl = vec.length(n);
  if (nl < 1e-12 * size * size) return vec.length(vec.cross(ab, ad)) / (size * size); // collinear: a line
  const planar = Math.abs(vec.dot(n, ad)) / (nl * size);
  // circumcentre of a, b, c: a + (|ac|² (n × ab) + |ab|² (ac × n)) / (2|n|²)
  const u = vec.add(vec.scale(vec.cross(n, ab), vec.lengthSq(ac)), vec.scale(vec.cross(ac, n), vec.lengthSq(ab)));
  const centre = vec.add(a, vec.scale(u, 1 / (2 * nl * nl)));
  const rad = vec.distance(centre, a);
  // a nearly straight circle (huge radius): compare as a line
  if (rad > 1e6 * size) return planar;
  return Math.max(planar, Math.abs(vec.distance(centre, d) - rad) / Math.max(rad, size));
}
