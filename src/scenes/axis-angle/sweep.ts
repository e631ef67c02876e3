// The circle b sweeps about the axis (centre a, radius |b|, in the plane ⟂ r̂) and the sector it
// has swept so far (angle 0 → θ, a triangle fan around a's tip): a + cos φ b + sin φ (r̂ × b),
// written straight into the buffers.
import { BufferAttribute, BufferGeometry, DoubleSide, LineBasicMaterial, Mesh, MeshBasicMaterial, type Group, type Line } from 'three';
import { polyline, pointsOf, changed } from '../kit/3d/lines';
import { RAD } from '../kit/constants';
import type { AxisAngleModel } from './logic';

const CIRCLE_POINTS = 96;
const SECTOR_POINTS = 64;

/** Writes a + cos φ b + sin φ (r̂ × b) into `out` at `k`. */
function onCircle(m: AxisAngleModel, phi: number, out: Float32Array, k: number): void {
  const c = Math.cos(phi);
  const s = Math.sin(phi);
  for (let j = 0; j < 3; j++) out[k + j] = m.a[j] + c * m.b[j] + s * m.rxb[j];
}

export class Sweep {
  readonly circle: Line;
  readonly sector: Mesh;
  private readonly sectorPos = new BufferAttribute(new Float32Array((SECTOR_POINTS + 2) * 3), 3);

  constructor(color: string, fill: string, parent: Group) {
    this.circle = polyline(CIRCLE_POINTS, new LineBasicMaterial({ color }), true);
    const geometry = new BufferGeometry().setAttribute('position', this.sectorPos);
    const idx: number[] = [];
    for (let i = 1; i <= SECTOR_POINTS; i++) idx.push(0, i, i + 1);
    geometry.setIndex(idx);
    const material = new MeshBasicMaterial({ color: fill, transparent: true, opacity: 0.22, side: DoubleSide, depthWrite: false });
    this.sector = new Mesh(geometry, material);
    this.sector.frustumCulled = false;
    parent.add(this.circle, this.sector);
  }

  /** The circle of model `m` and the sector swept by `thetaDeg`; both hidden when b = 0. */
  update(m: AxisAngleModel, thetaDeg: number): void {
    const show = m.radius > 1e-9;
    this.circle.visible = show;
    this.sector.visible = show && Math.abs(thetaDeg) > 1e-9;
    if (!show) return;
    const cp = pointsOf(this.circle);
    for (let i = 0; i < CIRCLE_POINTS; i++) onCircle(m, (2 * Math.PI * i) / CIRCLE_POINTS, cp, i * 3);
    changed(this.circle);
    const sp = this.sectorPos.array as Float32Array;
    sp.set(m.a, 0);
    const th = thetaDeg * RAD;
    for (let i = 0; i <= SECTOR_POINTS; i++) onCircle(m, (th * i) / SECTOR_POINTS, sp, (i + 1) * 3);
    this.sectorPos.needsUpdate = true;
  }
}
