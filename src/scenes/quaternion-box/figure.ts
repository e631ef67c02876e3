// What the `quaternion-box` scene draws: the cyclone Mover placed by M = [R_q | position], the
// rotation axis through the box's centre with r̂ (or −r̂ for −q) as an arrow, and p before and
// after q p q⁻¹, drawn from the box's centre.
import { CylinderGeometry, Mesh, MeshBasicMaterial, Quaternion, Vector3, type Camera, type Group } from 'three';
import { Mover } from '../kit/3d/mover';
import { Arrow } from '../kit/arrow';
import { ACCENT, GREY, PURPLE } from '../kit/constants';
import type { LabelLayer } from '../kit/labels';
import { BOX_POSITION, type QuaternionBoxModel } from './logic';

const UP = new Vector3(0, 1, 0);
const CENTER = new Vector3(...BOX_POSITION);

export class QuaternionBoxFigure {
  private readonly mover: Mover;
  private readonly axisLine = new Mesh(new CylinderGeometry(0.025, 0.025, 1, 8), new MeshBasicMaterial({ color: PURPLE }));
  private readonly rArrow = new Arrow(PURPLE, 0.045, 0.3);
  private readonly pBefore = new Arrow(GREY, 0.045, 0.3);
  private readonly pAfter = new Arrow(ACCENT, 0.06, 0.34);
  private readonly tip = new Vector3();
  private readonly dir = new Vector3();
  private readonly q3 = new Quaternion();

  constructor(
    root: Group,
    private readonly labels: LabelLayer,
  ) {
    this.mover = new Mover('#e5534b').addTo(root);
    root.add(this.axisLine, this.rArrow, this.pBefore, this.pAfter);
  }

  /** Model `m`; `negate`: the arrow shows −r̂ (−q is the rotation by 2π − θ about −r̂). */
  update(m: QuaternionBoxModel, negate: boolean): void {
    const { tip, dir } = this;
    this.mover.setMatrix(m.m);
    this.axisLine.visible = !m.zeroAxis;
    this.rArrow.visible = !m.zeroAxis;
    if (!m.zeroAxis) {
      dir.set(...m.rHat);
      this.axisLine.position.copy(CENTER);
      this.axisLine.quaternion.copy(this.q3.setFromUnitVectors(UP, dir));
      this.axisLine.scale.set(1, 9, 1);
      if (negate) dir.negate();
      this.rArrow.set(tip.copy(CENTER).addScaledVector(dir, 2.2), dir.multiplyScalar(4.2).add(CENTER));
    }
    this.pBefore.set(CENTER, tip.set(...m.p).add(CENTER));
    this.pAfter.set(CENTER, tip.set(...m.pRot).add(CENTER));
  }

  /** Places the labels for model `m`, seen by `camera` in a w × h viewport. */
  placeLabels(m: QuaternionBoxModel, negate: boolean, camera: Camera, w: number, h: number): void {
    const labels = this.labels.frame(camera, w, h);
    const [bx, by, bz] = BOX_POSITION;
    const k = negate ? -4.6 : 4.6;
    const [rx, ry, rz] = m.rHat;
    labels.show('r', !m.zeroAxis);
    labels.at('r', bx + rx * k, by + ry * k, bz + rz * k);
    labels.at('p', bx + m.p[0] * 1.12, by + m.p[1] * 1.12 + 0.2, bz + m.p[2] * 1.12);
    labels.at('pp', bx + m.pRot[0] * 1.15, by + m.pRot[1] * 1.15 + 0.3, bz + m.pRot[2] * 1.15);
  }
}
