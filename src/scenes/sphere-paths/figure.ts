// What `sphere-paths` draws in 3D: a unit sphere (faint shell and three great circles), for each
// method the three paths its body axes' tips trace (one colour per method), a dot per tip at t,
// the keys' axis tips (draggable, in the axes' colours) with labels, and slerp's body axes at t.
// Everything lives under the stage's root (the stage frees it). Scaled: the unit sphere is R wide.
import { Group, LineBasicMaterial, Mesh, MeshBasicMaterial, MeshLambertMaterial, SphereGeometry, type Camera } from 'three';
import type { SceneKit } from '../kit/scene';
import type { Stage3D } from '../kit/3d/stage';
import { polyline, pointsOf, changed } from '../kit/3d/lines';
import { Arrow } from '../kit/arrow';
import { AXIS_COLORS } from '../kit/constants';
import { LabelLayer } from '../kit/labels';
import type { Mat3, Vec3 } from '../../math';
import { SAMPLES_PER_SEGMENT, tipOf, type Method } from './logic';
import { METHOD_COLORS } from './text';

/** The sphere's radius in world units. */
export const R = 2.4;
const MAX_POINTS = 3 * SAMPLES_PER_SEGMENT + 1;
const CIRCLE_POINTS = 96;

/** One method's three tip paths and its three dots at t. */
class MethodPaths {
  readonly group = new Group();
  private readonly lines;
  private readonly dots: Mesh[];

  constructor(color: string, dotGeometry: SphereGeometry) {
    const material = new LineBasicMaterial({ color, linewidth: 2 });
    this.lines = [0, 1, 2].map(() => polyline(MAX_POINTS, material));
    const dotMaterial = new MeshBasicMaterial({ color });
    this.dots = [0, 1, 2].map(() => new Mesh(dotGeometry, dotMaterial));
    this.group.add(...this.lines, ...this.dots);
  }

  /** The paths (x, y, z tips), scaled to the sphere. */
  setPaths(paths: readonly (readonly Vec3[])[]): void {
    paths.forEach((path, a) => {
      const buf = pointsOf(this.lines[a]);
      for (let i = 0; i < MAX_POINTS; i++) {
        const p = path[Math.min(i, path.length - 1)];
        buf[i * 3] = p[0] * R;
        buf[i * 3 + 1] = p[1] * R;
        buf[i * 3 + 2] = p[2] * R;
      }
      changed(this.lines[a]);
    });
  }

  /** The dots at the tips of M (a matrix lerp's tips may sit inside the sphere); null hides them. */
  setDots(m: Mat3 | null): void {
    this.dots.forEach((d, a) => {
      d.visible = m !== null;
      if (m) d.position.set(m[a] * R, m[3 + a] * R, m[6 + a] * R);
    });
  }
}

export class SphereFigure {
  /** The keys' axis tips: key k's axis a is handle 3k + a (the drag handles, in this order). */
  readonly handles: Mesh[] = [];
  private readonly methods = new Map<Method, MethodPaths>();
  private readonly body = AXIS_COLORS.map((c) => new Arrow(c, 0.045, 0.26));
  private readonly shell: MeshBasicMaterial;
  private readonly circles: LineBasicMaterial;
  private readonly labels: LabelLayer;

  constructor(
    private readonly kit: SceneKit<'sphere-paths'>,
    stage: Stage3D,
  ) {
    const { root } = stage;
    const c = kit.host.colors();
    this.shell = new MeshBasicMaterial({ color: c.muted, transparent: true, opacity: 0.07, depthWrite: false });
    root.add(new Mesh(new SphereGeometry(R, 48, 24), this.shell));
    this.circles = new LineBasicMaterial({ color: c.grid });
    for (let a = 0; a < 3; a++) root.add(greatCircle(a, this.circles));
    const dot = new SphereGeometry(0.07, 12, 8);
    for (const [m, color] of Object.entries(METHOD_COLORS) as [Method, string][]) {
      const paths = new MethodPaths(color, dot);
      this.methods.set(m, paths);
      root.add(paths.group);
    }
    const tipGeometry = new SphereGeometry(0.13, 16, 10);
    const tipMaterials = AXIS_COLORS.map((color) => new MeshLambertMaterial({ color }));
    for (let k = 0; k < 4; k++) for (let a = 0; a < 3; a++) this.handles.push(new Mesh(tipGeometry, tipMaterials[a]));
    root.add(...this.handles, ...this.body);
    this.labels = kit.own(new LabelLayer(kit.host.viewport));
    this.theme();
  }

  /** Method `m`'s paths (or hides them). */
  setPaths(m: Method, paths: readonly (readonly Vec3[])[] | null): void {
    const p = this.methods.get(m)!;
    p.group.visible = paths !== null;
    if (paths) p.setPaths(paths);
  }

  /** Method `m`'s dots at t. */
  setDots(m: Mat3 | null, method: Method): void {
    this.methods.get(method)!.setDots(m);
  }

  /** The keys' axis tips (count keys shown). */
  setKeys(keys: readonly Mat3[]): void {
    this.handles.forEach((h, i) => {
      const k = Math.floor(i / 3);
      h.visible = k < keys.length;
      if (h.visible) {
        const tip = tipOf(keys[k], i % 3);
        h.position.set(tip[0] * R, tip[1] * R, tip[2] * R);
      }
    });
    for (let k = 0; k < 4; k++) this.labels.show(`q${k}`, k < keys.length);
  }

  /** Slerp's body axes at t, from the centre. */
  setBody(m: Mat3): void {
    this.body.forEach((arrow, a) => arrow.set([0, 0, 0], [m[a] * R * 0.8, m[3 + a] * R * 0.8, m[6 + a] * R * 0.8]));
  }

  /** The key labels q₀ … next to their x tips. */
  placeLabels(camera: Camera, w: number, h: number): void {
    this.labels.frame(camera, w, h);
    for (let k = 0; k < 4; k++) {
      const p = this.handles[3 * k].position;
      if (this.handles[3 * k].visible) this.labels.at(`q${k}`, p.x * 1.12, p.y * 1.12 + 0.15, p.z * 1.12);
    }
  }

  /** Colours from the theme. */
  theme(): void {
    const c = this.kit.host.colors();
    this.shell.color.set(c.muted);
    this.circles.color.set(c.grid);
    for (let k = 0; k < 4; k++) this.labels.set(`q${k}`, `q${'₀₁₂₃'[k]}`, c.foreground);
  }
}

/** The great circle orthogonal to world axis `a`, on the sphere. */
function greatCircle(a: number, material: LineBasicMaterial) {
  const line = polyline(CIRCLE_POINTS, material, true);
  const buf = pointsOf(line);
  for (let i = 0; i < CIRCLE_POINTS; i++) {
    const th = (2 * Math.PI * i) / CIRCLE_POINTS;
    const u = Math.cos(th) * R,
      v = Math.sin(th) * R;
    const p = a === 0 ? [0, u, v] : a === 1 ? [u, 0, v] : [u, v, 0];
    buf.set(p, i * 3);
  }
  changed(line);
  return line;
}
