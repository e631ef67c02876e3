// What the `axis-angle` scene draws: the axis r̂ (with its drag handle), p (with its handle),
// a = (p·r̂) r̂ along the axis, b = p − a across it and r̂ × b, b turned by θ, the result p′, the
// circle b sweeps and the swept sector, and their labels.
import { Mesh, MeshBasicMaterial, MeshLambertMaterial, SphereGeometry, Vector3, type Camera, type Group } from 'three';
import { Arrow } from '../kit/arrow';
import { ACCENT, GOLD, GREY, PURPLE, RAD } from '../kit/constants';
import { LabelLayer } from '../kit/labels';
import type { SceneHost } from '../types';
import type { Vec3 } from '../../math';
import type { AxisAngleModel } from './logic';
import { Sweep } from './sweep';

/** Distance of the axis handle from the origin (the axis is drawn from −AXIS_LEN to +AXIS_LEN). */
export const HANDLE_R = 1.6;
const AXIS_LEN = 2.2;
/** Closer than this (world units), p and p′ share one label. */
const SAME_SPOT = 0.15;

const SCRATCH = new Vector3();

/** a + i·b + j·(r̂ × b), the points labels sit at. */
const inPlane = (m: AxisAngleModel, i: number, j: number, k: number): number => m.a[k] + i * m.b[k] + j * m.rxb[k];

export class AxisAngleFigure {
  readonly axisHandle: Mesh;
  readonly pHandle: Mesh;
  private readonly axisArrow = new Arrow(PURPLE, 0.014, 0.14);
  private readonly pArrow = new Arrow(GREY, 0.022, 0.12);
  private readonly aArrow = new Arrow(PURPLE, 0.03, 0.13);
  private readonly bArrow = new Arrow(GOLD, 0.02, 0.11);
  private readonly rxbArrow = new Arrow(GOLD, 0.01, 0.08);
  private readonly bRotArrow = new Arrow(ACCENT, 0.02, 0.11);
  private readonly pRotArrow = new Arrow(ACCENT, 0.03, 0.14);
  private readonly pRotDot = new Mesh(new SphereGeometry(0.04, 12, 8), new MeshBasicMaterial({ color: ACCENT }));
  private readonly sweep: Sweep;
  /** What must stay in the frame: the labels of r̂, p and p′, and the circle's extent (kit/3d/stage keepInView). */
  readonly inView: readonly Vector3[] = Array.from({ length: 7 }, () => new Vector3());

  constructor(
    private readonly host: SceneHost,
    root: Group,
    private readonly labels: LabelLayer,
  ) {
    const handleGeo = new SphereGeometry(0.075, 16, 12);
    this.axisHandle = new Mesh(handleGeo, new MeshLambertMaterial({ color: PURPLE }));
    this.pHandle = new Mesh(handleGeo, new MeshLambertMaterial({ color: GREY }));
    root.add(this.axisArrow, this.axisHandle, this.pArrow, this.pHandle, this.aArrow, this.bArrow, this.rxbArrow);
    root.add(this.bRotArrow, this.pRotArrow, this.pRotDot);
    this.sweep = new Sweep(GOLD, ACCENT, root);
    this.theme();
  }

  /** The labels' text and colours (again after a theme change). */
  theme(): void {
    const { labels } = this;
    labels.set('r', 'r̂', PURPLE);
    labels.set('p', 'p', this.host.colors().muted);
    labels.set('a', 'a', PURPLE);
    labels.set('b', 'b', GOLD);
    labels.set('rxb', 'r̂ × b', GOLD);
    labels.set('pp', 'p′', ACCENT);
    labels.set('th', 'θ', ACCENT);
  }

  /** Model `m` turned by `thetaDeg`; the axis handle sits in direction `handleDir` (the axis, or the sliders' direction when it is zero). */
  update(m: AxisAngleModel, thetaDeg: number, handleDir: Vec3): void {
    const [rx, ry, rz] = m.r;
    this.axisArrow.visible = !m.zeroAxis;
    if (!m.zeroAxis) this.axisArrow.setXYZ(-rx * AXIS_LEN, -ry * AXIS_LEN, -rz * AXIS_LEN, rx * AXIS_LEN, ry * AXIS_LEN, rz * AXIS_LEN);
    this.axisHandle.position.set(handleDir[0] * HANDLE_R, handleDir[1] * HANDLE_R, handleDir[2] * HANDLE_R);
    this.pArrow.fromOrigin(m.p);
    this.pHandle.position.set(...m.p);
    this.aArrow.fromOrigin(m.a);
    this.bArrow.set(m.a, m.p);
    this.rxbArrow.setXYZ(...m.a, m.a[0] + m.rxb[0], m.a[1] + m.rxb[1], m.a[2] + m.rxb[2]);
    this.bRotArrow.setXYZ(...m.a, m.a[0] + m.bRot[0], m.a[1] + m.bRot[1], m.a[2] + m.bRot[2]);
    // No axis, no decomposition: only p (= p′) stays.
    if (m.zeroAxis) this.bArrow.visible = this.bRotArrow.visible = false;
    this.pRotArrow.fromOrigin(m.pRot);
    this.pRotDot.position.set(...m.pRot);
    this.sweep.update(m, thetaDeg);
    this.frame(m);
  }

  /** The points that must stay in view for model `m` (labels where placeLabels puts them, and a ± b, a ± r̂ × b). */
  private frame(m: AxisAngleModel): void {
    const [r, p, pp, ...circle] = this.inView;
    r.copy(this.axisHandle.position).multiplyScalar(1.18);
    p.set(m.p[0] * 1.1, m.p[1] * 1.1 + 0.08, m.p[2] * 1.1);
    pp.set(m.pRot[0] * 1.1, m.pRot[1] * 1.1 + 0.1, m.pRot[2] * 1.1);
    const k = m.radius > 0 ? 1 : 0;
    circle.forEach((c, i) => c.set(...m.a).addScaledVector(SCRATCH.set(...(i < 2 ? m.b : m.rxb)), (i % 2 ? -1 : 1) * k));
  }

  /** Places the labels for model `m` turned by `thetaDeg`, seen by `camera` in a w × h viewport. */
  placeLabels(m: AxisAngleModel, thetaDeg: number, camera: Camera, w: number, h: number): void {
    const labels = this.labels.frame(camera, w, h);
    const hp = this.axisHandle.position;
    labels.at('r', hp.x * 1.18, hp.y * 1.18, hp.z * 1.18);
    labels.at('p', m.p[0] * 1.1, m.p[1] * 1.1 + 0.08, m.p[2] * 1.1);
    labels.at('a', m.a[0] * 0.5 - m.b[0] * 0.12, m.a[1] * 0.5 - m.b[1] * 0.12, m.a[2] * 0.5 - m.b[2] * 0.12);
    labels.at('b', inPlane(m, 0.55, 0, 0), inPlane(m, 0.55, 0, 1) + 0.08, inPlane(m, 0.55, 0, 2));
    labels.at('rxb', inPlane(m, 0, 1.12, 0), inPlane(m, 0, 1.12, 1), inPlane(m, 0, 1.12, 2));
    labels.at('pp', m.pRot[0] * 1.1, m.pRot[1] * 1.1 + 0.1, m.pRot[2] * 1.1);
    const half = (thetaDeg / 2) * RAD;
    const c = Math.cos(half) * 0.45;
    const s = Math.sin(half) * 0.45;
    labels.at('th', inPlane(m, c, s, 0), inPlane(m, c, s, 1), inPlane(m, c, s, 2));
    // Where p′ = p (no axis, θ = 0, p on the axis) one label says so instead of two on top of each other.
    const same = Math.hypot(m.pRot[0] - m.p[0], m.pRot[1] - m.p[1], m.pRot[2] - m.p[2]) < SAME_SPOT;
    labels.set('pp', same ? 'p′ = p' : 'p′');
    labels.show('p', !same);
    const visible = m.radius > 1e-9;
    labels.show('b', visible);
    labels.show('rxb', visible);
    labels.show('th', visible && Math.abs(thetaDeg) > 1e-9);
    labels.show('a', Math.hypot(...m.a) > 1e-9);
    labels.show('r', !m.zeroAxis);
  }
}
