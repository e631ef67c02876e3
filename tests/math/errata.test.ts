// One test per slide erratum: the corrected formula holds, the printed one does not.
import { describe, expect, it } from 'vitest';
import {
  angle2d,
  complex,
  euler,
  mat2,
  mat3,
  mat4,
  quat,
  rotationVector,
  vec,
  type Complex,
  type EulerOrder,
  type Quat,
  type Vec3,
} from '../../src/math';
import { deg, expectClose, expectQuatClose, expectSameRotation, q4, randomQuat, randomUnitVec, rng } from './helpers';

const r = rng(2024);

describe('errata listed in issue 2', () => {
  it('q_w needs q1_y * q0_y, not q0_y * q0_y (@slide quat-multiply-code)', () => {
    // the listing with the typo fixed computes q1⊗q0
    const listingFixed = (q0: Quat, q1: Quat): Quat => ({
      w: q1.w * q0.w - q1.x * q0.x - q1.y * q0.y - q1.z * q0.z,
      x: q1.w * q0.x + q1.x * q0.w + (q1.y * q0.z - q1.z * q0.y),
      y: q1.w * q0.y + q1.y * q0.w + (q1.z * q0.x - q1.x * q0.z),
      z: q1.w * q0.z + q1.z * q0.w + (q1.x * q0.y - q1.y * q0.x),
    });
    for (let n = 0; n < 100; n++) {
      const q0 = randomQuat(r),
        q1 = randomQuat(r);
      expectQuatClose(listingFixed(q0, q1), quat.mul(q1, q0), 1e-15);
      const printed = quat.mulAsPrinted(q0, q1);
      // x, y, z agree; w is off by q0_y² − q1_y q0_y = q0_y (q0_y − q1_y)
      expectClose([printed.x, printed.y, printed.z], [quat.mul(q1, q0).x, quat.mul(q1, q0).y, quat.mul(q1, q0).z], 1e-15);
      expect(printed.w - quat.mul(q1, q0).w).toBeCloseTo(-(q0.y * q0.y - q1.y * q0.y), 14);
    }
    // concrete: Y 45° composed with Y 60° must be Y 105°; the printed listing is not even unit length
    const a = quat.fromAxisAngle([0, 1, 0], deg(45)),
      b = quat.fromAxisAngle([0, 1, 0], deg(60));
    expectQuatClose(listingFixed(a, b), quat.fromAxisAngle([0, 1, 0], deg(105)), 1e-15);
    expect(Math.abs(quat.norm(quat.mulAsPrinted(a, b)) - 1)).toBeGreaterThan(0.01);
  });

  it("p' = (w² − v·v)p + 2(v·p)v + 2w(v×p), not (1 − w²)p + … (@slide quat-rotate-vector-expanded)", () => {
    for (let n = 0; n < 100; n++) {
      const q = randomQuat(r),
        p = randomUnitVec(r);
      const exact = quat.rotate(q, p); // q p q⁻¹
      expectClose(quat.rotateClosedForm(q, p), exact, 1e-14);
      // for a unit q, w² − v·v = 2w² − 1
      const w = q.w,
        v: Vec3 = [q.x, q.y, q.z];
      const alt = vec.add(vec.add(vec.scale(p, 2 * w * w - 1), vec.scale(v, 2 * vec.dot(v, p))), vec.scale(vec.cross(v, p), 2 * w));
      expectClose(alt, exact, 1e-14);
      // printed differs by (1 − w²) − (2w² − 1) = 2 − 3w² times p, zero only when w² = 2/3
      if (Math.abs(2 - 3 * w * w) > 0.05) expect(vec.distance(quat.rotatePrinted(q, p), exact)).toBeGreaterThan(0.04);
    }
    // the slide's own example: p = (1, 1, 1), axis (1, 0, −1), 60°: printed result is not even length √3
    const q = quat.fromAxisAngle([1, 0, -1], deg(60));
    expect(vec.length(quat.rotateClosedForm(q, [1, 1, 1]))).toBeCloseTo(Math.sqrt(3), 14);
    expect(vec.length(quat.rotatePrinted(q, [1, 1, 1]))).not.toBeCloseTo(Math.sqrt(3), 1);
  });

  it('(w1w0 − v1·v0, w1v0 + w0v1 + v1×v0) is q1⊗q0, not q0⊗q1 (@slide quat-multiply)', () => {
    const slideFormula = (q0: Quat, q1: Quat): Quat => {
      const v0: Vec3 = [q0.x, q0.y, q0.z],
        v1: Vec3 = [q1.x, q1.y, q1.z];
      const v = vec.add(vec.add(vec.scale(v0, q1.w), vec.scale(v1, q0.w)), vec.cross(v1, v0));
      return { w: q1.w * q0.w - vec.dot(v1, v0), x: v[0], y: v[1], z: v[2] };
    };
    for (let n = 0; n < 100; n++) {
      const q0 = randomQuat(r),
        q1 = randomQuat(r);
      expectQuatClose(slideFormula(q0, q1), quat.mul(q1, q0), 1e-15);
      expect(quat.approxEqualRotation(slideFormula(q0, q1), quat.mul(q0, q1), 1e-3)).toBe(false);
    }
    // one convention everywhere: "q0 first, then q1" (@slide quat-compose) is mul(q1, q0)
    const q0 = quat.fromAxisAngle([0, 1, 0], deg(45)),
      q1 = quat.fromAxisAngle([1, 0, 0], deg(90));
    expectClose(quat.rotate(quat.mul(q1, q0), [1, 0, 0]), quat.rotate(q1, quat.rotate(q0, [1, 0, 0])), 1e-15);
  });

  it('q = (s/2, r/s), not (2s, r/s); and (s/2, r/s) is itself unstable near antiparallel (@slide quat-two-vectors-parallel, quat-two-vectors-antiparallel)', () => {
    for (let n = 0; n < 100; n++) {
      const a = randomUnitVec(r),
        b = randomUnitVec(r);
      if (vec.dot(a, b) < -0.9) continue;
      const fixed = quat.fromUnitVectorsStable(a, b);
      expect(quat.norm(fixed)).toBeCloseTo(1, 14);
      expectQuatClose(fixed, quat.fromUnitVectors(a, b), 1e-14);
      expectClose(quat.rotate(fixed, a), b, 1e-14);
      const printed = quat.fromUnitVectorsPrinted(a, b);
      // |(2s, r/s)|² = 4s² + |r|²/s² = 8(1 + d) + (1 − d)/2 with s² = 2(1 + d): never 1 for d ≥ −0.9
      const d = vec.dot(a, b);
      expect(quat.norm(printed)).toBeCloseTo(Math.sqrt(8 * (1 + d) + (1 - d) / 2), 13);
      expect(quat.norm(printed)).toBeGreaterThan(1.3);
      if (vec.dot(a, b) < 0.99) expect(vec.distance(quat.rotate(printed, a), b)).toBeGreaterThan(1e-3);
    }
    // 1e-7 rad from antiparallel: (s/2, r/s) loses most digits (1 + a·b cancels); fromUnitVectors does not
    const e = 1e-7;
    const a: Vec3 = [1, 0, 0],
      b: Vec3 = [-Math.cos(e), Math.sin(e), 0];
    const unstable = quat.fromUnitVectorsStable(a, b),
      robust = quat.fromUnitVectors(a, b);
    expect(Math.abs(quat.norm(unstable) - 1)).toBeGreaterThan(1e-4);
    expect(Math.abs(quat.norm(robust) - 1)).toBeLessThan(1e-15);
    expectClose(quat.rotate(robust, a), b, 1e-15);
    expect(robust.w).toBeCloseTo(Math.sin(e / 2), 18);
    expect(Math.abs(unstable.w - Math.sin(e / 2)) / Math.sin(e / 2)).toBeGreaterThan(1e-4);
  });

  it('(a, b)·(c, d) = (ac − bd, bc + ad) is the complex product, not a dot product; cos θ + i sin θ; r = √(x² + y²) (@slide complex-multiply, unit-complex, complex-properties)', () => {
    const z = complex.create(3, 4),
      w = complex.create(-1, 2);
    expect(complex.mul(z, w)).toEqual({ re: 3 * -1 - 4 * 2, im: 4 * -1 + 3 * 2 }); // (ac − bd, bc + ad)
    expect(complex.dot(z, w)).toBe(3 * -1 + 4 * 2); // the real dot product ac + bd (= |z||w| cos α)
    expect(complex.dot(z, w)).toBeCloseTo(complex.abs(z) * complex.abs(w) * Math.cos(complex.arg(w) - complex.arg(z)), 13);
    // unit length: cos θ + i sin θ turns (1, 0) counter-clockwise by θ like R(θ); cos θ − i sin θ turns by −θ
    const th = deg(30);
    const p: Complex = complex.create(1, 0);
    const viaMatrix = mat2.apply(mat2.rotation(th), [1, 0]);
    const ccw = complex.mul(p, complex.fromAngle(th));
    expectClose([ccw.re, ccw.im], viaMatrix, 1e-15);
    const printed = complex.mul(p, complex.create(Math.cos(th), -Math.sin(th)));
    expect(Math.abs(printed.im - viaMatrix[1])).toBeGreaterThan(0.9);
    // r = √(x² + y²): |3 + 4i| = 5, not 25
    expect(complex.abs(z)).toBe(5);
    expect(z.re * z.re + z.im * z.im).toBe(25);
  });

  it("√(1 + cos²α − 2cos²α) = sin α (not √((1 − cos α)²)); q1' = (q1 − cos α q0)/sin α, not / sin²α (@slide gram-schmidt-derivation, complex-slerp-derivation)", () => {
    for (let n = 0; n < 100; n++) {
      const alpha = 0.05 + 3 * r();
      if (Math.abs(alpha - Math.PI / 2) < 0.1) continue; // at 90° the printed forms happen to agree (sin α = sin²α = 1)
      const c = Math.cos(alpha);
      expect(Math.sqrt(1 + c * c - 2 * c * c)).toBeCloseTo(Math.sin(alpha), 14);
      expect(Math.abs(Math.sqrt((1 - c) ** 2) - Math.sin(alpha))).toBeGreaterThan(1e-3);
      const q0 = complex.fromAngle(6 * r()),
        q1 = complex.mul(q0, complex.fromAngle(alpha));
      const fixed = complex.orthogonal(q0, q1);
      const byFormula = { re: (q1.re - c * q0.re) / Math.sin(alpha), im: (q1.im - c * q0.im) / Math.sin(alpha) };
      expectClose([fixed.re, fixed.im], [byFormula.re, byFormula.im], 1e-13);
      expect(complex.abs(fixed)).toBeCloseTo(1, 14);
      expect(complex.dot(fixed, q0)).toBeCloseTo(0, 14);
      const printed = complex.orthogonalPrinted(q0, q1);
      expect(Math.abs(complex.abs(printed) - 1)).toBeGreaterThan(1e-3);
      // and the slerp that the corrected axis gives: cos(tα) q0 + sin(tα) q1' = the sin-ratio formula
      const t = r();
      const viaAxis = {
        re: Math.cos(t * alpha) * q0.re + Math.sin(t * alpha) * fixed.re,
        im: Math.cos(t * alpha) * q0.im + Math.sin(t * alpha) * fixed.im,
      };
      const k0 = Math.sin((1 - t) * alpha) / Math.sin(alpha),
        k1 = Math.sin(t * alpha) / Math.sin(alpha);
      expectClose([viaAxis.re, viaAxis.im], [k0 * q0.re + k1 * q1.re, k0 * q0.im + k1 * q1.im], 1e-13);
      const s = complex.slerp(q0, q1, t);
      expectClose([s.re, s.im], [viaAxis.re, viaAxis.im], 1e-14);
    }
  });

  it('θ = atan2(M10, M00); atan2(M01, M00) gives −θ (@slide slerp-three-steps)', () => {
    for (const th of [deg(30), deg(-100), deg(170), 0.001]) {
      const m = mat2.rotation(th);
      expect(mat2.angle(m)).toBeCloseTo(th, 15);
      expect(mat2.anglePrinted(m)).toBeCloseTo(-th, 15);
    }
    // consequence: slerp with the printed angle walks away from M1
    const m0 = mat2.rotation(deg(-45)),
      m1 = mat2.rotation(deg(90));
    expectClose(mat2.slerp(m0, m1, 1), m1, 1e-15);
    const wrongStep = mat2.mul(mat2.rotation(1 * mat2.anglePrinted(mat2.mul(m1, mat2.transpose(m0)))), m0);
    expect(mat2.approxEqual(wrongStep, m1, 1e-3)).toBe(false);
  });

  it("(90, 90, 90) = (0, 90, 0) for R = Rz·Ry·Rx (z-y-x Euler = x-y-z fixed), not for the slides' z-y-x fixed (@slide gimbal-lock)", () => {
    const a = deg(90);
    expectClose(euler.toMat3([a, a, a], 'ZYX', 'euler'), euler.toMat3([0, a, 0], 'ZYX', 'euler'), 1e-15);
    expectClose(euler.toMat3([a, a, a], 'XYZ', 'fixed'), euler.toMat3([0, a, 0], 'XYZ', 'fixed'), 1e-15);
    // slides' rule: x-y-z Euler == z-y-x fixed, so "z-y-x fixed" is R = Rx·Ry·Rz (= our ZYX fixed)
    expectClose(euler.toMat3([a, a, a], 'ZYX', 'fixed'), euler.toMat3([a, a, a], 'XYZ', 'euler'), 1e-15);
    expect(mat3.approxEqual(euler.toMat3([a, a, a], 'ZYX', 'fixed'), euler.toMat3([0, a, 0], 'ZYX', 'fixed'), 0.5)).toBe(false);
  });

  it('cyclone Matrix4::setOrientationAndPos writes R(q)ᵀ; fromOrientationAndPos writes R(q)', () => {
    for (let n = 0; n < 50; n++) {
      const q = randomQuat(r),
        p = randomUnitVec(r);
      const good = mat4.fromOrientationAndPos(q, p),
        cyc = mat4.cycloneSetOrientationAndPos(q, p);
      expectClose(mat4.getMat3(good), quat.toMat3(q), 1e-15);
      expectClose(mat4.getMat3(cyc), mat3.transpose(quat.toMat3(q)), 1e-14); // cyclone uses 2, we use 2/|q|²
      expectClose(cyc, mat4.fromOrientationAndPos(quat.conjugate(q), p), 1e-14); // i.e. it rotates by q⁻¹
      expect(mat3.approxEqual(mat4.getMat3(cyc), quat.toMat3(q), 1e-3)).toBe(false);
      expectClose(mat4.transformPoint(good, [1, 0, 0]), vec.add(quat.rotate(q, [1, 0, 0]), p), 1e-15);
    }
    // the slides' Y 45° box: cyclone turns +x to (cos 45°, 0, +sin 45°), i.e. by −45° instead of +45°
    const q = quat.fromAxisAngle([0, 1, 0], deg(45));
    const s = Math.SQRT1_2;
    expectClose(mat4.transformDirection(mat4.fromOrientationAndPos(q, [0, 6, 0]), [1, 0, 0]), [s, 0, -s], 1e-15);
    expectClose(mat4.transformDirection(mat4.cycloneSetOrientationAndPos(q, [0, 6, 0]), [1, 0, 0]), [s, 0, s], 1e-15);
    expectClose(mat4.getTranslation(mat4.cycloneSetOrientationAndPos(q, [0, 6, 0])), [0, 6, 0], 0);
  });

  it('the slerp listing: returns q1 when sin θ is tiny (a jump at u = 1) and acos(dot) without clamping gives NaN', () => {
    const TRIG_ANGLE_TOL = 1e-3;
    const listing = (q1: Quat, q2: Quat, u: number): Quat => {
      const dot = quat.dot(q1, q2);
      const theta = dot < 0 ? Math.acos(-dot) : Math.acos(dot);
      const sinTheta = Math.sin(theta);
      if (Math.abs(sinTheta) < TRIG_ANGLE_TOL) return q1;
      const c1 = Math.sin((1 - u) * theta) / sinTheta,
        c2 = Math.sin(u * theta) / sinTheta;
      const s = dot < 0 ? -1 : 1;
      return { w: s * c1 * q1.w + c2 * q2.w, x: s * c1 * q1.x + c2 * q2.x, y: s * c1 * q1.y + c2 * q2.y, z: s * c1 * q1.z + c2 * q2.z };
    };
    const a = quat.fromAxisAngle([0, 0, 1], 0.3);
    // two targets just above and just below the tolerance: the listing's u = 1 result jumps back to a
    const above = quat.mul(quat.fromAxisAngle([0, 0, 1], 2 * 1.1e-3), a),
      below = quat.mul(quat.fromAxisAngle([0, 0, 1], 2 * 0.9e-3), a);
    expectQuatClose(listing(a, above, 1), above, 1e-12);
    expectQuatClose(listing(a, below, 1), a, 0); // stuck at the start: a visible jump of ~0.9e-3 rad
    expectQuatClose(quat.slerp(a, below, 1), below, 1e-15);
    expectQuatClose(quat.slerp(a, below, 0.5), quat.mul(quat.fromAxisAngle([0, 0, 1], 0.9e-3), a), 1e-15);
    // |dot| rounding above 1: acos gives NaN in the listing, slerp stays finite and exact
    let q: Quat | null = null;
    for (let n = 0; n < 10000 && q === null; n++) {
      const c = quat.normalize(randomQuat(r));
      if (quat.dot(c, c) > 1) q = c;
    }
    expect(q).not.toBeNull();
    const qq = q as Quat;
    expect(Number.isNaN(listing(qq, qq, 0.5).w)).toBe(true);
    expectQuatClose(quat.slerp(qq, qq, 0.5), qq, 4e-16);
    expect(q4(quat.slerp(qq, quat.negate(qq), 0.5)).every(Number.isFinite)).toBe(true);
  });
});

describe('further errata found while checking the slides', () => {
  it('로테이션1 → 로테이션2 is R2·R1 (q2 q1) under the right-to-left rule, not 로테이션1 * 로테이션2 (@slide three-criteria)', () => {
    const q1 = quat.fromAxisAngle([0, 0, 1], deg(90)),
      q2 = quat.fromAxisAngle([1, 0, 0], deg(90));
    const p: Vec3 = [1, 0, 0];
    const stepwise = quat.rotate(q2, quat.rotate(q1, p)); // first rotation 1, then rotation 2
    expectClose(stepwise, [0, 0, 1], 1e-15);
    expectClose(quat.rotate(quat.mul(q2, q1), p), stepwise, 1e-15);
    expectClose(quat.rotate(quat.mul(q1, q2), p), [0, 1, 0], 1e-15); // "rotation1 * rotation2" is a different result
    const m1 = quat.toMat3(q1),
      m2 = quat.toMat3(q2);
    expectClose(mat3.apply(mat3.mul(m2, m1), p), stepwise, 1e-15);
  });

  it("with v' = M v (@slide matrix-2d, quat-to-matrix) the COLUMNS are the turned axes; rows only for row vectors (@slide matrix-3d)", () => {
    const m = quat.toMat3(quat.fromAxisAngle([1, 2, 3], 0.8));
    for (let c = 0; c < 3; c++) {
      const e: Vec3 = [0, 0, 0].map((_, i) => (i === c ? 1 : 0)) as unknown as Vec3;
      expectClose(mat3.apply(m, e), [m[c], m[3 + c], m[6 + c]], 1e-16); // column c
      expect(vec.distance(mat3.apply(m, e), [m[3 * c], m[3 * c + 1], m[3 * c + 2]])).toBeGreaterThan(1e-3); // not row c
    }
    // 2D: R(θ) e_x = (cos θ, sin θ) is the first column
    const R = mat2.rotation(deg(30));
    expectClose(mat2.apply(R, [1, 0]), [R[0], R[2]], 0);
  });

  it('r = v1 × v2 must be normalized (|v1 × v2| = sin θ) (@slide quat-two-vectors)', () => {
    const v1: Vec3 = [1, 0, 0],
      v2: Vec3 = vec.normalize([1, 1, 0]); // θ = 45°
    const rr = vec.cross(v1, v2),
      th = Math.acos(vec.dot(v1, v2));
    const unnormalized = quat.create(Math.cos(th / 2), ...(vec.scale(rr, Math.sin(th / 2)) as [number, number, number]));
    expect(Math.abs(quat.norm(unnormalized) - 1)).toBeGreaterThan(0.01);
    const q = quat.fromUnitVectorsBasic(v1, v2);
    expect(quat.norm(q)).toBeCloseTo(1, 15);
    expectClose(quat.rotate(q, v1), v2, 1e-15);
    expectSameRotation(q, quat.fromUnitVectors(v1, v2), 1e-15);
  });

  it('cos(θ + 180°) + i sin(θ + 180°) = −(cos θ + i sin θ), not equal to it; q p q = (−q) p (−q) (@slide complex-negation-proof)', () => {
    const th = deg(50);
    const q = complex.fromAngle(th),
      q180 = complex.fromAngle(th + Math.PI);
    expect(complex.approxEqual(q180, q, 1e-3)).toBe(false);
    expect(complex.approxEqual(q180, complex.negate(q), 1e-15)).toBe(true);
    const p = complex.create(0.3, -2);
    const a = complex.mul(complex.mul(q, p), q),
      b = complex.mul(complex.mul(complex.negate(q), p), complex.negate(q));
    expect(complex.approxEqual(a, b, 1e-15)).toBe(true);
    // and the half-angle rotation by θ is the full-angle product e^{iθ} p
    const full = complex.mul(complex.fromAngle(2 * th), p);
    expect(complex.approxEqual(complex.rotateHalfAngle(p, 2 * th), full, 1e-15)).toBe(true);
  });

  it('x-y-z Euler (a, b, c) == z-y-x fixed (c, b, a) — the angles reverse too (@slide euler-fixed-conversion)', () => {
    const a: Vec3 = [0.2, 0.7, -1.3];
    expectClose(euler.toMat3(a, 'XYZ', 'euler'), euler.toMat3([a[2], a[1], a[0]], 'ZYX', 'fixed'), 1e-15);
    expect(mat3.approxEqual(euler.toMat3(a, 'XYZ', 'euler'), euler.toMat3(a, 'ZYX', 'fixed'), 1e-2)).toBe(false);
  });

  it('practice code: DEGREES_TO_RADIANS = 3.141592 / 180 truncates π (angles off by ~2e-7 relative)', () => {
    const approx = (45 * 3.141592) / 180;
    expect(Math.abs(approx - deg(45)) / deg(45)).toBeGreaterThan(1e-7);
    expect(angle2d.wrap(deg(390))).toBeCloseTo(deg(30), 14);
  });
});

describe('wrong statements corrected in issue 24', () => {
  it('one orientation is written by infinitely many angles (30° = 390° = −330°), not one angle by many orientations (@slide angle-range)', () => {
    const angles = [30, 390, -330, 750, -690].map(deg);
    for (const a of angles) {
      expect(angle2d.wrap(a)).toBeCloseTo(deg(30), 13);
      expectClose(mat2.rotation(a), mat2.rotation(deg(30)), 1e-15);
    }
    // …while one angle gives exactly one orientation.
    expect(mat2.approxEqual(mat2.rotation(deg(30)), mat2.rotation(deg(31)), 1e-3)).toBe(false);
  });

  // At the lock R(a0 + δ, a1, a2 − s·δ) = R(a0, a1, a2) for every δ (one degree of freedom lost);
  // away from it no change of a0 can be undone by a2 alone.
  const lockedAt = (order: EulerOrder, middle: number): boolean => {
    const base: Vec3 = [deg(25), middle, deg(-40)];
    const r0 = euler.toMat3(base, order, 'euler');
    return [1, -1].some((s) => {
      const moved = euler.toMat3([base[0] + deg(17), middle, base[2] - s * deg(17)], order, 'euler');
      return mat3.approxEqual(moved, r0, 1e-12);
    });
  };

  it('gimbal lock: Tait–Bryan orders (three different axes) lock at the middle angle ±90°, not at 0° or 180° (@slide euler-fixed-converter, gimbal-lock)', () => {
    const taitBryan = euler.ORDERS.filter((o) => !euler.isProper(o));
    expect(taitBryan).toEqual(['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX']);
    for (const order of taitBryan) {
      expect(lockedAt(order, deg(90)), `${order} at 90°`).toBe(true);
      expect(lockedAt(order, deg(-90)), `${order} at −90°`).toBe(true);
      expect(lockedAt(order, 0), `${order} at 0°`).toBe(false);
      expect(lockedAt(order, deg(180)), `${order} at 180°`).toBe(false);
      expect(lockedAt(order, deg(60)), `${order} at 60°`).toBe(false);
    }
  });

  it('gimbal lock: proper Euler orders (ZXZ, …: first axis = third) lock at the middle angle 0° or 180°, not at 90° (@slide euler-fixed-converter)', () => {
    const proper = euler.ORDERS.filter((o) => euler.isProper(o));
    expect(proper).toEqual(['XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ']);
    for (const order of proper) {
      expect(lockedAt(order, 0), `${order} at 0°`).toBe(true);
      expect(lockedAt(order, deg(180)), `${order} at 180°`).toBe(true);
      expect(lockedAt(order, deg(90)), `${order} at 90°`).toBe(false);
      expect(lockedAt(order, deg(-90)), `${order} at −90°`).toBe(false);
    }
  });

  it('axis-angle can be interpolated (axis and angle apart, or θr̂ linearly): the keys at t = 0, 1; slerp’s path only for one shared axis (@slide axis-angle-intro)', () => {
    const lerpRotvec = (a: Vec3, b: Vec3, t: number): Quat =>
      rotationVector.toQuat([a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t]);
    const q = (v: Vec3) => rotationVector.toQuat(v);
    // One shared axis: the same rotations as slerp, at constant speed.
    const a: Vec3 = [0, deg(20), 0],
      b: Vec3 = [0, deg(130), 0];
    for (const t of [0, 0.25, 0.5, 0.75, 1]) expectSameRotation(lerpRotvec(a, b, t), quat.slerp(q(a), q(b), t), 1e-14);
    // Different axes (150° about x, then 150° about y): the keys are met, but the path is not
    // slerp's: longer than the 172.3° slerp turns, at a speed that varies, through another midpoint.
    const c: Vec3 = [deg(150), 0, 0],
      d: Vec3 = [0, deg(150), 0];
    expectSameRotation(lerpRotvec(c, d, 0), q(c), 1e-15);
    expectSameRotation(lerpRotvec(c, d, 1), q(d), 1e-15);
    expect(quat.angleBetween(lerpRotvec(c, d, 0.5), quat.slerp(q(c), q(d), 0.5))).toBeGreaterThan(deg(1));
    const n = 400;
    const steps = Array.from({ length: n }, (_, i) => quat.angleBetween(lerpRotvec(c, d, i / n), lerpRotvec(c, d, (i + 1) / n)));
    const length = steps.reduce((x, y) => x + y, 0);
    expect(quat.angleBetween(q(c), q(d))).toBeCloseTo(deg(172.318), 4);
    expect(length).toBeGreaterThan(quat.angleBetween(q(c), q(d)) + deg(10)); // not the shortest way
    expect((Math.max(...steps) - Math.min(...steps)) * n).toBeGreaterThan(deg(2)); // not at constant speed
  });

  it('the check of q from v₁ to v₂ is q v₁ q⁻¹ = v₂/|v₂|, not v₂: v₁ = (1, 0, 0), v₂ = (0, 1, 1) lands on (0, 0.707, 0.707) (@slide quat-two-vectors-exercise)', () => {
    const v1: Vec3 = [1, 0, 0],
      v2: Vec3 = [0, 1, 1];
    for (const q of [quat.fromUnitVectors(v1, v2), quat.fromUnitVectorsBasic(v1, v2), quat.fromUnitVectorsStable(v1, v2)]) {
      const landed = quat.rotate(q, v1);
      expectClose(landed, [0, Math.SQRT1_2, Math.SQRT1_2], 1e-15);
      expectClose(landed, vec.normalize(v2), 1e-15);
      expect(vec.distance(landed, v2)).toBeGreaterThan(0.4); // |v₂| = √2: q v₁ q⁻¹ is never v₂ itself
    }
  });

  it('α = acos(q₀·q₁) is half the angle of the relative rotation q₁ q₀⁻¹ (θ = 2α) (@slide quat-interpolation, sphere-paths)', () => {
    for (let n = 0; n < 200; n++) {
      const q0 = randomQuat(r);
      let q1 = randomQuat(r);
      if (quat.dot(q0, q1) < 0) q1 = quat.negate(q1); // the short way: α in [0°, 90°]
      const alpha = Math.acos(Math.min(1, quat.dot(q0, q1)));
      const theta = quat.toAxisAngle(quat.mul(q1, quat.inverse(q0))).angle;
      expect(theta).toBeCloseTo(2 * alpha, 7);
      expect(quat.angleBetween(q0, q1)).toBeCloseTo(theta, 7);
    }
    // z 0° and z 90°: the box turns 90°, the two quaternions are 45° apart in 4D.
    const z90 = quat.fromAxisAngle([0, 0, 1], deg(90));
    expect(Math.acos(quat.dot(quat.identity(), z90))).toBeCloseTo(deg(45), 15);
    // The long way (q₁ → −q₁): 4D angle 180° − α, turn 360° − θ.
    expect(Math.acos(quat.dot(quat.identity(), quat.negate(z90)))).toBeCloseTo(deg(135), 15);
  });
});
