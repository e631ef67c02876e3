// What the `two-vectors` scene draws: the unit sphere and its equator, v₁ and v₂ with their drag
// handles, r = v₁ × v₂, where q v₁ q⁻¹ lands, the axis the chosen q turns about, and the path q
// takes v₁ along (v₁ turned about q's axis from 0 to q's angle).
import {
  CylinderGeometry,
  LineBasicMaterial,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  Quaternion,
  SphereGeometry,
  Vector3,
  type Camera,
  type Group,
  type Line,
} from 'three';
import { Arrow } from '../kit/arrow';
import { ACCENT, GOLD, PURPLE } from '../kit/constants';
import { polyline, pointsOf, changed } from '../kit/3d/lines';
import type { LabelLayer } from '../kit/labels';
import type { SceneHost } from '../types';
import { axisAngle } from '../../math';
import type { TwoVectorsModel } from './logic';
import { tr } from '../../i18n/text';

const ARC_POINTS = 64;
const UP = new Vector3(0, 1, 0);

/** The faint unit sphere and its equator. */
function unitSphere(root: Group): void {
  const sphere = new Mesh(
    new SphereGeometry(1, 32, 20),
    new MeshLambertMaterial({ color: '#9aa4b1', transparent: true, opacity: 0.16, depthWrite: false }),
  );
  sphere.renderOrder = -1;
  const equator = polyline(ARC_POINTS, new LineBasicMaterial({ color: '#8c959f', transparent: true, opacity: 0.6 }), true);
  const ring = pointsOf(equator);
  for (let i = 0; i < ARC_POINTS; i++) {
    const t = (2 * Math.PI * i) / ARC_POINTS;
    ring.set([Math.cos(t), 0, Math.sin(t)], i * 3);
  }
  root.add(sphere, equator);
}

export class TwoVectorsFigure {
  /** The tips of v₁ and v₂, dragged on the unit sphere. */
  readonly handles: readonly [Mesh, Mesh];
  private readonly v1Arrow = new Arrow(ACCENT, 0.025, 0.12);
  private readonly v2Arrow = new Arrow(PURPLE, 0.025, 0.12);
  private readonly landedArrow = new Arrow('#24292f', 0.011, 0.08);
  private readonly crossArrow = new Arrow(GOLD, 0.02, 0.1);
  /** The axis the chosen q turns about, through the origin. */
  private readonly qAxisLine = new Mesh(new CylinderGeometry(0.008, 0.008, 3, 6), new MeshBasicMaterial({ color: GOLD }));
  private readonly arcMaterial = new LineBasicMaterial({ color: '#24292f' });
  private readonly arc: Line = polyline(ARC_POINTS + 1, this.arcMaterial);
  private readonly q3 = new Quaternion();
  private readonly dir = new Vector3();

  constructor(
    private readonly host: SceneHost,
    root: Group,
    private readonly labels: LabelLayer,
  ) {
    unitSphere(root);
    const handleGeo = new SphereGeometry(0.07, 16, 12);
    this.handles = [
      new Mesh(handleGeo, new MeshLambertMaterial({ color: ACCENT })),
      new Mesh(handleGeo, new MeshLambertMaterial({ color: PURPLE })),
    ];
    root.add(this.qAxisLine, this.arc, this.v1Arrow, this.v2Arrow, this.landedArrow, this.crossArrow, ...this.handles);
    this.theme();
  }

  /** The labels' text and the theme's ink on the arrow and path that use it. */
  theme(): void {
    const { labels } = this;
    const c = this.host.colors();
    labels.set('v1', 'v₁', ACCENT);
    labels.set('v2', 'v₂', PURPLE);
    labels.set('r', 'r = v₁ × v₂', GOLD);
    labels.set('land', 'q v₁ q⁻¹', c.foreground);
    labels.set('axis', tr('q 의 회전축', 'Rotation axis of q'), GOLD);
    this.landedArrow.material.color.set(c.foreground);
    this.arcMaterial.color.set(c.foreground);
  }

  update(m: TwoVectorsModel): void {
    this.v1Arrow.fromOrigin(m.u1);
    this.handles[0].position.set(...m.u1);
    this.v2Arrow.fromOrigin(m.u2);
    this.handles[1].position.set(...m.u2);
    this.landedArrow.fromOrigin(m.landed);
    this.crossArrow.fromOrigin(m.cross);
    const hasAxis = Math.hypot(...m.qAxis) > 0;
    this.qAxisLine.visible = hasAxis;
    if (hasAxis) this.qAxisLine.quaternion.copy(this.q3.setFromUnitVectors(UP, this.dir.set(...m.qAxis)));
    // Path of v1 under q: rotate about q's axis by t·angle (angle = 2·atan2(|v|, w)).
    const angle = 2 * Math.atan2(Math.hypot(m.q.x, m.q.y, m.q.z), m.q.w);
    this.arc.visible = hasAxis && m.case !== 'zero';
    if (!this.arc.visible) return;
    const a = pointsOf(this.arc);
    for (let i = 0; i <= ARC_POINTS; i++) {
      const p = axisAngle.rotate(m.u1, m.qAxis, (angle * i) / ARC_POINTS);
      for (let j = 0; j < 3; j++) a[i * 3 + j] = p[j] * 1.002;
    }
    changed(this.arc);
  }

  /** Places the labels for model `m`, seen by `camera` in a w × h viewport. */
  placeLabels(m: TwoVectorsModel, camera: Camera, w: number, h: number): void {
    const labels = this.labels.frame(camera, w, h);
    const at = (key: string, v: readonly number[], k: number, dy = 0) => labels.at(key, v[0] * k, v[1] * k + dy, v[2] * k);
    at('v1', m.u1, 1.18);
    at('v2', m.u2, 1.18);
    at('land', m.landed, 0.6, -0.08);
    at('r', m.cross, 1, 0.12);
    at('axis', m.qAxis, 1.45);
    labels.show('r', m.crossLength > 0.08);
    labels.show('axis', Math.hypot(...m.qAxis) > 0 && m.crossLength <= 0.08);
    // A zero input has no direction: no label at the origin for it, nor for where it "lands".
    const none = (u: readonly number[]) => u.every((c) => c === 0);
    labels.show('v1', !none(m.u1));
    labels.show('v2', !none(m.u2));
    labels.show('land', m.chosen.error > 1e-3 && m.case !== 'zero');
  }
}
