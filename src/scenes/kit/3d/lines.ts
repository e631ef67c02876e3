// Lines whose points change with the state (arcs, circles, paths): a fixed number of points in one
// buffer, rewritten in place, never culled (their bounding sphere would go stale).
import { BufferAttribute, BufferGeometry, Line, LineLoop, type Material } from 'three';

/** A line (or a closed loop) of `count` points, all at the origin until set. */
export function polyline(count: number, material: Material, loop = false): Line {
  const geometry = new BufferGeometry().setAttribute('position', new BufferAttribute(new Float32Array(count * 3), 3));
  const line = loop ? new LineLoop(geometry, material) : new Line(geometry, material);
  line.frustumCulled = false;
  return line;
}

/** The point buffer of a polyline (x, y, z per point): write it, then call `changed(line)`. */
export const pointsOf = (line: Line): Float32Array => line.geometry.getAttribute('position').array as Float32Array;

/** Marks a polyline's points as rewritten. */
export function changed(line: Line): void {
  line.geometry.getAttribute('position').needsUpdate = true;
}

/** Sets a polyline's points from `points` (the last one repeats if there are fewer). */
export function setPoints(line: Line, points: readonly (readonly number[])[]): void {
  const a = pointsOf(line);
  const n = a.length / 3;
  for (let i = 0; i < n; i++) a.set(points[Math.min(i, points.length - 1)], i * 3);
  changed(line);
}
