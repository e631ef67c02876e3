// State → what the `rotation-2d` scene draws (@slide rotation-2d, matrix-2d, rotation-matrix-properties):
// the vector (x, y) rotated by θ, R(x, y, θ) = (x cos θ − y sin θ, x sin θ + y cos θ); the basis
// (1, 0) → (cos θ, sin θ), (0, 1) → (−sin θ, cos θ) as the columns of R; and R⁻¹ = Rᵀ.
// Pure: degrees in, every number from src/math.
import { angle2d, complex, mat2, toDegrees, toRadians, type Mat2, type Vec2 } from '../../math';

export interface Rotation2DState {
  /** Degrees. */
  readonly theta: number;
  readonly x: number;
  readonly y: number;
}

export interface Rotation2DModel {
  readonly r: Mat2;
  /** Rᵀ, R⁻¹ (the general inverse, for comparison) and RᵀR. */
  readonly rt: Mat2;
  readonly inverse: Mat2;
  readonly rtr: Mat2;
  /** RᵀR = I (to EPSILON): true for every rotation. */
  readonly orthogonal: boolean;
  readonly det: number;
  /** The turned basis: the columns of R. */
  readonly ex: Vec2;
  readonly ey: Vec2;
  readonly p: Vec2;
  /** R p, and the slide's R(x, y, θ) formula (angle2d.rotate), which must agree. */
  readonly pOut: Vec2;
  readonly pFormula: Vec2;
  /** |p| and the angles of p and R p (degrees, (−180°, 180°]). */
  readonly radius: number;
  readonly pAngle: number;
  readonly pOutAngle: number;
  /** p is the origin: rotating it changes nothing. */
  readonly atOrigin: boolean;
}

export function rotation2dModel(s: Rotation2DState): Rotation2DModel {
  const th = toRadians(s.theta);
  const r = mat2.rotation(th);
  const rt = mat2.transpose(r);
  const p: Vec2 = [s.x, s.y];
  const pOut = mat2.apply(r, p);
  const z = complex.create(s.x, s.y);
  const radius = complex.abs(z);
  return {
    r,
    rt,
    inverse: mat2.inverse(r) ?? mat2.identity(),
    rtr: mat2.mul(rt, r),
    orthogonal: mat2.approxEqual(mat2.mul(rt, r), mat2.identity()),
    det: mat2.det(r),
    ex: [r[0], r[2]],
    ey: [r[1], r[3]],
    p,
    pOut,
    pFormula: angle2d.rotate(p, th),
    radius,
    pAngle: toDegrees(complex.arg(z)),
    pOutAngle: toDegrees(complex.arg(complex.create(pOut[0], pOut[1]))),
    atOrigin: radius < 1e-12,
  };
}
