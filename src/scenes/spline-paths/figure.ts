// What `spline-paths` draws in 3D: the five curves (the chosen one in accent, the others faint when
// asked), the control polygon of Bézier and B-spline, the keyframe handles with their orientation
// triads, the Hermite tangents with draggable tips, and the box moving along with its velocity.
// Everything lives under the stage's root (the stage frees it).
import {
  BufferAttribute,
  BufferGeometry,
  Line,
  LineBasicMaterial,
  LineDashedMaterial,
  Mesh,
  MeshLambertMaterial,
  SphereGeometry,
  Vector3,
  type Camera,
} from 'three';
import type { SceneKit } from '../kit/scene';
import type { Stage3D } from '../kit/3d/stage';
import { Mover } from '../kit/3d/mover';
import { Arrow } from '../kit/arrow';
import { ACCENT, AXIS_COLORS, PURPLE } from '../kit/constants';
import { LabelLayer } from '../kit/labels';
import { quat, type Vec3 } from '../../math';
import { CURVES, CURVE_SAMPLES, KEY_QUATS, sampleCurve, type CurveKind, type Pose } from './logic';

const TRIAD = 0.9;

/** A line strip with a fixed number of points, updated in place. */
class Strip {
  readonly line: Line;
  private readonly attr: BufferAttribute;

  constructor(
    private readonly count: number,
    material: LineBasicMaterial | LineDashedMaterial,
  ) {
    const geometry = new BufferGeometry();
    this.attr = new BufferAttribute(new Float32Array(count * 3), 3);
    geometry.setAttribute('position', this.attr);
    this.line = new Line(geometry, material);
    this.line.frustumCulled = false;
  }

  set(points: readonly Vec3[]): void {
    const a = this.attr.array as Float32Array;
    for (let i = 0; i < this.count; i++) a.set(points[Math.min(i, points.length - 1)], i * 3);
    this.attr.needsUpdate = true;
    if (this.line.material instanceof LineDashedMaterial) this.line.computeLineDistances();
  }
}

/** What the figure shows: the curve choice and the edited keyframes. */
export interface SplineShape {
  readonly curve: CurveKind;
  readonly others: boolean;
  readonly points: readonly Vec3[];
  readonly tangents: readonly Vec3[];
  readonly selected: number;
}

export class SplineFigure {
  /** Keyframe handles, then Hermite tangent tips: the drag handles, in this order. */
  readonly handles: Mesh[];
  readonly tips: Mesh[];
  private readonly curveMaterial = new LineBasicMaterial({ color: ACCENT });
  private readonly otherMaterial: LineBasicMaterial;
  private readonly polygonMaterial: LineDashedMaterial;
  /** The keyframe handles, in the theme's muted ink (theme()). */
  private readonly handleMaterial = new MeshLambertMaterial();
  private readonly activeMaterial = new MeshLambertMaterial({ color: ACCENT });
  private readonly curves = new Map<CurveKind, Strip>();
  private readonly polygon: Strip;
  private readonly tangentArrows: Arrow[];
  private readonly triads: Arrow[][];
  private readonly mover = new Mover('#f3b27a', 1.2, 1.5);
  private readonly velocityArrow: Arrow;
  private readonly labels: LabelLayer;
  private readonly v0 = new Vector3();
  private readonly v1 = new Vector3();

  constructor(
    private readonly kit: SceneKit<'spline-paths'>,
    stage: Stage3D,
    count: number,
  ) {
    const { root } = stage;
    const { host } = kit;
    const muted = host.colors().muted;
    this.otherMaterial = new LineBasicMaterial({ color: muted, transparent: true, opacity: 0.55 });
    for (const k of CURVES) {
      const s = new Strip(CURVE_SAMPLES + 1, this.otherMaterial);
      this.curves.set(k, s);
      root.add(s.line);
    }
    this.polygonMaterial = new LineDashedMaterial({ color: muted, dashSize: 0.25, gapSize: 0.18 });
    this.polygon = new Strip(count, this.polygonMaterial);
    root.add(this.polygon.line);
    const handleGeometry = new SphereGeometry(0.26, 18, 12);
    const tipGeometry = new SphereGeometry(0.18, 14, 10);
    const tipMaterial = new MeshLambertMaterial({ color: PURPLE });
    const each = <T>(make: () => T): T[] => Array.from({ length: count }, make);
    this.handles = each(() => new Mesh(handleGeometry, this.handleMaterial));
    this.tips = each(() => new Mesh(tipGeometry, tipMaterial));
    this.tangentArrows = each(() => new Arrow(PURPLE, 0.03, 0.2));
    this.triads = each(() => AXIS_COLORS.map((c) => new Arrow(c, 0.025, 0.14)));
    root.add(...this.handles, ...this.tips, ...this.tangentArrows, ...this.triads.flat());
    this.mover.addTo(root);
    this.velocityArrow = new Arrow(host.colors().foreground, 0.035, 0.22);
    root.add(this.velocityArrow);
    this.labels = kit.own(new LabelLayer(host.viewport));
    this.theme();
  }

  /** Curves, polygon, handles, tangents and triads for the curve choice and the keyframes. */
  draw(s: SplineShape): void {
    for (const k of CURVES) {
      const strip = this.curves.get(k)!;
      const on = k === s.curve || s.others;
      strip.line.visible = on;
      if (!on) continue;
      strip.set(sampleCurve(k, s.points, s.tangents));
      strip.line.material = k === s.curve ? this.curveMaterial : this.otherMaterial;
      strip.line.renderOrder = k === s.curve ? 1 : 0;
    }
    this.polygon.set(s.points);
    this.polygon.line.visible = s.curve === 'bezier' || s.curve === 'bspline';
    s.points.forEach((p, i) => this.drawKey(s, p, i));
  }

  /** Keyframe i: its handle, its Hermite tangent and tip, and its orientation's axes. */
  private drawKey(s: SplineShape, p: Vec3, i: number): void {
    const { v0, v1 } = this;
    const hermite = s.curve === 'hermite';
    this.handles[i].position.set(p[0], p[1], p[2]);
    this.handles[i].material = i === s.selected ? this.activeMaterial : this.handleMaterial;
    const m = s.tangents[i];
    const tip = this.tips[i];
    tip.position.set(p[0] + m[0] / 3, p[1] + m[1] / 3, p[2] + m[2] / 3);
    tip.visible = hermite;
    this.tangentArrows[i].visible = hermite;
    if (hermite) this.tangentArrows[i].set(v0.set(p[0], p[1], p[2]), tip.position);
    const r = quat.toMat3(KEY_QUATS[i]);
    this.triads[i].forEach((arrow, k) => {
      arrow.set(v0.set(p[0], p[1], p[2]), v1.set(p[0] + r[k] * TRIAD, p[1] + r[3 + k] * TRIAD, p[2] + r[6 + k] * TRIAD));
    });
  }

  /** The box at its pose, and its velocity arrow. */
  place(pose: Pose): void {
    this.mover.setMatrix(pose.matrix);
    const p = pose.position;
    const v = pose.velocity;
    this.velocityArrow.set(this.v0.set(p[0], p[1], p[2]), this.v1.set(p[0] + v[0] * 0.12, p[1] + v[1] * 0.12, p[2] + v[2] * 0.12));
  }

  /** The keyframes' labels p0 … p4 just above them. */
  placeLabels(points: readonly Vec3[], cam: Camera, w: number, h: number): void {
    points.forEach((p, i) => this.labels.place(`p${i}`, p[0], p[1] + 0.6, p[2], cam, w, h));
  }

  /** Colours from the theme. */
  theme(): void {
    const c = this.kit.host.colors();
    this.otherMaterial.color.set(c.muted);
    this.velocityArrow.material.color.set(c.foreground);
    this.polygonMaterial.color.set(c.muted);
    this.handleMaterial.color.set(c.muted);
    this.handles.forEach((_, i) => this.labels.set(`p${i}`, `p${i}`, c.foreground));
  }
}
