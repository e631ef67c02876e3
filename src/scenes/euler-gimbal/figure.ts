// What every view of `euler-gimbal` draws: three nested gimbal rings around a small airplane, each
// ring in the plane it turns in (⟂ its axis), coloured by that axis, with its axis rod and a bead
// that shows its own turn; an orange halo on the outer and inner rings and a rod along their shared
// axis near gimbal lock; and the demos' ghost airplane. Everything lives under the stage's root.
import {
  BoxGeometry,
  ConeGeometry,
  CylinderGeometry,
  EdgesGeometry,
  Group,
  LineBasicMaterial,
  LineSegments,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  Object3D,
  SphereGeometry,
  TorusGeometry,
  Vector3,
  type BufferGeometry,
  type Camera,
} from 'three';
import type { SceneKit } from '../kit/scene';
import type { Stage3D } from '../kit/3d/stage';
import { ACCENT, AXIS_COLORS, PURPLE } from '../kit/constants';
import { LabelLayer } from '../kit/labels';
import { euler, toRadians, type Mat3, type Vec3 } from '../../math';
import { gimbalModel, ringsOf, type GimbalModel } from './logic';
import { anglesText, kindName, lockLabel, ringLabel, ringLetter } from './text';
import { tr } from '../../i18n/text';

export const CENTER: Vec3 = [0, 2.5, 0];
const RADII = [2.25, 1.9, 1.55] as const;
/** Chords per ring in the lines labels keep off. */
const RING_CHORDS = 24;
const TUBE = 0.05;
const rad = (v: Vec3): Vec3 => [toRadians(v[0]), toRadians(v[1]), toRadians(v[2])];

/** Rotation of a ring's "aligned" group that takes local z (the torus normal) onto axis 0/1/2. */
const ALIGN: readonly [number, number, number][] = [
  [0, Math.PI / 2, 0], // z → x
  [-Math.PI / 2, 0, 0], // z → y
  [0, 0, 0], // z → z
];

/** Sets a three.js Matrix4 to translate(CENTER)·R·scale(s) from a row-major Mat3. */
function placeMatrix(target: Matrix4, R: Mat3, s = 1): void {
  const [a, b, c, d, e, f, g, h, i] = R;
  target.set(a * s, b * s, c * s, CENTER[0], d * s, e * s, f * s, CENTER[1], g * s, h * s, i * s, CENTER[2], 0, 0, 0, 1);
}

/** A rod along unit `axis` through CENTER, `len` long (the rod geometry runs along y): columns p ⟂ axis, axis·len, p × axis. */
function rodAlong(target: Matrix4, [ax, ay, az]: Vec3, len: number): void {
  const ux = Math.abs(ax) < 0.9 ? 1 : 0;
  const uy = 1 - ux;
  let px = uy * az,
    py = -ux * az,
    pz = ux * ay - uy * ax;
  const pl = Math.hypot(px, py, pz);
  px /= pl;
  py /= pl;
  pz /= pl;
  const qx = py * az - pz * ay,
    qy = pz * ax - px * az,
    qz = px * ay - py * ax; // p × axis: det > 0
  target.set(px, ax * len, qx, CENTER[0], py, ay * len, qy, CENTER[1], pz, az * len, qz, CENTER[2], 0, 0, 0, 1);
}

/** One ring k (outer → inner): group (its world frame) → aligned (local z = its axis) → torus, rod, bead, label anchor, halo. */
interface RingParts {
  readonly group: Group;
  readonly aligned: Group;
  readonly material: MeshLambertMaterial;
  readonly anchor: Object3D;
}

function makeRing(k: number, rodGeo: BufferGeometry, beadGeo: BufferGeometry, haloMat: MeshBasicMaterial, halos: Mesh[]): RingParts {
  const material = new MeshLambertMaterial({ color: AXIS_COLORS[k] });
  const group = new Group();
  group.matrixAutoUpdate = false;
  const aligned = new Group();
  const rod = new Mesh(rodGeo, material);
  rod.rotation.x = Math.PI / 2; // cylinder's y → local z (the axis)
  rod.scale.y = 2 * RADII[k] + 0.5;
  // Beads (and labels) at different places on the three rings, so they rarely overlap.
  const phi = (k * 2 * Math.PI) / 3 + 0.5;
  const bead = new Mesh(beadGeo, material);
  bead.position.set(RADII[k] * Math.cos(phi), RADII[k] * Math.sin(phi), 0);
  const anchor = new Object3D();
  anchor.position.set((RADII[k] + 0.34) * Math.cos(phi), (RADII[k] + 0.34) * Math.sin(phi), 0);
  aligned.add(new Mesh(new TorusGeometry(RADII[k], TUBE, 8, 72), material), rod, bead, anchor);
  if (k !== 1) {
    // An orange outline just outside the outer and inner rings at (near) lock.
    const halo = new Mesh(new TorusGeometry(RADII[k] + 0.14, 0.028, 6, 72), haloMat);
    halo.visible = false;
    halo.renderOrder = 1;
    halos.push(halo);
    aligned.add(halo);
  }
  group.add(aligned);
  return { group, aligned, material, anchor };
}

/** The airplane (nose +x, up +y, wings along z) and its ghost, sharing one set of geometries. */
function makePlanes(): { plane: Group; ghost: Group } {
  const bodyMat = new MeshLambertMaterial({ color: '#6e7781' });
  const wingMat = new MeshLambertMaterial({ color: '#9aa4b1' });
  const accentMat = new MeshLambertMaterial({ color: ACCENT });
  const ghostMat = new MeshLambertMaterial({ color: PURPLE, transparent: true, opacity: 0.35, depthWrite: false });
  const nose = new ConeGeometry(0.17, 0.42, 14);
  nose.rotateZ(-Math.PI / 2);
  const parts: [BufferGeometry, MeshLambertMaterial, Vec3][] = [
    [new BoxGeometry(1.9, 0.3, 0.3), bodyMat, [0, 0, 0]],
    [nose, accentMat, [1.16, 0, 0]],
    [new BoxGeometry(0.55, 0.05, 2.3), wingMat, [0.1, 0, 0]],
    [new BoxGeometry(0.32, 0.04, 0.85), wingMat, [-0.82, 0.02, 0]],
    [new BoxGeometry(0.36, 0.5, 0.05), accentMat, [-0.84, 0.38, 0]],
  ];
  // The ghost's faint body alone reads under 3:1: its edges are drawn in the colour itself.
  const ghostEdgeMat = new LineBasicMaterial({ color: PURPLE });
  const make = (ghost: boolean): Group => {
    const g = new Group();
    for (const [geo, mat, pos] of parts) {
      const mesh = new Mesh(geo, ghost ? ghostMat : mat);
      mesh.position.set(...pos);
      if (ghost) mesh.add(new LineSegments(new EdgesGeometry(geo), ghostEdgeMat));
      g.add(mesh);
    }
    g.matrixAutoUpdate = false;
    return g;
  };
  return { plane: make(false), ghost: make(true) };
}

export class GimbalFigure {
  /** The sliders' model (the ghost's target angles are here). */
  model: GimbalModel;
  /** What the step-through shows now (null: the sliders' angles). */
  drawn: Vec3 | null = null;
  ghostDrawn: Vec3 | null = null;
  private readonly rings: RingParts[] = [];
  private readonly halos: Mesh[] = [];
  private readonly haloMat = new MeshBasicMaterial({ color: ACCENT, transparent: true, opacity: 0.9 });
  private readonly plane: Group;
  private readonly ghost: Group;
  private readonly ghostAnchor = new Object3D();
  private readonly lockAxis: Mesh;
  private readonly labels: LabelLayer;
  private readonly tmp = new Vector3();
  private readonly prev = new Vector3();

  constructor(
    private readonly kit: SceneKit<'euler-gimbal'>,
    stage: Stage3D,
  ) {
    const rodGeo = new CylinderGeometry(0.022, 0.022, 1, 8);
    const beadGeo = new SphereGeometry(0.09, 12, 8);
    for (let k = 0; k < 3; k++) this.rings.push(makeRing(k, rodGeo, beadGeo, this.haloMat, this.halos));
    ({ plane: this.plane, ghost: this.ghost } = makePlanes());
    this.ghostAnchor.position.set(-0.9, 1.05, 0); // above the ghost's tail fin
    this.ghost.add(this.ghostAnchor);
    this.ghost.renderOrder = 2;
    // The shared world axis at lock.
    this.lockAxis = new Mesh(rodGeo, new MeshLambertMaterial({ color: ACCENT, emissive: ACCENT, emissiveIntensity: 0.4 }));
    this.lockAxis.matrixAutoUpdate = false;
    stage.root.add(...this.rings.map((r) => r.group), this.plane, this.ghost, this.lockAxis);
    this.labels = kit.own(new LabelLayer(kit.host.viewport));
    this.theme();
    this.model = this.modelOf(this.sliderAngles());
  }

  /** The sliders' angles (a0, a1, a2). */
  sliderAngles(): Vec3 {
    const s = this.kit.state;
    return [s.a0, s.a1, s.a2];
  }

  /** What is shown now: a step of the step-through, else the sliders' angles. */
  angles(): Vec3 {
    return this.drawn ?? this.sliderAngles();
  }

  modelOf(angles: Vec3): GimbalModel {
    const s = this.kit.state;
    return gimbalModel({ order: s.order, kind: s.kind, angles, demo: s.demo });
  }

  /** Places rings, plane, lock glow and ghost for the drawn angles. */
  draw(): void {
    const s = this.kit.state;
    const drawn = this.angles();
    const rings = ringsOf(s.order, s.kind, drawn);
    rings.forEach((r, k) => {
      const ring = this.rings[k];
      ring.material.color.set(AXIS_COLORS[r.axis]);
      ring.aligned.rotation.set(...ALIGN[r.axis]);
      placeMatrix(ring.group.matrix, r.frame);
      ring.group.matrixWorldNeedsUpdate = true;
      this.labels.set(`ring${k}`, ringLabel(r.slider, ringLetter(s.kind, r.axis, r.slider)));
    });
    placeMatrix(this.plane.matrix, rings[2].frame);
    this.plane.matrixWorldNeedsUpdate = true;
    this.drawLock(this.modelOf(drawn));
    this.drawGhost();
  }

  /** Lock glow on the outer and inner rings, and a long rod along their shared (world) axis. */
  private drawLock(m: GimbalModel): void {
    const glow = m.lock !== 'free';
    for (const h of this.halos) h.visible = glow;
    this.haloMat.opacity = m.lock === 'locked' ? 0.95 : 0.45;
    this.lockAxis.visible = glow;
    if (glow) {
      rodAlong(this.lockAxis.matrix, m.rings[0].axisWorld, 7);
      this.lockAxis.matrixWorldNeedsUpdate = true;
      this.labels.set(
        'lock',
        m.lock === 'locked' ? lockLabel(m.rings[0].slider, m.rings[2].slider) : tr('gimbal lock 근접', 'near gimbal lock'),
      );
    }
    this.labels.show('lock', glow);
  }

  private drawGhost(): void {
    const g = this.model.ghost;
    this.ghost.visible = g !== null;
    this.labels.show('ghost', g !== null);
    if (!g) return;
    const ga = this.ghostDrawn ?? g.angles;
    placeMatrix(this.ghost.matrix, euler.toMat3(rad(ga), g.order, g.kind), 1.08);
    this.ghost.matrixWorldNeedsUpdate = true;
    this.labels.set('ghost', `ghost: ${g.order} ${kindName(g.kind)} ${anglesText(ga)}`);
  }

  /** Labels at their anchors (world matrices are fresh after the stage rendered). */
  placeLabels(cam: Camera, w: number, h: number): void {
    const { tmp, labels } = this;
    this.rings.forEach((r, k) => {
      r.anchor.getWorldPosition(tmp);
      labels.place(`ring${k}`, tmp.x, tmp.y, tmp.z, cam, w, h);
    });
    if (this.lockAxis.visible) {
      const e = this.lockAxis.matrix.elements;
      labels.place('lock', e[12] + e[4] * 0.5, e[13] + e[5] * 0.5 + 0.2, e[14] + e[6] * 0.5, cam, w, h);
    }
    if (this.ghost.visible) {
      this.ghostAnchor.getWorldPosition(tmp);
      labels.place('ghost', tmp.x, tmp.y, tmp.z, cam, w, h);
    }
    this.ringLines();
  }

  /** The rings' circles (RING_CHORDS chords each) as lines the labels keep off. */
  private ringLines(): void {
    const { tmp, prev, labels } = this;
    this.rings.forEach((r, k) => {
      const m = r.aligned.matrixWorld;
      for (let i = 0; i <= RING_CHORDS; i++) {
        const a = (i / RING_CHORDS) * 2 * Math.PI;
        tmp.set(RADII[k] * Math.cos(a), RADII[k] * Math.sin(a), 0).applyMatrix4(m);
        if (i > 0) labels.segmentAt(prev.x, prev.y, prev.z, tmp.x, tmp.y, tmp.z);
        prev.copy(tmp);
      }
    });
  }

  /** Label colours from the theme (their texts are set again by the next draw()). */
  theme(): void {
    const c = this.kit.host.colors();
    for (let k = 0; k < 3; k++) this.labels.set(`ring${k}`, '', c.foreground);
    this.labels.set('ghost', '', PURPLE);
    this.labels.set('lock', '', ACCENT);
  }
}
