// State → what `sphere-paths` draws: key orientations (rotation vectors in degrees, 2 to 4 keys)
// and, for each interpolation method, the rotation at t, the paths the tips of the body's x, y, z
// axes trace on the unit sphere, and the angular speed |ω| over t. Methods: Euler-angle lerp (in a
// chosen order, intrinsic), entrywise matrix lerp (not a rotation: its tips leave the sphere), the
// same re-orthonormalised (nearest rotation, polar decomposition), nlerp, slerp and squad. With
// more than two keys every method goes key to key in equal segments of t (squad is C¹ across
// keys). "Long way" (q₁ → −q₁) only changes the quaternion methods: Euler angles and matrices
// cannot tell q from −q. Pure: tested without a browser; every number comes from src/math.
import {
  EPSILON,
  euler,
  mat3,
  quat,
  rotationVector,
  spline,
  toDegrees,
  toRadians,
  type EulerOrder,
  type Mat3,
  type Quat,
  type Vec3,
} from '../../math';

export type Method = 'euler' | 'matrix' | 'ortho' | 'nlerp' | 'slerp' | 'squad';
export const METHODS: readonly Method[] = ['euler', 'matrix', 'ortho', 'nlerp', 'slerp', 'squad'];

/** What the logic reads of the scene's state. */
export interface PathsInput {
  readonly keys: number;
  readonly k0: Vec3;
  readonly k1: Vec3;
  readonly k2: Vec3;
  readonly k3: Vec3;
  readonly order: EulerOrder;
  readonly long: boolean;
}

/** Samples per segment between two keys, for the paths and the speed plot. */
export const SAMPLES_PER_SEGMENT = 64;

/** The key orientations: unit quaternions from the rotation vectors (degrees), 2 to 4 of them. */
export function keyQuats(s: PathsInput): Quat[] {
  const vs = [s.k0, s.k1, s.k2, s.k3].slice(0, Math.max(2, Math.min(4, Math.round(s.keys))));
  return vs.map((v) => rotationVector.toQuat([toRadians(v[0]), toRadians(v[1]), toRadians(v[2])]));
}

/**
 * Keys as the quaternion methods take them: each on its predecessor's hemisphere (the short way),
 * and on the long way q₁ → −q₁ (the first segment goes round the other side; later ones stay short).
 */
export function quatPath(keys: readonly Quat[], long: boolean): Quat[] {
  const out: Quat[] = [];
  for (const k of keys) {
    const prev = out[out.length - 1];
    const q = prev !== undefined && quat.dot(prev, k) < 0 ? quat.negate(k) : k;
    out.push(long && out.length === 1 ? quat.negate(q) : q);
  }
  return out;
}

/** The segment and local u of global t (clamped to [0, 1]; a non-finite t reads as 0). */
const segmentOf = (keys: readonly Quat[], t: number) => spline.segmentAt(keys.length - 1, Number.isFinite(t) ? t : 0);

/** The rotation of `method` at global t ∈ [0, 1], as a 3×3 matrix (not a rotation for 'matrix'; null where 'ortho' meets a singular lerp). */
export function matrixAt(method: Method, keys: readonly Quat[], order: EulerOrder, long: boolean, t: number): Mat3 | null {
  if (method === 'matrix' || method === 'ortho') {
    const { index: i, u } = segmentOf(keys, t);
    const m = mat3.lerp(quat.toMat3(keys[i]), quat.toMat3(keys[i + 1]), u);
    return method === 'matrix' ? m : mat3.nearestRotation(m);
  }
  const q = quatAt(method, keys, order, long, t);
  return q && quat.toMat3(q);
}

/** The unit quaternion of a rotation-valued method at t (null for 'matrix', and for 'ortho' at a singular lerp). */
export function quatAt(method: Method, keys: readonly Quat[], order: EulerOrder, long: boolean, t: number): Quat | null {
  const path = quatPath(keys, long);
  const { index: i, u } = segmentOf(keys, t);
  switch (method) {
    case 'euler': {
      const a = euler.fromQuat(keys[i], order, 'euler');
      const b = euler.fromQuat(keys[i + 1], order, 'euler');
      return euler.toQuat([a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u], order, 'euler');
    }
    case 'matrix':
      return null;
    case 'ortho': {
      const m = matrixAt('ortho', keys, order, long, t);
      return m && quat.fromMat3(m);
    }
    case 'nlerp':
      // The path's keys are already signed (short, or long on the first segment): lerp, then normalise.
      return quat.normalize(quat.lerp(path[i], path[i + 1], u));
    case 'slerp':
      return quat.slerpNoFlip(path[i], path[i + 1], u);
    case 'squad':
      return squadAt(path, i, u);
  }
}

/** Squad on segment i of keys already on the path's hemispheres (end keys are their own missing neighbours). */
function squadAt(k: readonly Quat[], i: number, u: number): Quat {
  const at = (j: number) => k[Math.max(0, Math.min(k.length - 1, j))];
  const s0 = quat.squadControlPoint(at(i - 1), k[i], k[i + 1]);
  const s1 = quat.squadControlPoint(k[i], k[i + 1], at(i + 2));
  return quat.squad(k[i], k[i + 1], s0, s1, u);
}

/** The tip of body axis `axis` (0 x, 1 y, 2 z) under M: its column. */
export const tipOf = (m: Mat3, axis: number): Vec3 => [m[axis], m[3 + axis], m[6 + axis]];

/** The global t of every sample: SAMPLES_PER_SEGMENT per segment, both ends included. */
export function sampleTimes(keyCount: number): number[] {
  const n = (keyCount - 1) * SAMPLES_PER_SEGMENT;
  return Array.from({ length: n + 1 }, (_, i) => i / n);
}

/**
 * The three tip paths of `method` (x, y, z), one point per sample time. Where 'ortho' has no
 * rotation (the lerp is singular, e.g. at the middle of a half turn) the path repeats its last point.
 */
export function tipPaths(method: Method, keys: readonly Quat[], order: EulerOrder, long: boolean): [Vec3[], Vec3[], Vec3[]] {
  const out: [Vec3[], Vec3[], Vec3[]] = [[], [], []];
  let last: Mat3 = quat.toMat3(keys[0]);
  for (const t of sampleTimes(keys.length)) {
    last = matrixAt(method, keys, order, long, t) ?? last;
    for (let a = 0; a < 3; a++) out[a].push(tipOf(last, a));
  }
  return out;
}

export interface SpeedProfile {
  /** Mid-points of the sample intervals (a jump at a key is drawn as a jump). */
  readonly t: number[];
  /** |ω| in degrees per unit t, one per interval; NaN where the method has no rotation at an end. */
  readonly speed: number[];
}

/**
 * Angular speed |ω(t)| of a rotation-valued method: the angle between its rotations at the ends of
 * each sample interval over the interval's length ('matrix' is not a rotation: no profile).
 */
export function speedProfile(method: Method, keys: readonly Quat[], order: EulerOrder, long: boolean): SpeedProfile {
  const ts = sampleTimes(keys.length);
  const t: number[] = [];
  const speed: number[] = [];
  const qs = ts.map((x) => quatAt(method, keys, order, long, x));
  for (let i = 0; i + 1 < ts.length; i++) {
    const a = qs[i],
      b = qs[i + 1];
    t.push((ts[i] + ts[i + 1]) / 2);
    speed.push(a && b ? toDegrees(quat.angleBetween(a, b)) / (ts[i + 1] - ts[i]) : NaN);
  }
  return { t, speed };
}

/**
 * How far the entrywise matrix lerp is from a rotation at t: ‖MᵀM − I‖_F and det M. Between two
 * different keys det M = 1 − 2u(1 − u)(1 − cos φ) < 1 (φ the angle between them): M is a rotation
 * only at a key (u = 0 or 1) or between equal keys, where `rotation` is true (‖MᵀM − I‖ ≤ EPSILON).
 */
export function matrixDefect(keys: readonly Quat[], t: number): { error: number; det: number; rotation: boolean } {
  const m = matrixAt('matrix', keys, 'XYZ', false, t)!;
  const error = mat3.orthonormalityNorm(m);
  return { error, det: mat3.det(m), rotation: error <= EPSILON };
}

/** The total angle slerp turns through from the first key to the last, degrees (the sum over segments; for two keys the long way's is 360° − the short way's). */
export function slerpTurn(keys: readonly Quat[], long: boolean): number {
  const path = quatPath(keys, long);
  let sum = 0;
  // Twice the 4D angle between consecutive keys as given, 4·atan2(|a − b|, |a + b|) (no acos: exact near 0° and 360°).
  for (let i = 0; i + 1 < path.length; i++) {
    const a = path[i],
      b = path[i + 1];
    sum += 4 * Math.atan2(Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z), Math.hypot(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z));
  }
  return toDegrees(sum);
}

export interface MethodReading {
  readonly method: Method;
  /** The rotation at t (null: 'matrix' where it is no rotation, or 'ortho' at a singular lerp). */
  readonly q: Quat | null;
  /** Its angle to slerp's rotation at t, degrees (null when q is). */
  readonly toSlerp: number | null;
}

/** The entrywise matrix lerp at t as a rotation, where it is one (at a key, or between equal keys; matrixDefect), else null. */
function matrixRotationAt(keys: readonly Quat[], t: number): Quat | null {
  return matrixDefect(keys, t).rotation ? quat.fromMat3(matrixAt('matrix', keys, 'XYZ', false, t)!) : null;
}

/** Each method's rotation at t and its angle to slerp's. */
export function readings(keys: readonly Quat[], order: EulerOrder, long: boolean, t: number): MethodReading[] {
  const ref = quatAt('slerp', keys, order, long, t)!;
  return METHODS.map((method) => {
    const q = method === 'matrix' ? matrixRotationAt(keys, t) : quatAt(method, keys, order, long, t);
    return { method, q, toSlerp: q && toDegrees(quat.angleBetween(q, ref)) };
  });
}
