// Framing what a scene draws: how far from its target a perspective camera must stand, along the
// direction it looks now, for a set of points to stay inside its frame.
import { Vector3, type PerspectiveCamera } from 'three';

const right = new Vector3();
const up = new Vector3();
const back = new Vector3();
const q = new Vector3();

/**
 * The least distance from `target` (along the camera's current view direction; the camera looks
 * at `target`) at which every point projects within ±`margin` of the frame in normalized device
 * coordinates, and lies in front of the near plane. Uses the camera's fov and aspect as they are.
 */
export function fitDistance(points: Iterable<Vector3>, target: Vector3, camera: PerspectiveCamera, margin = 0.9): number {
  camera.updateMatrixWorld();
  right.setFromMatrixColumn(camera.matrixWorld, 0).normalize();
  up.setFromMatrixColumn(camera.matrixWorld, 1).normalize();
  back.setFromMatrixColumn(camera.matrixWorld, 2).normalize(); // from the target toward the camera
  const tanV = Math.tan((camera.fov * Math.PI) / 360) * margin;
  const tanH = tanV * camera.aspect;
  let need = 0;
  for (const p of points) {
    q.subVectors(p, target);
    // Depth in front of the camera at distance D is D − q·back; the point fits when its sideways
    // offsets stay within tan(half-fov) of that depth.
    const along = q.dot(back);
    need = Math.max(need, Math.abs(q.dot(right)) / tanH + along, Math.abs(q.dot(up)) / tanV + along, camera.near * 2 + along);
  }
  return need;
}
