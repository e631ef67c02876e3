// State → what the `homogeneous` scene draws: one matrix M = T·R applied to a point (h = 1) and to
// a vector (h = 0; the homogeneous coordinate is h on the slides, w being the quaternion's). Pure: tested without a browser.
import { mat4, quat, toRadians, type Mat4, type Vec3 } from '../../math';

export interface HomogeneousState {
  /** Rotation about y, degrees. */
  readonly angle: number;
  readonly translate: Vec3;
}

export interface HomogeneousModel {
  readonly m: Mat4;
  readonly point: Vec3;
  readonly vector: Vec3;
  readonly pointOut: Vec3;
  readonly vectorOut: Vec3;
}

/** The point and the vector both start at (2, 0, 0)… as coordinates; only the point moves with T. */
export const POINT: Vec3 = [2, 0, 0];
export const VECTOR: Vec3 = [2, 0, 0];

export function homogeneousModel(s: HomogeneousState): HomogeneousModel {
  const m = mat4.fromOrientationAndPos(quat.fromAxisAngle([0, 1, 0], toRadians(s.angle)), s.translate);
  return { m, point: POINT, vector: VECTOR, pointOut: mat4.transformPoint(m, POINT), vectorOut: mat4.transformDirection(m, VECTOR) };
}
