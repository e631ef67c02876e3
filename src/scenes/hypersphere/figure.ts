// The pieces `hypersphere`'s views draw with: a path of projected points that breaks where a point
// is at infinity or beyond the drawing's limit (never a NaN vertex), dots, a small box with its axes
// turned by a quaternion, and the unit sphere's faint shell with its three great circles.
// Everything is made once and rewritten in place; the stage frees what is under its root.
import {
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  SphereGeometry,
  type ColorRepresentation,
} from 'three';
import { mat4, type Quat, type Vec3 } from '../../math';
import { Arrow } from '../kit/arrow';
import { AXIS_COLORS } from '../kit/constants';
import { setObjectMatrix } from '../kit/3d/mover';
import { polyline, pointsOf, changed } from '../kit/3d/lines';
import { DRAW_LIMIT, SCALE } from './logic';

export { SCALE };

/** A path of up to `capacity` points drawn as segments; a segment with an end at infinity or beyond DRAW_LIMIT is left out. */
export class ProjectedPath {
  readonly line: LineSegments;
  private readonly buf: Float32Array;

  constructor(
    private readonly capacity: number,
    readonly material: LineBasicMaterial,
  ) {
    this.buf = new Float32Array(capacity * 6);
    const geometry = new BufferGeometry().setAttribute('position', new BufferAttribute(this.buf, 3));
    this.line = new LineSegments(geometry, material);
    this.line.frustumCulled = false;
  }

  /** The points (projection units, null = infinity), scaled to the world; `closed` joins the last to the first. */
  set(points: readonly (Vec3 | null)[], scale = SCALE, closed = false): void {
    const b = this.buf;
    const n = points.length;
    const segments = Math.min(this.capacity, closed ? n : n - 1);
    let k = 0;
    for (let i = 0; i < segments; i++) {
      const p = points[i],
        q = points[(i + 1) % n];
      if (!inside(p, scale) || !inside(q, scale)) continue;
      for (let c = 0; c < 3; c++) {
        b[k + c] = p[c] * scale;
        b[k + 3 + c] = q[c] * scale;
      }
      k += 6;
    }
    b.fill(0, k);
    this.line.geometry.getAttribute('position').needsUpdate = true;
    this.line.geometry.setDrawRange(0, k / 3);
  }
}

/** A point drawn (finite and within DRAW_LIMIT of the origin once scaled). */
function inside(p: Vec3 | null, scale: number): p is Vec3 {
  if (p === null) return false;
  const l = Math.hypot(p[0], p[1], p[2]) * scale;
  return Number.isFinite(l) && l <= DRAW_LIMIT;
}

/** A dot: a small sphere; `place(null)` hides it. */
export function dot(color: ColorRepresentation, radius = 0.09): Mesh & { place(p: Vec3 | null): void } {
  const m = new Mesh(new SphereGeometry(radius, 16, 10), new MeshLambertMaterial({ color }));
  return Object.assign(m, {
    place(p: Vec3 | null) {
      m.visible = p !== null;
      if (p) m.position.set(p[0], p[1], p[2]);
    },
  });
}

/** A small box with red/green/blue axes, turned by a unit quaternion (mat4.fromOrientationAndPos). */
export class SmallBox {
  readonly group = new Group();

  constructor(size = 0.5, color: ColorRepresentation = '#e5534b') {
    this.group.add(new Mesh(new BoxGeometry(size, size, size), new MeshLambertMaterial({ color })));
    AXIS_COLORS.forEach((c, i) => {
      const a = new Arrow(c, 0.022, 0.12);
      const l = size * 1.25;
      a.setXYZ(0, 0, 0, i === 0 ? l : 0, i === 1 ? l : 0, i === 2 ? l : 0);
      this.group.add(a);
    });
  }

  /** Turned by q, centred at `at` (world). */
  set(q: Quat, at: Vec3): void {
    setObjectMatrix(this.group, mat4.fromOrientationAndPos(q, at));
  }
}

/** The unit sphere (w = 0, the pure unit quaternions) at SCALE: a faint shell and its three great circles. */
export function unitSphere(
  shellColor: ColorRepresentation,
  lineColor: ColorRepresentation,
): { group: Group; shell: MeshBasicMaterial; lines: LineBasicMaterial } {
  const group = new Group();
  const shell = new MeshBasicMaterial({ color: shellColor, transparent: true, opacity: 0.08, depthWrite: false });
  group.add(new Mesh(new SphereGeometry(SCALE, 40, 20), shell));
  const lines = new LineBasicMaterial({ color: lineColor });
  for (let a = 0; a < 3; a++) group.add(circle(a, SCALE, lines));
  return { group, shell, lines };
}

/** The circle of radius r about world axis `a` (0 x, 1 y, 2 z), through the origin's plane. */
export function circle(a: number, r: number, material: LineBasicMaterial, n = 96) {
  const line = polyline(n, material, true);
  const buf = pointsOf(line);
  for (let i = 0; i < n; i++) {
    const th = (2 * Math.PI * i) / n;
    const u = Math.cos(th) * r,
      v = Math.sin(th) * r;
    buf.set(a === 0 ? [0, u, v] : a === 1 ? [u, 0, v] : [u, v, 0], i * 3);
  }
  changed(line);
  return line;
}
