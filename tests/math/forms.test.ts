// The converter's math (src/math/forms.ts, rotation-vector.ts, mat3.nearestRotation,
// euler.lockCombination): round trips between every pair of forms, form detection, and the
// defined result of every hostile input.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { EPSILON, euler, forms, mat3, quat, rotationVector, type EulerKind, type EulerOrder, type Mat3, type Quat } from '../../src/math';
import type { FormSettings, Issue, RotationForm } from '../../src/math/forms';
import { expectClose, expectSameRotation, gauss, randomQuat, rng } from './helpers';

const ROW: FormSettings = { order: 'XYZ', kind: 'euler', degrees: true, columnMajor: false };

/** Every settings combination: 12 orders × 2 kinds × degrees/radians × row/column-major. */
const SETTINGS: FormSettings[] = euler.ORDERS.flatMap((order) =>
  euler.KINDS.flatMap((kind) =>
    [true, false].flatMap((degrees) => [true, false].map((columnMajor) => ({ order, kind, degrees, columnMajor }))),
  ),
);

/** |a − (±b)| componentwise, the smaller of the two signs (q ≡ −q). */
const rotationDistance = (a: Quat, b: Quat): number => {
  const s = quat.dot(a, b) < 0 ? -1 : 1;
  return Math.max(Math.abs(a.w - s * b.w), Math.abs(a.x - s * b.x), Math.abs(a.y - s * b.y), Math.abs(a.z - s * b.z));
};

let unexpectedIssues = 0;
const readBack = (q: Quat, form: RotationForm, s: FormSettings): Quat => {
  const r = forms.read(forms.write(q, form, s), form, s);
  if (r.issues.length) unexpectedIssues++;
  return r.q!;
};

describe('round trips between every pair of forms', () => {
  it('10⁴ random rotations: q → A → B → q within 1e-9 for every pair (A, B), one settings combination each', () => {
    const r = rng(1010);
    const worst: Record<string, number> = {};
    for (let n = 0; n < 10_000; n++) {
      const q = randomQuat(r);
      const s = SETTINGS[n % SETTINGS.length];
      for (const a of forms.FORMS) {
        const qa = readBack(q, a, s);
        for (const b of forms.FORMS) {
          const d = rotationDistance(readBack(qa, b, s), q);
          const key = `${a}→${b}`;
          worst[key] = Math.max(worst[key] ?? 0, d);
        }
      }
    }
    const max = Math.max(...Object.values(worst));
    const [pair] = Object.entries(worst).sort((x, y) => y[1] - x[1])[0];
    console.log(`[forms] worst round-trip error over 10⁴ rotations × ${forms.FORMS.length ** 2} pairs: ${max.toExponential(2)} (${pair})`);
    expect(max).toBeLessThanOrEqual(1e-9);
    expect(unexpectedIssues).toBe(0); // what a form writes reads back without a complaint
  }, 180_000);

  it('Euler angles in all 12 orders × 2 kinds: q → angles → q and angles → q → angles (in range, away from the lock)', () => {
    const r = rng(1011);
    let worst = 0;
    for (const s of SETTINGS) {
      for (let n = 0; n < 200; n++) {
        const q = randomQuat(r);
        worst = Math.max(worst, rotationDistance(readBack(q, 'euler', s), q));
        const a = forms.write(q, 'euler', s);
        const again = forms.write(forms.read(a, 'euler', s).q!, 'euler', s);
        const middle = s.degrees ? (a[1] * Math.PI) / 180 : a[1];
        if (euler.lockDistance([0, middle, 0], s.order) > 1e-3) expectClose(again, a, s.degrees ? 1e-9 : 1e-11);
      }
    }
    expect(worst).toBeLessThanOrEqual(1e-9);
  });

  it('fast-check: read(write(q)) is q for any unit quaternion, form and settings', () => {
    const unit = fc
      .tuple(
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
      )
      .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 1e-3)
      .map(([w, x, y, z]) => quat.normalize({ w, x, y, z }));
    fc.assert(
      fc.property(unit, fc.constantFrom(...forms.FORMS), fc.constantFrom(...SETTINGS), (q, form, s) => {
        const back = forms.read(forms.write(q, form, s), form, s);
        return back.q !== null && back.issues.length === 0 && rotationDistance(back.q, q) <= 1e-9;
      }),
      { numRuns: 2000, seed: 7 },
    );
  });

  it('quaternion forms keep the sign typed; q and −q write the same matrix and Euler angles', () => {
    const q = quat.normalize({ w: -0.5, x: 0.5, y: -0.5, z: 0.5 });
    expect(forms.read([-0.5, 0.5, -0.5, 0.5], 'quat-wxyz', ROW).q).toEqual(q);
    expect(forms.read([0.5, -0.5, 0.5, -0.5], 'quat-xyzw', ROW).q).toEqual(q);
    for (const f of ['mat3', 'mat4', 'euler', 'rotvec'] as const)
      expectClose(forms.write(q, f, ROW), forms.write(quat.negate(q), f, ROW), 1e-15);
    // axis-angle keeps q's own half-angle: θ > 180° for w < 0, the same rotation as 360° − θ about −r̂
    const k = 1 / Math.sqrt(3);
    expectClose(forms.write(q, 'axis-angle', ROW), [k, -k, k, 240], 1e-12);
    expectClose(forms.write(quat.negate(q), 'axis-angle', ROW), [-k, k, -k, 120], 1e-12);
  });
});

describe('worked values', () => {
  const s = ROW;
  it("the slides' z 90° quaternion (√2/2, 0, 0, √2/2) in every form", () => {
    const h = Math.SQRT1_2;
    const q = forms.read([h, 0, 0, h], 'quat-wxyz', s).q!;
    expectClose(forms.write(q, 'quat-xyzw', s), [0, 0, h, h], 1e-16);
    expectClose(forms.write(q, 'mat3', s), [0, -1, 0, 1, 0, 0, 0, 0, 1], 1e-15);
    expectClose(forms.write(q, 'mat3', { ...s, columnMajor: true }), [0, 1, 0, -1, 0, 0, 0, 0, 1], 1e-15);
    expectClose(forms.write(q, 'mat4', s), [0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], 1e-15);
    expectClose(forms.write(q, 'axis-angle', s), [0, 0, 1, 90], 1e-13);
    expectClose(forms.write(q, 'rotvec', { ...s, degrees: false }), [0, 0, Math.PI / 2], 1e-15);
    expectClose(forms.write(q, 'rotvec', s), [0, 0, 90], 1e-13);
    expectClose(forms.write(q, 'euler', { ...s, order: 'ZYX' }), [90, 0, 0], 1e-13);
    // ZXZ: a1 = 0 is its gimbal lock, the whole turn goes into a2 (euler.fromMat3's convention)
    expectClose(forms.write(q, 'euler', { ...s, order: 'ZXZ' }), [0, 0, 90], 1e-13);
  });

  it('x-y-z Euler (30, 45, 60) = z-y-x Fixed (60, 45, 30) (@slide euler-fixed-conversion)', () => {
    const q = forms.read([30, 45, 60], 'euler', s).q!;
    expectClose(forms.write(q, 'euler', { ...s, order: 'ZYX', kind: 'fixed' }), [60, 45, 30], 1e-12);
    // and z-y-x Euler (a, b, c) = x-y-z Fixed (c, b, a)
    expectClose(
      forms.write(q, 'euler', { ...s, order: 'ZYX', kind: 'euler' }),
      forms.write(q, 'euler', { ...s, order: 'XYZ', kind: 'fixed' }).reverse(),
      1e-12,
    );
  });

  it('column-major 3×3 and 4×4 are the transposed storage of the row-major ones', () => {
    const q = randomQuat(rng(5));
    const m = forms.write(q, 'mat3', s);
    const c = forms.write(q, 'mat3', { ...s, columnMajor: true });
    expect(c).toEqual(mat3.transpose(m));
    expectSameRotation(forms.read(c, 'mat3', { ...s, columnMajor: true }).q!, q, 1e-15);
    // read row-major, a column-major array is the inverse rotation
    expectSameRotation(forms.read(c, 'mat3', s).q!, quat.conjugate(q), 1e-15);
  });
});

describe('form detection from the count of numbers', () => {
  it('3 → Euler (or rotation vector), 4 → quaternion (w, x, y, z) (or x, y, z, w or axis-angle), 9 → 3×3, 16 → 4×4', () => {
    expect(forms.detect(3)).toEqual({ form: 'euler', alternatives: ['rotvec'] });
    expect(forms.detect(4)).toEqual({ form: 'quat-wxyz', alternatives: ['quat-xyzw', 'axis-angle'] });
    expect(forms.detect(9)).toEqual({ form: 'mat3', alternatives: [] });
    expect(forms.detect(16)).toEqual({ form: 'mat4', alternatives: [] });
    for (const n of [0, 1, 2, 5, 8, 10, 12, 15, 17, -1, 3.5, NaN]) expect(forms.detect(n)).toBeNull();
    for (const f of forms.FORMS) expect([forms.detect(forms.COUNTS[f])!.form, ...forms.detect(forms.COUNTS[f])!.alternatives]).toContain(f);
  });
});

describe('hostile input: each gets its defined result', () => {
  const s = ROW;
  const codes = (issues: readonly Issue[]) => issues.map((i) => i.code);

  it('wrong count and non-finite numbers are refused', () => {
    expect(forms.read([1, 0, 0], 'quat-wxyz', s)).toEqual({ q: null, issues: [{ code: 'count', expected: 4, got: 3 }], corrected: null });
    expect(forms.read([], 'mat3', s).issues).toEqual([{ code: 'count', expected: 9, got: 0 }]);
    expect(forms.read([1, NaN, 0, 0], 'quat-wxyz', s)).toEqual({ q: null, issues: [{ code: 'not-finite' }], corrected: null });
    expect(forms.read([Infinity, 0, 0], 'euler', s).q).toBeNull();
  });

  it('non-unit quaternion: its norm, and q/|q| is used (offered as the corrected numbers)', () => {
    const r = forms.read([2, 0, 0, 0], 'quat-wxyz', s);
    expect(r.issues).toEqual([{ code: 'non-unit', norm: 2 }]);
    expect(r.q).toEqual({ w: 1, x: 0, y: 0, z: 0 });
    expect(r.corrected).toEqual([1, 0, 0, 0]);
    const t = forms.read([1, 1, 1, 1], 'quat-xyzw', s);
    expect(t.issues).toEqual([{ code: 'non-unit', norm: 2 }]);
    expect(t.corrected).toEqual([0.5, 0.5, 0.5, 0.5]);
    // rounding of typed decimals (|q| − 1 ≈ 5e-7) is reported too, never silently normalized
    const typed = forms.read([0.707107, 0, 0, 0.707107], 'quat-wxyz', s);
    expect(codes(typed.issues)).toEqual(['non-unit']);
    // within EPSILON of unit: read as is
    expect(forms.read([Math.SQRT1_2, 0, 0, Math.SQRT1_2], 'quat-wxyz', s).issues).toEqual([]);
  });

  it('zero quaternion and zero axis are refused; a zero rotation vector is the identity', () => {
    expect(forms.read([0, 0, 0, 0], 'quat-wxyz', s)).toEqual({ q: null, issues: [{ code: 'zero-quaternion' }], corrected: null });
    expect(forms.read([0, 0, 0, 0], 'quat-xyzw', s).issues).toEqual([{ code: 'zero-quaternion' }]);
    expect(forms.read([0, 0, 0, 90], 'axis-angle', s)).toEqual({ q: null, issues: [{ code: 'zero-axis' }], corrected: null });
    expect(forms.read([0, 0, 0, 0], 'axis-angle', s).q).toBeNull();
    expect(forms.read([0, 0, 0], 'rotvec', s)).toEqual({ q: { w: 1, x: 0, y: 0, z: 0 }, issues: [], corrected: null });
  });

  it('an axis that is not unit is normalized and said so (the typed angle kept)', () => {
    const r = forms.read([1, 0, -1, 60], 'axis-angle', s);
    expect(r.issues).toEqual([{ code: 'axis-length', length: Math.SQRT2 }]);
    expectClose(r.corrected!, [Math.SQRT1_2, 0, -Math.SQRT1_2, 60], 1e-15);
    expectSameRotation(r.q!, quat.fromAxisAngle([1, 0, -1], Math.PI / 3), 1e-15);
  });

  it('non-orthonormal matrix (det > 0): ‖RᵀR − I‖ and det reported, the nearest rotation used', () => {
    const m = [2, 0, 0, 0, 2, 0, 0, 0, 2]; // 2I: nearest rotation I
    const r = forms.read(m, 'mat3', s);
    expect(r.issues).toEqual([{ code: 'not-orthonormal', error: 3 * Math.sqrt(3), det: 8 }]); // ‖4I − I‖_F
    expect(r.q).toEqual({ w: 1, x: 0, y: 0, z: 0 });
    expectClose(r.corrected!, [1, 0, 0, 0, 1, 0, 0, 0, 1], 1e-15);
    // a rotation with one entry typed wrong
    const bad = [0, -1, 0, 1, 0.1, 0, 0, 0, 1];
    const rb = forms.read(bad, 'mat3', s);
    expect(codes(rb.issues)).toEqual(['not-orthonormal']);
    const i = rb.issues[0] as Extract<Issue, { code: 'not-orthonormal' }>;
    expect(i.error).toBeCloseTo(mat3.orthonormalityNorm(bad), 15);
    expect(i.error).toBeGreaterThanOrEqual(mat3.orthonormalityError(bad)); // the Frobenius norm bounds every entry
    expect(i.det).toBeCloseTo(1, 15);
    expect(mat3.isRotation(quat.toMat3(rb.q!))).toBe(true);
  });

  it('reflections (det < 0) and singular matrices are refused, with ‖RᵀR − I‖ and det', () => {
    expect(forms.read([1, 0, 0, 0, 1, 0, 0, 0, -1], 'mat3', s)).toEqual({
      q: null,
      issues: [{ code: 'reflection', error: 0, det: -1 }],
      corrected: null,
    });
    expect(forms.read([-2, 0, 0, 0, 1, 0, 0, 0, 1], 'mat3', s).issues).toEqual([{ code: 'reflection', error: 3, det: -2 }]);
    expect(forms.read([0, 0, 0, 0, 0, 0, 0, 0, 0], 'mat3', s).issues).toEqual([{ code: 'singular', error: Math.sqrt(3), det: 0 }]);
    expect(forms.read([1, 0, 0, 0, 1, 0, 0, 0, 0], 'mat3', s).issues[0].code).toBe('singular');
    expect(forms.read([1, 2, 3, 4, 5, 6, 7, 8, 9], 'mat3', s).issues[0].code).toBe('singular'); // rank 2 (det rounds to ~1e-15)
  });

  it('4×4: translation and a bottom row other than (0, 0, 0, 1) are noted and ignored; its 3×3 block is read as above', () => {
    const h = Math.SQRT1_2;
    const r = forms.read([0, -1, 0, 5, 1, 0, 0, 0, 0, 0, 1, 2, 0, 0, 0, 1], 'mat4', s);
    expect(r.issues).toEqual([{ code: 'translation', t: [5, 0, 2] }]);
    expectSameRotation(r.q!, { w: h, x: 0, y: 0, z: h }, 1e-15);
    expect(r.corrected).toEqual(forms.write(r.q!, 'mat4', s));
    const p = forms.read([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0.5, 1], 'mat4', s);
    expect(p.issues).toEqual([{ code: 'projective', row: [0, 0, 0.5, 1] }]);
    const refl = forms.read([1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], 'mat4', s);
    expect(codes(refl.issues)).toEqual(['reflection']);
    expect(refl.q).toBeNull();
    // column-major: the translation sits in elements 12, 13, 14 (OpenGL, fillGLArray)
    const gl = forms.read([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 4, 5, 1], 'mat4', { ...s, columnMajor: true });
    expect(gl.issues).toEqual([{ code: 'translation', t: [3, 4, 5] }]);
  });

  it('fast-check: any finite list of any length gives a reading without NaN, refused exactly when isRefusal says so', () => {
    const list = fc.array(fc.double({ min: -1e6, max: 1e6, noNaN: true }), { maxLength: 17 });
    fc.assert(
      fc.property(list, fc.constantFrom(...forms.FORMS), fc.constantFrom(...SETTINGS), (values, form, st) => {
        const r = forms.read(values, form, st);
        const refused = r.issues.some(forms.isRefusal);
        if (refused !== (r.q === null)) return false;
        if (r.q && ![r.q.w, r.q.x, r.q.y, r.q.z].every(Number.isFinite)) return false;
        if (r.q && Math.abs(quat.norm(r.q) - 1) > 1e-12) return false;
        return (r.corrected ?? []).every(Number.isFinite);
      }),
      { numRuns: 3000, seed: 11 },
    );
  });
});

describe('mat3.nearestRotation (polar decomposition M = U H)', () => {
  const randomMatrix = (r: () => number): Mat3 => Array.from({ length: 9 }, () => gauss(r));

  it('U is a rotation and H = UᵀM is symmetric positive definite (the defining property), for 2000 random M with det > 0', () => {
    const r = rng(77);
    let checked = 0;
    while (checked < 2000) {
      const m = randomMatrix(r);
      if (mat3.det(m) <= 1e-3) continue;
      const u = mat3.nearestRotation(m)!;
      expect(mat3.isRotation(u, 1e-13)).toBe(true);
      const h = mat3.mul(mat3.transpose(u), m);
      expectClose(h, mat3.transpose(h), 1e-10 * mat3.frobenius(m));
      // positive definite: all leading principal minors > 0
      expect(h[0]).toBeGreaterThan(0);
      expect(h[0] * h[4] - h[1] * h[3]).toBeGreaterThan(0);
      expect(mat3.det(h)).toBeGreaterThan(0);
      checked++;
    }
  });

  it('is the nearest: no random rotation nor small turn of U is closer to M in the Frobenius norm', () => {
    const r = rng(78);
    const dist = (a: Mat3, b: Mat3) => mat3.frobenius(a.map((x, i) => x - b[i]));
    for (let n = 0; n < 300; n++) {
      const m = randomMatrix(r);
      if (mat3.det(m) <= 1e-3) continue;
      const u = mat3.nearestRotation(m)!;
      const du = dist(m, u);
      for (let k = 0; k < 20; k++) {
        expect(dist(m, quat.toMat3(randomQuat(r)))).toBeGreaterThanOrEqual(du - 1e-12);
        const turn = quat.toMat3(quat.fromAxisAngle([gauss(r), gauss(r), gauss(r)], 1e-3 * r()));
        expect(dist(m, mat3.mul(turn, u))).toBeGreaterThanOrEqual(du - 1e-12);
      }
    }
  });

  it('returns a rotation unchanged (to rounding), undoes uniform scale, and refuses det ≤ 0 and non-finite input', () => {
    const r = rng(79);
    for (let n = 0; n < 500; n++) {
      const rot = quat.toMat3(randomQuat(r));
      expectClose(mat3.nearestRotation(rot)!, rot, 2e-16 * 9);
      expectClose(mat3.nearestRotation(rot.map((x) => 3.5 * x))!, rot, 1e-15);
      expectClose(mat3.nearestRotation(rot.map((x) => 1e-6 * x))!, rot, 1e-15);
    }
    expect(mat3.nearestRotation([1, 0, 0, 0, 1, 0, 0, 0, -1])).toBeNull();
    expect(mat3.nearestRotation([0, 0, 0, 0, 0, 0, 0, 0, 0])).toBeNull();
    expect(mat3.nearestRotation([1, 0, 0, 0, 1, 0, 0, 0, NaN])).toBeNull();
    expect(mat3.nearestRotation([1, 0, 0, 0, 1, 0, 0, 0, Infinity])).toBeNull();
  });
});

describe('rotation vectors', () => {
  it('θ·r̂ ↔ (cos θ/2, sin θ/2 r̂): worked values, the zero vector, tiny angles without cancellation', () => {
    expectClose(Object.values(rotationVector.toQuat([0, 0, Math.PI / 2])), [Math.SQRT1_2, 0, 0, Math.SQRT1_2], 2e-16);
    expect(rotationVector.toQuat([0, 0, 0])).toEqual({ w: 1, x: 0, y: 0, z: 0 });
    expect(rotationVector.fromQuat({ w: 1, x: 0, y: 0, z: 0 })).toEqual([0, 0, 0]);
    expect(rotationVector.fromQuat({ w: 0, x: 0, y: 0, z: 0 })).toEqual([0, 0, 0]);
    const tiny = rotationVector.toQuat([1e-9, 0, 0]);
    expect(tiny.x).toBe(5e-10);
    expectClose(rotationVector.fromQuat(tiny), [1e-9, 0, 0], 1e-24);
    // w < 0 gives the shorter turn: 270° about z is −90° about z
    expectClose(rotationVector.fromQuat(quat.fromAxisAngle([0, 0, 1], (3 * Math.PI) / 2)), [0, 0, -Math.PI / 2], 1e-15);
    expect(rotationVector.angle([3, 4, 0])).toBe(5);
  });

  it('fast-check: toQuat(fromQuat(q)) ≡ q and |fromQuat(q)| ≤ π', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 1e9 }), (seed) => {
        const q = randomQuat(rng(seed));
        const v = rotationVector.fromQuat(q);
        return rotationVector.angle(v) <= Math.PI + 1e-15 && rotationDistance(rotationVector.toQuat(v), q) <= 1e-15 * 4;
      }),
      { numRuns: 2000, seed: 3 },
    );
  });
});

describe('euler.lockCombination: at gimbal lock only a0 ± a2 is fixed', () => {
  it('for all 12 orders × 2 kinds × both lock angles: any (a0, a2) with the same a0 + s·a2 gives the same matrix', () => {
    const r = rng(90);
    const sums: string[] = [];
    for (const order of euler.ORDERS)
      for (const kind of euler.KINDS as readonly EulerKind[])
        for (const lock of euler.lockAngles(order)) {
          const a0 = (2 * r() - 1) * Math.PI,
            a2 = (2 * r() - 1) * Math.PI;
          const c = euler.lockCombination([a0, lock, a2], order, kind);
          const m = euler.toMat3([a0, lock, a2], order, kind);
          for (let n = 0; n < 20; n++) {
            const b0 = (2 * r() - 1) * Math.PI;
            const b2 = c.sign * (c.value - b0); // b0 + s·b2 = value
            expectClose(euler.toMat3([b0, lock, b2], order, kind), m, 1e-14);
            expect(euler.lockCombination([b0, lock, b2], order, kind).value).toBeCloseTo(c.value, 12);
          }
          // and a different sum is a different rotation
          expect(mat3.approxEqual(euler.toMat3([a0 + 0.3, lock, a2], order, kind), m, 1e-3)).toBe(false);
          if (order === 'XYZ' || order === 'ZYX' || order === 'ZXZ')
            sums.push(`${order} ${kind} ${Math.round((lock * 180) / Math.PI)}: ${c.sign > 0 ? '+' : '−'}`);
        }
    // hand-derived (euler.ts's comment): XYZ euler +90° → sum, −90° → difference; XYZ fixed = ZYX euler reversed;
    // proper orders: the sum at 0°, the difference at 180°
    expect(sums).toEqual([
      'XYZ euler -90: −',
      'XYZ euler 90: +',
      'XYZ fixed -90: +',
      'XYZ fixed 90: −',
      'ZYX euler -90: +',
      'ZYX euler 90: −',
      'ZYX fixed -90: −',
      'ZYX fixed 90: +',
      'ZXZ euler 0: +',
      'ZXZ euler 180: −',
      'ZXZ fixed 0: +',
      'ZXZ fixed 180: −',
    ]);
  });

  it("the slide's z-y-x Euler (90, 90, 90) = (0, 90, 0): a0 − a2 is fixed at a1 = +90°", () => {
    const d = (x: number) => (x * Math.PI) / 180;
    const c = euler.lockCombination([d(90), d(90), d(90)], 'ZYX' as EulerOrder, 'euler');
    expect(c.sign).toBe(-1);
    expect(c.value).toBe(0);
    expect(euler.lockCombination([0, d(90), 0], 'ZYX', 'euler')).toEqual({ sign: -1, value: 0 });
  });
});

describe('EPSILON is the threshold of the converter', () => {
  it('a quaternion EPSILON/2 off unit is read as is; 2·EPSILON off is reported', () => {
    expect(forms.read([1 + EPSILON / 2, 0, 0, 0], 'quat-wxyz', ROW).issues).toEqual([]);
    expect(forms.read([1 + 2 * EPSILON, 0, 0, 0], 'quat-wxyz', ROW).issues[0].code).toBe('non-unit');
  });
});
