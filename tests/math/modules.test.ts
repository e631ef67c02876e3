// Unit tests of the 2D, matrix, axis-angle and spline modules, with the slides' worked examples.
import { describe, expect, it } from 'vitest';
import { angle2d, axisAngle, complex, mat2, mat3, mat4, quat, spline, vec, type Vec3 } from '../../src/math';
import { deg, expectClose } from './helpers';

describe('angle2d (@slide angle-concat, angle-lerp-setup, angle-lerp-30-390, angle-lerp-exercise, angle-range, rotation-2d)', () => {
  it('30° vs 390° — one orientation, but the naive lerp sweeps a full turn (@slide angle-lerp-30-390, angle-range)', () => {
    const a = deg(30),
      b = deg(390);
    expect(angle2d.wrap(b)).toBeCloseTo(a, 14);
    expect(angle2d.wrap(deg(-330))).toBeCloseTo(a, 14);
    expect(angle2d.lerp(a, b, 0.5)).toBeCloseTo(deg(210), 14); // the wrong midpoint
    expect(angle2d.lerp(a, b, 1)).toBeCloseTo(deg(390), 14);
    for (const t of [0, 0.25, 0.5, 1]) expect(angle2d.lerpShortest(a, b, t)).toBeCloseTo(a, 14);
    expect(angle2d.shortestDelta(deg(350), deg(10))).toBeCloseTo(deg(20), 14);
    expect(angle2d.shortestDelta(deg(10), deg(350))).toBeCloseTo(deg(-20), 14);
    expect(angle2d.lerpShortest(deg(350), deg(10), 0.5)).toBeCloseTo(deg(360), 14);
  });

  it('wrap is in [0, 2π) also for tiny negative input; concat adds; rotate is R(x, y, θ)', () => {
    expect(angle2d.wrap(-1e-20)).toBe(0);
    expect(angle2d.wrap(2 * Math.PI)).toBe(0);
    // A whole number of turns up to rounding residue is 0, never 2π − ε (which shows as 360°).
    expect(angle2d.wrap(deg(-719) + deg(-1))).toBe(0);
    expect(angle2d.wrap(deg(-358) + deg(718))).toBe(0);
    expect(angle2d.wrap(2 * Math.PI - 1e-15)).toBe(0);
    expect(angle2d.wrap(deg(359.99))).toBeCloseTo(deg(359.99), 14);
    expect(angle2d.wrapSigned(deg(270))).toBeCloseTo(deg(-90), 14);
    expect(angle2d.concat(deg(30), deg(60))).toBeCloseTo(deg(90), 15);
    expectClose(angle2d.rotate([1, 0], deg(90)), [0, 1], 1e-16);
    expectClose(angle2d.rotate([2, 1], deg(30)), mat2.apply(mat2.rotation(deg(30)), [2, 1]), 1e-15);
  });
});

describe('mat2 (@slide matrix-lerp, chord-lerp, arc-slerp, position-to-orientation, lerp-to-slerp, slerp-three-steps)', () => {
  it('0.5·I + 0.5·R90 = [0.5, −0.5; 0.5, 0.5] is not a rotation (@slide matrix-lerp)', () => {
    const m = mat2.lerp(mat2.identity(), mat2.rotation(deg(90)), 0.5);
    expectClose(m, [0.5, -0.5, 0.5, 0.5], 1e-16);
    expect(mat2.det(m)).toBeCloseTo(0.5, 15); // a rotation has det 1
    expect(Math.hypot(m[0], m[2])).toBeCloseTo(Math.SQRT1_2, 15); // basis vector not unit length
    const s = mat2.slerp(mat2.identity(), mat2.rotation(deg(90)), 0.5);
    expectClose(s, mat2.rotation(deg(45)), 1e-15);
  });

  it("slides' −45° → 90° frames: lerp of the x axis gives unequal angle steps, slerp equal ones", () => {
    const m0 = mat2.rotation(deg(-45)),
      m1 = mat2.rotation(deg(90));
    const angles = [0, 0.25, 0.5, 0.75, 1].map((t) => Math.atan2(mat2.lerp(m0, m1, t)[2], mat2.lerp(m0, m1, t)[0]));
    const steps = angles.slice(1).map((a, i) => a - angles[i]);
    expect(Math.max(...steps) - Math.min(...steps)).toBeGreaterThan(deg(5));
    const sl = [0, 0.25, 0.5, 0.75, 1].map((t) => mat2.angle(mat2.slerp(m0, m1, t)));
    for (let i = 0; i < 5; i++) expect(sl[i]).toBeCloseTo(deg(-45 + 33.75 * i), 14);
  });

  it('R_φ R_θ = R_(φ+θ), Rᵀ = R⁻¹, singular inverse gives null', () => {
    expectClose(mat2.mul(mat2.rotation(0.3), mat2.rotation(0.5)), mat2.rotation(0.8), 1e-15);
    expectClose(mat2.transpose(mat2.rotation(0.3)), mat2.inverse(mat2.rotation(0.3)) as number[], 1e-15);
    expect(mat2.inverse([1, 2, 2, 4])).toBeNull();
  });

  it('(M_θ)^t = M_tθ; the row-vector form [x y]·Rᵀ gives the same point as R·(x, y)', () => {
    expectClose(mat2.pow(mat2.rotation(deg(80)), 0.25), mat2.rotation(deg(20)), 1e-15);
    const th = deg(30);
    // @slide column-vectors: [x y] [cos θ, sin θ; −sin θ, cos θ] = [x cos θ − y sin θ, x sin θ + y cos θ]
    const rowM = [Math.cos(th), Math.sin(th), -Math.sin(th), Math.cos(th)];
    expectClose(mat2.applyRow([2, 1], rowM), [2 * Math.cos(th) - Math.sin(th), 2 * Math.sin(th) + Math.cos(th)], 1e-15);
    expectClose(mat2.applyRow([2, 1], rowM), mat2.apply(mat2.rotation(th), [2, 1]), 1e-15);
    // and the slide's row-vector composition gives cos(θ + φ), sin(θ + φ)
    const rowR = (a: number) => mat2.transpose(mat2.rotation(a));
    expectClose(mat2.mul(rowR(0.3), rowR(0.5)), rowR(0.8), 1e-15);
  });
});

describe('complex (@slide complex-multiply, unit-complex, complex-rotation, complex-concat, complex-slerp-angle, complex-slerp-basis, complex-slerp-derivation, complex-slerp-limits)', () => {
  it('product, conjugate, inverse, modulus and argument', () => {
    const z = complex.create(3, 4);
    expect(complex.mul(z, complex.conjugate(z))).toEqual({ re: 25, im: 0 }); // z z* = r²
    const zi = complex.inverse(z);
    expectClose([zi.re, zi.im], [3 / 25, -4 / 25], 1e-16);
    const one = complex.mul(z, zi);
    expectClose([one.re, one.im], [1, 0], 1e-15);
    expect(complex.arg(complex.fromAngle(deg(120)))).toBeCloseTo(deg(120), 15);
    // arg is in (−π, π]: −1 is +π whatever the sign of its rounding residue (e^{−i90°}·e^{−i90°} = −1 − 1.2e−16 i).
    const minusOne = complex.mul(complex.fromAngle(deg(-90)), complex.fromAngle(deg(-90)));
    expect(minusOne.im).toBeLessThan(0);
    expect(complex.arg(minusOne)).toBe(Math.PI);
    expect(complex.arg(complex.create(-1, -0))).toBe(Math.PI);
    expect(complex.arg(complex.create(-1, -1e-3))).toBeCloseTo(-Math.PI + Math.atan(1e-3), 14);
    expect(complex.inverse(complex.create(0, 0))).toEqual({ re: 1, im: 0 });
    expect(complex.normalize(complex.create(0, 0))).toEqual({ re: 1, im: 0 });
    expectClose(complex.rotate(complex.fromAngle(deg(90)), [1, 2]), [-2, 1], 1e-15);
  });

  it('slerp: endpoints, midpoint, opposite inputs turn counter-clockwise, q0 (q0⁻¹ q1)^t form', () => {
    const a = complex.fromAngle(deg(10)),
      b = complex.fromAngle(deg(70));
    const m = complex.slerp(a, b, 0.5);
    expectClose([m.re, m.im], [Math.cos(deg(40)), Math.sin(deg(40))], 1e-15);
    const e = complex.slerp(a, b, 1);
    expectClose([e.re, e.im], [b.re, b.im], 1e-15);
    const p = complex.mul(a, complex.pow(complex.mul(complex.inverse(a), b), 0.3));
    const s = complex.slerp(a, b, 0.3);
    expectClose([s.re, s.im], [p.re, p.im], 1e-15);
    const opp = complex.slerp(complex.fromAngle(0), complex.fromAngle(Math.PI), 0.5);
    expectClose([opp.re, opp.im], [0, 1], 1e-15);
    const same = complex.slerp(a, a, 0.7);
    expectClose([same.re, same.im], [a.re, a.im], 1e-16);
    // nlerp stays on the circle but not at constant speed
    const n = complex.nlerp(complex.fromAngle(0), complex.fromAngle(deg(160)), 0.25);
    expect(complex.abs(n)).toBeCloseTo(1, 15);
    expect(Math.abs(complex.arg(n) - deg(40))).toBeGreaterThan(deg(1));
  });

  it('half-angle form: q p q rotates by θ; −q does the same', () => {
    const p = complex.create(1, 0);
    const r = complex.rotateHalfAngle(p, deg(60));
    expectClose([r.re, r.im], [0.5, Math.sqrt(3) / 2], 1e-15);
    expectClose([complex.halfAngle(deg(60)).re], [Math.cos(deg(30))], 1e-16);
  });
});

describe('mat3', () => {
  it('identity, transpose, det, invert, isRotation', () => {
    const r = mat3.fromAxisAngle([1, 1, 1], deg(120)); // cyclic permutation x → y → z
    expectClose(r, [0, 0, 1, 1, 0, 0, 0, 1, 0], 1e-15);
    expect(mat3.isRotation(r)).toBe(true);
    expectClose(mat3.mul(r, mat3.transpose(r)), mat3.identity(), 1e-15);
    expectClose(mat3.invert(r) as number[], mat3.transpose(r), 1e-15);
    expect(mat3.invert([1, 2, 3, 2, 4, 6, 0, 0, 1])).toBeNull();
    const lerped = mat3.lerp(mat3.identity(), r, 0.5);
    expect(mat3.isRotation(lerped)).toBe(false);
    expect(mat3.orthonormalityError(lerped)).toBeGreaterThan(0.1);
    expect(mat3.isRotation(mat3.slerp(mat3.identity(), r, 0.5))).toBe(true);
    expectClose(mat3.slerp(mat3.identity(), r, 0.5), mat3.fromAxisAngle([1, 1, 1], deg(60)), 1e-15);
    expect(mat3.isRotation([1, 0, 0, 0, 1, 0, 0, 0, -1])).toBe(false); // reflection: det −1
    expectClose(mat3.apply(mat3.rotationZ(deg(90)), [1, 0, 0]), [0, 1, 0], 1e-16);
    expectClose(mat3.apply(mat3.rotationX(deg(90)), [0, 1, 0]), [0, 0, 1], 1e-16);
    expectClose(mat3.apply(mat3.rotationY(deg(90)), [0, 0, 1]), [1, 0, 0], 1e-16);
  });
});

describe('mat4 (@slide translation-rotation, mover-set-orientation, rotate-about-point, rotate-about-point-code)', () => {
  it('points (w = 1) translate, directions (w = 0) do not', () => {
    const m = mat4.translation([1, 2, 3]);
    expect(mat4.transformPoint(m, [1, 1, 1])).toEqual([2, 3, 4]);
    expect(mat4.transformDirection(m, [1, 1, 1])).toEqual([1, 1, 1]);
    expectClose(mat4.getTranslation(mat4.fromOrientationAndPos(quat.identity(), [0, 6, 0])), [0, 6, 0], 0);
  });

  it('rotate about a point: m2 * m (rotate after translating) ≠ one setOrientationAndPos with both', () => {
    const m = mat4.fromOrientationAndPos(quat.identity(), [1.5, 0, 1.5]);
    const c = quat.fromAxisAngle([0, 1, 0], deg(-45));
    const m2 = mat4.fromOrientationAndPos(c, [0, 0, 0]);
    const composed = mat4.mul(m2, m);
    const atOnce = mat4.fromOrientationAndPos(c, [1.5, 0, 1.5]);
    // the cube's corner (−1.5, 0, −1.5) lands on the pivot (origin) and stays there
    expectClose(mat4.transformPoint(composed, [-1.5, 0, -1.5]), [0, 0, 0], 1e-15);
    expect(mat4.approxEqual(composed, atOnce, 1e-3)).toBe(false);
    // "at once" rotates about the cube's own centre, then moves it
    expectClose(mat4.transformPoint(atOnce, [0, 0, 0]), [1.5, 0, 1.5], 0);
    // rotation about an arbitrary pivot P: T(P) R T(−P)
    const P: Vec3 = [1, 2, 3];
    const aboutP = mat4.mul(mat4.mul(mat4.translation(P), mat4.fromQuat(c)), mat4.translation(vec.negate(P)));
    expectClose(mat4.transformPoint(aboutP, P), P, 1e-15);
    expectClose(mat4.rotationAboutPoint(c, P), aboutP, 1e-15);
    expectClose(mat4.transformPoint(mat4.rotationAboutPoint(c, P), vec.add(P, [1, 0, 0])), vec.add(P, quat.rotate(c, [1, 0, 0])), 1e-15);
  });

  it('invert, transpose, det, column-major round trip; singular → null', () => {
    const m = mat4.mul(mat4.translation([1, -2, 3]), mat4.fromQuat(quat.fromAxisAngle([1, 2, 3], 1)));
    const inv = mat4.invert(m) as number[];
    expectClose(mat4.mul(m, inv), mat4.identity(), 1e-15);
    expect(mat4.det(m)).toBeCloseTo(1, 14);
    const general = [2, 0, 1, 3, 1, 1, 0, 2, 0, 3, 1, 1, 1, 0, 0, 1];
    expectClose(mat4.mul(general, mat4.invert(general) as number[]), mat4.identity(), 1e-14);
    expect(mat4.invert([1, 2, 3, 4, 2, 4, 6, 8, 0, 0, 1, 0, 0, 0, 0, 1])).toBeNull();
    expectClose(mat4.fromColumnMajor(mat4.toColumnMajor(general)), general, 0);
    expectClose(mat4.transpose(general), mat4.toColumnMajor(general), 0);
    expectClose(
      mat4.fromMat3(mat3.rotationZ(1), [1, 2, 3]),
      mat4.mul(mat4.translation([1, 2, 3]), mat4.fromMat3(mat3.rotationZ(1))),
      1e-16,
    );
    // projective w: divided
    expectClose(mat4.transformPoint([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2], [2, 4, 6]), [1, 2, 3], 0);
  });
});

describe('axisAngle (@slide rodrigues, axis-angle-rotate-vector)', () => {
  it("Rodrigues on the slides' example and the decomposition into along/across parts", () => {
    const p: Vec3 = [1, 1, 1];
    const r6 = Math.sqrt(6);
    expectClose(axisAngle.rotate(p, [1, 0, -1], deg(60)), [0.5 + r6 / 4, 0.5 - r6 / 2, 0.5 + r6 / 4], 1e-15);
    const { along, across } = axisAngle.decompose([1, 2, 3], [0, 0, 2]);
    expect(along).toEqual([0, 0, 3]);
    expect(across).toEqual([1, 2, 0]);
    expectClose(axisAngle.rotateByDecomposition([1, 2, 3], [0, 0, 1], deg(90)), [-2, 1, 3], 1e-15);
    expect(axisAngle.rotate([1, 2, 3], [0, 0, 0], 1)).toEqual([1, 2, 3]);
    expect(axisAngle.decompose([1, 2, 3], [0, 0, 0])).toEqual({ along: [0, 0, 0], across: [1, 2, 3] });
    const q = axisAngle.toQuat([0, 3, 0], deg(60));
    expect(q.y).toBeCloseTo(0.5, 15);
    const back = axisAngle.fromQuat(q);
    expectClose(back.axis, [0, 1, 0], 1e-15);
    expect(back.angle).toBeCloseTo(deg(60), 15);
    expectClose(axisAngle.toMat3([0, 0, 1], deg(90)), mat3.rotationZ(deg(90)), 1e-16);
  });
});

describe('spline (@slide splines)', () => {
  const pts: Vec3[] = [
    [0, 0, 0],
    [1, 2, 0],
    [3, 3, 1],
    [4, 0, 2],
    [6, 1, 0],
  ];
  /** central finite difference of a curve */
  const fd = (f: (t: number) => Vec3, t: number, h = 1e-6): Vec3 => vec.scale(vec.sub(f(t + h), f(t - h)), 1 / (2 * h));

  it("linear: through the points, piecewise constant speed; the slide's B = C t + A (1 − t)", () => {
    const A: Vec3 = [0, 1.5, 0],
      C: Vec3 = [0, 10.5, 0];
    expectClose(spline.linear([A, C], 0.25), vec.add(vec.scale(C, 0.25), vec.scale(A, 0.75)), 1e-15);
    for (let i = 0; i < pts.length; i++) expectClose(spline.linear(pts, i / 4), pts[i], 1e-15);
    expectClose(spline.linearDerivative(pts, 0.1), vec.scale(vec.sub(pts[1], pts[0]), 4), 1e-15);
    expect(spline.linear([], 0.5)).toEqual([0, 0, 0]);
  });

  it('hermite: endpoints and end tangents; tangent = derivative', () => {
    const p0: Vec3 = [0, 0, 0],
      m0: Vec3 = [1, 0, 0],
      p1: Vec3 = [1, 1, 0],
      m1: Vec3 = [0, 3, 0];
    expectClose(spline.hermite(p0, m0, p1, m1, 0), p0, 0);
    expectClose(spline.hermite(p0, m0, p1, m1, 1), p1, 1e-16);
    expectClose(spline.hermiteTangent(p0, m0, p1, m1, 0), m0, 0);
    expectClose(spline.hermiteTangent(p0, m0, p1, m1, 1), m1, 1e-15);
    expectClose(
      spline.hermiteTangent(p0, m0, p1, m1, 0.37),
      fd((u) => spline.hermite(p0, m0, p1, m1, u), 0.37),
      1e-8,
    );
  });

  it('bezier (de Casteljau, any degree): endpoints, cubic Bernstein form, derivative', () => {
    const c = pts.slice(0, 4);
    expectClose(spline.bezier(c, 0), c[0], 0);
    expectClose(spline.bezier(c, 1), c[3], 0);
    const t = 0.3,
      s = 1 - t;
    const bern = vec.add(
      vec.add(vec.scale(c[0], s ** 3), vec.scale(c[1], 3 * s * s * t)),
      vec.add(vec.scale(c[2], 3 * s * t * t), vec.scale(c[3], t ** 3)),
    );
    expectClose(spline.bezier(c, t), bern, 1e-15);
    expectClose(spline.bezierDerivative(c, 0), vec.scale(vec.sub(c[1], c[0]), 3), 1e-15);
    expectClose(
      spline.bezierDerivative(pts, 0.6),
      fd((u) => spline.bezier(pts, u), 0.6),
      1e-8,
    );
    expectClose(spline.bezier([[1, 2, 3]], 0.4), [1, 2, 3], 0);
    expectClose(spline.bezier(pts.slice(0, 2), 0.25), spline.linear(pts.slice(0, 2), 0.25), 1e-15);
  });

  it('uniform cubic B-spline: (p0 + 4p1 + p2)/6 at a knot, C² smooth, derivative', () => {
    expectClose(spline.bsplineUniform(pts, 0), vec.scale(vec.add(vec.add(pts[0], vec.scale(pts[1], 4)), pts[2]), 1 / 6), 1e-15);
    expectClose(spline.bsplineUniform(pts, 1), vec.scale(vec.add(vec.add(pts[2], vec.scale(pts[3], 4)), pts[4]), 1 / 6), 1e-15);
    // the knot between the two segments: both sides agree in value and first derivative
    expectClose(spline.bsplineSegment(pts[0], pts[1], pts[2], pts[3], 1), spline.bsplineSegment(pts[1], pts[2], pts[3], pts[4], 0), 1e-15);
    expectClose(
      spline.bsplineSegmentDerivative(pts[0], pts[1], pts[2], pts[3], 1),
      spline.bsplineSegmentDerivative(pts[1], pts[2], pts[3], pts[4], 0),
      1e-15,
    );
    expectClose(
      spline.bsplineUniformDerivative(pts, 0.3),
      fd((u) => spline.bsplineUniform(pts, u), 0.3),
      1e-8,
    );
    // fewer than 4 points still give a curve; one point is constant
    expectClose(spline.bsplineUniform([[1, 1, 1]], 0.5), [1, 1, 1], 1e-15);
    expect(spline.bsplineUniform([], 0.5)).toEqual([0, 0, 0]);
  });

  it('Catmull-Rom: passes through every point, C¹ at the points, derivative', () => {
    for (let i = 0; i < pts.length; i++) expectClose(spline.catmullRom(pts, i / 4), pts[i], 1e-15);
    // inner tangent (p2 − p0)/2 · segment count
    expectClose(spline.catmullRomDerivative(pts, 0.25), vec.scale(vec.sub(pts[2], pts[0]), 0.5 * 4), 1e-14);
    expectClose(spline.catmullRomDerivative(pts, 0.25 - 1e-12), spline.catmullRomDerivative(pts, 0.25 + 1e-12), 1e-9);
    expectClose(
      spline.catmullRomDerivative(pts, 0.6),
      fd((u) => spline.catmullRom(pts, u), 0.6),
      1e-8,
    );
    expect(spline.segmentAt(4, 1)).toEqual({ index: 3, u: 1 });
    expect(spline.segmentAt(4, -1)).toEqual({ index: 0, u: 0 });
  });
});

describe('complex arithmetic used by the slerp construction', () => {
  it('add, sub, scale and lerp', () => {
    const a = complex.create(1, 2);
    const b = complex.create(-3, 0.5);
    expect(complex.add(a, b)).toEqual({ re: -2, im: 2.5 });
    expect(complex.sub(a, b)).toEqual({ re: 4, im: 1.5 });
    expect(complex.scale(a, -2)).toEqual({ re: -2, im: -4 });
    expect(complex.lerp(a, b, 0.25)).toEqual({ re: 0, im: 1.625 });
    // q1' = (q1 − cos α q0) / sin α is the unit vector ⟂ q0 (corrected, @slide gram-schmidt-derivation).
    const q0 = complex.fromAngle(0.3);
    const q1 = complex.fromAngle(1.2);
    const cos = complex.dot(q0, q1);
    const q1p = complex.scale(complex.sub(q1, complex.scale(q0, cos)), 1 / Math.sin(0.9));
    expect(complex.abs(q1p)).toBeCloseTo(1, 12);
    expect(complex.dot(q0, q1p)).toBeCloseTo(0, 12);
    expect(complex.approxEqual(q1p, complex.orthogonal(q0, q1))).toBe(true);
  });
});
