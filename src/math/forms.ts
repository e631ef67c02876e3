// Rotation forms: the ways a rotation is written down as a list of numbers (the rotation
// converter's fields), reading a list in any form (with what is wrong with it) and writing a
// rotation in every form. Quaternions are (w, x, y, z) inside the module whatever the form's order.
//
// Reading never fixes input silently: a reading lists its issues, and the rotation it used. Input
// that is no rotation at all (wrong count, zero quaternion, zero axis, singular or reflecting
// matrix) is refused (q = null). A reading's q keeps the sign its formula gives (a quaternion as
// typed, (cos θ/2, sin θ/2 r̂) for axis-angle, Shepperd's w ≥ 0 for matrices): q and −q are one rotation.
import type { EulerKind, EulerOrder, Mat3, Quat, Vec3 } from './types';
import { EPSILON, toDegrees, toRadians } from './epsilon';
import * as quat from './quat';
import * as mat3 from './mat3';
import * as mat4 from './mat4';
import * as euler from './euler';
import * as rotationVector from './rotation-vector';
import { normalize } from './vec';

/** The forms: quaternion in either component order, 3×3 and 4×4 matrices, axis-angle, rotation vector, Euler angles. */
export type RotationForm = 'quat-wxyz' | 'quat-xyzw' | 'mat3' | 'mat4' | 'axis-angle' | 'rotvec' | 'euler';

/** Every form, in the converter's order. */
export const FORMS: readonly RotationForm[] = ['quat-wxyz', 'quat-xyzw', 'mat3', 'mat4', 'axis-angle', 'rotvec', 'euler'];

/** How many numbers each form takes. */
export const COUNTS: Readonly<Record<RotationForm, number>> = {
  'quat-wxyz': 4,
  'quat-xyzw': 4,
  mat3: 9,
  mat4: 16,
  'axis-angle': 4,
  rotvec: 3,
  euler: 3,
};

/** The settings a form is read and written with. */
export interface FormSettings {
  readonly order: EulerOrder;
  readonly kind: EulerKind;
  /** Angles (Euler angles, the axis-angle angle, the rotation vector's length) in degrees, else radians. */
  readonly degrees: boolean;
  /** Matrices read and written column-major (OpenGL, cyclone's fillGLArray), else row-major as printed. */
  readonly columnMajor: boolean;
}

/** The form a bare list of `count` numbers is taken for, and the other forms with that count. */
export interface Detected {
  readonly form: RotationForm;
  readonly alternatives: readonly RotationForm[];
}

/**
 * Form detection from a count of numbers: 3 → Euler angles (or a rotation vector), 4 → quaternion
 * (w, x, y, z) (or (x, y, z, w), or axis-angle), 9 → 3×3 matrix, 16 → 4×4 matrix; any other count → null.
 */
export function detect(count: number): Detected | null {
  switch (count) {
    case 3:
      return { form: 'euler', alternatives: ['rotvec'] };
    case 4:
      return { form: 'quat-wxyz', alternatives: ['quat-xyzw', 'axis-angle'] };
    case 9:
      return { form: 'mat3', alternatives: [] };
    case 16:
      return { form: 'mat4', alternatives: [] };
    default:
      return null;
  }
}

/** What a reading found: refusals (no rotation), corrections (the rotation used differs from the input) and notes. */
export type Issue =
  | { readonly code: 'count'; readonly expected: number; readonly got: number }
  | { readonly code: 'not-finite' }
  | { readonly code: 'zero-quaternion' }
  | { readonly code: 'non-unit'; readonly norm: number }
  | { readonly code: 'zero-axis' }
  | { readonly code: 'axis-length'; readonly length: number }
  | { readonly code: 'not-orthonormal'; readonly error: number; readonly det: number }
  | { readonly code: 'reflection'; readonly error: number; readonly det: number }
  | { readonly code: 'singular'; readonly error: number; readonly det: number }
  | { readonly code: 'translation'; readonly t: Vec3 }
  | { readonly code: 'projective'; readonly row: readonly number[] };

/** A list of numbers read as a form. */
export interface Reading {
  /** The rotation (a unit quaternion), or null when the input was refused. */
  readonly q: Quat | null;
  /** Everything that is wrong with the input or was changed to read it, in order. */
  readonly issues: readonly Issue[];
  /** The form's numbers of the rotation actually used, when they differ from the input (q/|q|, the nearest rotation, …); else null. */
  readonly corrected: readonly number[] | null;
}

const REFUSALS: ReadonlySet<Issue['code']> = new Set(['count', 'not-finite', 'zero-quaternion', 'zero-axis', 'reflection', 'singular']);

/** True for the issues that refuse the input (no rotation is read). */
export function isRefusal(issue: Issue): boolean {
  return REFUSALS.has(issue.code);
}

const angleOut = (rad: number, s: FormSettings): number => (s.degrees ? toDegrees(rad) : rad);
const angleIn = (x: number, s: FormSettings): number => (s.degrees ? toRadians(x) : x);

/** The numbers of rotation q (unit) in `form`; quaternions keep q's sign, the others are the same for q and −q except axis-angle (θ > π for w < 0). */
export function write(q: Quat, form: RotationForm, s: FormSettings): number[] {
  switch (form) {
    case 'quat-wxyz':
      return [q.w, q.x, q.y, q.z];
    case 'quat-xyzw':
      return [q.x, q.y, q.z, q.w];
    case 'mat3': {
      const m = quat.toMat3(q);
      return s.columnMajor ? mat3.toColumnMajor(m) : [...m];
    }
    case 'mat4': {
      const m = quat.toMat4(q);
      return s.columnMajor ? mat4.toColumnMajor(m) : [...m];
    }
    case 'axis-angle': {
      const { axis, angle } = quat.toAxisAngle(q);
      return [axis[0], axis[1], axis[2], angleOut(angle, s)];
    }
    case 'rotvec':
      return rotationVector.fromQuat(q).map((c) => angleOut(c, s));
    case 'euler':
      return euler.fromQuat(q, s.order, s.kind).map((a) => angleOut(a, s));
  }
}

/** Reads `values` as `form` (see Reading); never throws, never returns NaN. */
export function read(values: readonly number[], form: RotationForm, s: FormSettings): Reading {
  const expected = COUNTS[form];
  if (values.length !== expected) return refuse({ code: 'count', expected, got: values.length });
  if (!values.every(Number.isFinite)) return refuse({ code: 'not-finite' });
  switch (form) {
    case 'quat-wxyz':
    case 'quat-xyzw': {
      const [a, b, c, d] = values;
      return readQuat(form === 'quat-wxyz' ? { w: a, x: b, y: c, z: d } : { w: d, x: a, y: b, z: c }, form, s);
    }
    case 'mat3':
      return readMatrix(s.columnMajor ? mat3.fromColumnMajor(values) : values, [], form, s);
    case 'mat4':
      return readMat4(s.columnMajor ? mat4.fromColumnMajor(values) : values, s);
    case 'axis-angle':
      return readAxisAngle([values[0], values[1], values[2]], angleIn(values[3], s), values[3]);
    case 'rotvec':
      return {
        q: rotationVector.toQuat([angleIn(values[0], s), angleIn(values[1], s), angleIn(values[2], s)]),
        issues: [],
        corrected: null,
      };
    case 'euler':
      return {
        q: euler.toQuat([angleIn(values[0], s), angleIn(values[1], s), angleIn(values[2], s)], s.order, s.kind),
        issues: [],
        corrected: null,
      };
  }
}

function refuse(issue: Issue, before: readonly Issue[] = []): Reading {
  return { q: null, issues: [...before, issue], corrected: null };
}

function readQuat(q: Quat, form: RotationForm, s: FormSettings): Reading {
  const n = quat.norm(q);
  if (n === 0) return refuse({ code: 'zero-quaternion' });
  if (Math.abs(n - 1) <= EPSILON) return { q: quat.normalize(q), issues: [], corrected: null };
  const u = quat.normalize(q);
  return { q: u, issues: [{ code: 'non-unit', norm: n }], corrected: write(u, form, s) };
}

function readAxisAngle(axis: Vec3, angle: number, typedAngle: number): Reading {
  const length = Math.hypot(axis[0], axis[1], axis[2]);
  if (length === 0) return refuse({ code: 'zero-axis' });
  const q = quat.fromAxisAngle(axis, angle);
  if (Math.abs(length - 1) <= EPSILON) return { q, issues: [], corrected: null };
  const u = normalize(axis);
  return { q, issues: [{ code: 'axis-length', length }], corrected: [u[0], u[1], u[2], typedAngle] };
}

/** A 3×3 block read as a rotation: exact (‖RᵀR − I‖_F and |det − 1| within EPSILON), else the nearest rotation, else refused. */
function readMatrix(m: Mat3, notes: readonly Issue[], form: RotationForm, s: FormSettings): Reading {
  const error = mat3.orthonormalityNorm(m);
  const det = mat3.det(m);
  if (error <= EPSILON && Math.abs(det - 1) <= EPSILON) {
    const q = quat.fromMat3(m);
    return { q, issues: notes, corrected: notes.length ? write(q, form, s) : null };
  }
  const r = mat3.nearestRotation(m);
  if (r === null) return refuse({ code: det < 0 ? 'reflection' : 'singular', error, det }, notes);
  const q = quat.fromMat3(r);
  return { q, issues: [...notes, { code: 'not-orthonormal', error, det }], corrected: write(q, form, s) };
}

/** A 4×4 matrix: its upper-left 3×3 block as a rotation; a translation or a bottom row other than (0, 0, 0, 1) is noted and ignored. */
function readMat4(m: readonly number[], s: FormSettings): Reading {
  const notes: Issue[] = [];
  const t = mat4.getTranslation(m);
  if (t[0] !== 0 || t[1] !== 0 || t[2] !== 0) notes.push({ code: 'translation', t });
  const row = m.slice(12, 16);
  if (row[0] !== 0 || row[1] !== 0 || row[2] !== 0 || row[3] !== 1) notes.push({ code: 'projective', row });
  return readMatrix(mat4.getMat3(m), notes, 'mat4', s);
}
