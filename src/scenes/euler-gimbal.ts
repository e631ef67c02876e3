// Scene `euler-gimbal`: three nested gimbal rings around a small airplane. Each ring is drawn in
// the plane it turns in (⟂ its axis), coloured by that axis (x red, y green, z blue), with its axis
// rod and a bead that shows its own turn. Order (12) and kind (Euler = moving axes, Fixed) are
// selectable; one slider per angle. Near the middle angle's singularity the outer and inner rings
// fall into one plane: the lock indicator lights both rings and the shared world axis, and the
// first and third sliders turn the object about that one axis. Demos: 'lock' (a lock pose),
// 'equivalence' (ZYX Euler (90, 90, 90) and (0, 90, 0) are one orientation: ghost + solid and
// the matrix equality), 'ghost' (x-y-z Euler == z-y-x Fixed: a ghost copy driven by the
// converted angles). "단계별 재생" plays the turns one at a time (the ghost by its own sequence).
import {
  BoxGeometry,
  ConeGeometry,
  CylinderGeometry,
  Group,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  Object3D,
  SphereGeometry,
  TorusGeometry,
  Vector3,
  type Material,
  type WebGLRenderer,
} from 'three';
import type { SceneParams } from './catalog';
import type { SceneHost } from './types';
import { gimbalModel, lockPose, partialAngles, ringsOf, type GimbalDemo, type GimbalModel } from './logic/euler-gimbal';
import { createStage3D } from './kit/3d/stage';
import { ACCENT, AXIS_COLORS, PURPLE } from './kit/constants';
import { addReset, createGui, refreshGui } from './kit/gui';
import { LabelLayer } from './kit/labels';
import { renderTex, texBlock } from './kit/tex';
import { fmt, texMatrix } from './kit/format';
import { euler, toRadians, type EulerKind, type EulerOrder, type Mat3, type Vec3 } from '../math';

const rad = (v: Vec3): Vec3 => [toRadians(v[0]), toRadians(v[1]), toRadians(v[2])];

const CENTER: Vec3 = [0, 2.5, 0];
const RADII = [2.25, 1.9, 1.55] as const;
const TUBE = 0.05;
const STEP_SECONDS = 1.1;
const AXIS_NAMES = ['x', 'y', 'z'];
const DEMO_LABELS: Record<string, GimbalDemo> = {
  없음: 'none',
  'gimbal lock 자세': 'lock',
  '90,90,90 = 0,90,0': 'equivalence',
  'ghost (반대 종류)': 'ghost',
};
const KIND_LABELS: Record<string, EulerKind> = { 'Euler (moving)': 'euler', 'Fixed (고정 축)': 'fixed' };

/** Rotation of a ring's "aligned" group that takes local z (the torus normal) onto axis 0/1/2. */
const ALIGN: readonly [number, number, number][] = [
  [0, Math.PI / 2, 0], // z → x
  [-Math.PI / 2, 0, 0], // z → y
  [0, 0, 0], // z → z
];

/** Sets a three.js Matrix4 to translate(CENTER)·R·scale(s) from a row-major Mat3. */
function placeMatrix(target: Matrix4, R: Mat3, s = 1): void {
  target.set(
    R[0] * s,
    R[1] * s,
    R[2] * s,
    CENTER[0],
    R[3] * s,
    R[4] * s,
    R[5] * s,
    CENTER[1],
    R[6] * s,
    R[7] * s,
    R[8] * s,
    CENTER[2],
    0,
    0,
    0,
    1,
  );
}

/** Axis label of slider i: moving axes get primes (x, y′, z″), fixed axes are capitals. */
function sliderName(order: EulerOrder, kind: EulerKind, i: number): string {
  const a = order[i];
  return kind === 'euler' ? `a${i}: ${a.toLowerCase()}${['', '′', '″'][i]} 축 (°)` : `a${i}: 고정 ${a} 축 (°)`;
}

/** "R_x(30°) R_y(45°) R_z(60°)" in the product order of the kind. */
function productText(order: EulerOrder, kind: EulerKind, a: Vec3): string {
  const f = (i: number) => `R${order[i].toLowerCase()}(${fmt(a[i], 0)}°)`;
  return kind === 'euler' ? `${f(0)} ${f(1)} ${f(2)}` : `${f(2)} ${f(1)} ${f(0)}`;
}

export function mount(host: SceneHost, params: SceneParams) {
  const initialDemo = params.demo as GimbalDemo;
  const start: Vec3 = [params.a0 as number, params.a1 as number, params.a2 as number];
  const initial = {
    order: params.order as EulerOrder,
    kind: params.kind as EulerKind,
    a0: start[0],
    a1: start[1],
    a2: start[2],
    demo: initialDemo,
  };
  if (initialDemo === 'lock') [initial.a0, initial.a1, initial.a2] = lockPose(initial.order, start);
  const state = { ...initial };
  const angles = (): Vec3 => [state.a0, state.a1, state.a2];

  const stage = createStage3D(host, { eye: [4.3, 4.6, 6.1], target: [0, 2.35, 0], grid: 8, axes: 1.3, minDistance: 4, maxDistance: 30 });
  const root = stage.root;

  // Rings, outer → inner. Each: group (world frame of the ring) → aligned (local z = its axis) → torus, rod, bead.
  const ringMats: MeshLambertMaterial[] = [];
  const geos: { dispose(): void }[] = [];
  const ringGroups: Group[] = [];
  const aligned: Group[] = [];
  const anchors: Object3D[] = [];
  const halos: Mesh[] = [];
  const haloMat = new MeshBasicMaterial({ color: ACCENT, transparent: true, opacity: 0.9 });
  const rodGeo = new CylinderGeometry(0.022, 0.022, 1, 8);
  const beadGeo = new SphereGeometry(0.09, 12, 8);
  geos.push(rodGeo, beadGeo);
  for (let k = 0; k < 3; k++) {
    const mat = new MeshLambertMaterial({ color: AXIS_COLORS[k] });
    ringMats.push(mat);
    const torusGeo = new TorusGeometry(RADII[k], TUBE, 8, 72);
    geos.push(torusGeo);
    const g = new Group();
    g.matrixAutoUpdate = false;
    const al = new Group();
    const torus = new Mesh(torusGeo, mat);
    const rod = new Mesh(rodGeo, mat);
    rod.rotation.x = Math.PI / 2; // cylinder's y → local z (the axis)
    rod.scale.y = 2 * RADII[k] + 0.5;
    // Beads (and labels) at different places on the three rings, so they rarely overlap.
    const phi = (k * 2 * Math.PI) / 3 + 0.5;
    const bead = new Mesh(beadGeo, mat);
    bead.position.set(RADII[k] * Math.cos(phi), RADII[k] * Math.sin(phi), 0);
    const anchor = new Object3D();
    anchor.position.set((RADII[k] + 0.34) * Math.cos(phi), (RADII[k] + 0.34) * Math.sin(phi), 0);
    anchors.push(anchor);
    al.add(torus, rod, bead, anchor);
    if (k !== 1) {
      // An orange outline just outside the outer and inner rings at (near) lock.
      const haloGeo = new TorusGeometry(RADII[k] + 0.14, 0.028, 6, 72);
      geos.push(haloGeo);
      const halo = new Mesh(haloGeo, haloMat);
      halo.visible = false;
      halo.renderOrder = 1;
      halos.push(halo);
      al.add(halo);
    }
    g.add(al);
    root.add(g);
    ringGroups.push(g);
    aligned.push(al);
  }

  // The airplane (nose +x, up +y, wings along z), and its ghost.
  const bodyMat = new MeshLambertMaterial({ color: '#6e7781' });
  const wingMat = new MeshLambertMaterial({ color: '#9aa4b1' });
  const accentMat = new MeshLambertMaterial({ color: ACCENT });
  const ghostMat = new MeshLambertMaterial({ color: PURPLE, transparent: true, opacity: 0.35, depthWrite: false });
  const parts: [BoxGeometry | ConeGeometry, 'body' | 'wing' | 'accent', [number, number, number]][] = [];
  const noseGeo = new ConeGeometry(0.17, 0.42, 14);
  noseGeo.rotateZ(-Math.PI / 2);
  parts.push([new BoxGeometry(1.9, 0.3, 0.3), 'body', [0, 0, 0]]);
  parts.push([noseGeo, 'accent', [1.16, 0, 0]]);
  parts.push([new BoxGeometry(0.55, 0.05, 2.3), 'wing', [0.1, 0, 0]]);
  parts.push([new BoxGeometry(0.32, 0.04, 0.85), 'wing', [-0.82, 0.02, 0]]);
  parts.push([new BoxGeometry(0.36, 0.5, 0.05), 'accent', [-0.84, 0.38, 0]]);
  for (const [geo] of parts) geos.push(geo);
  const makePlane = (ghost: boolean): Group => {
    const g = new Group();
    for (const [geo, kind, pos] of parts) {
      const mesh = new Mesh(geo, ghost ? ghostMat : kind === 'body' ? bodyMat : kind === 'wing' ? wingMat : accentMat);
      mesh.position.set(...pos);
      g.add(mesh);
    }
    g.matrixAutoUpdate = false;
    return g;
  };
  const plane = makePlane(false);
  const ghost = makePlane(true);
  const ghostAnchor = new Object3D();
  ghostAnchor.position.set(-0.9, 1.05, 0); // above the ghost's tail fin
  ghost.add(ghostAnchor);
  const tmp = new Vector3();
  ghost.renderOrder = 2;
  root.add(plane, ghost);

  // The shared world axis at lock.
  const lockMat = new MeshLambertMaterial({ color: ACCENT, emissive: ACCENT, emissiveIntensity: 0.4 });
  const lockAxis = new Mesh(rodGeo, lockMat);
  lockAxis.matrixAutoUpdate = false;
  root.add(lockAxis);

  const labels = new LabelLayer(host.viewport);
  const status = document.createElement('p');
  status.className = 'readout-caption';
  status.setAttribute('role', 'status');
  const texR = texBlock(host.readout, ' ');
  const captionR = texR.previousElementSibling as HTMLElement;
  host.readout.append(status);
  const texG = texBlock(host.readout, ' ');
  const captionG = texG.previousElementSibling as HTMLElement;
  const ghostBlock = texG.parentElement as HTMLElement;
  texR.style.fontSize = '0.9em';
  texG.style.fontSize = '0.9em';

  let model: GimbalModel = gimbalModel({ order: state.order, kind: state.kind, angles: angles(), demo: state.demo });
  /** What is drawn: the sliders' angles, or a step of the step-through. */
  let drawn: Vec3 = angles();
  let ghostDrawn: Vec3 | null = null;
  let stopPlay: (() => void) | null = null;
  const scratch = new Matrix4();
  const rodMatrix = new Matrix4();

  function setLabelTheme(): void {
    const c = host.colors();
    for (let k = 0; k < 3; k++) labels.set(`ring${k}`, '', c.foreground);
    labels.set('ghost', '', PURPLE);
    labels.set('lock', '', ACCENT);
  }
  setLabelTheme();

  /** Places rings, plane, ghost and lock axis for the drawn angles. */
  function drawGeometry(): void {
    const rings = ringsOf(state.order, state.kind, drawn);
    for (let k = 0; k < 3; k++) {
      const r = rings[k];
      ringMats[k].color.set(AXIS_COLORS[r.axis]);
      const [x, y, z] = ALIGN[r.axis];
      aligned[k].rotation.set(x, y, z);
      placeMatrix(ringGroups[k].matrix, r.frame);
      ringGroups[k].matrixWorldNeedsUpdate = true;
      const axisLetter = state.kind === 'euler' ? AXIS_NAMES[r.axis] + ['', '′', '″'][r.slider] : AXIS_NAMES[r.axis].toUpperCase();
      labels.set(`ring${k}`, `a${r.slider} (${axisLetter})`);
    }
    placeMatrix(plane.matrix, rings[2].frame);
    plane.matrixWorldNeedsUpdate = true;
    // Lock glow on the outer and inner rings, and their shared axis.
    const m = gimbalModel({ order: state.order, kind: state.kind, angles: drawn, demo: state.demo });
    const glow = m.lock !== 'free';
    for (const h of halos) h.visible = glow;
    haloMat.opacity = m.lock === 'locked' ? 0.95 : 0.45;
    lockAxis.visible = glow;
    if (glow) {
      // A long rod along the outer ring's (world) axis: the rod geometry is along y.
      const [ax, ay, az] = m.rings[0].axisWorld;
      const len = 7;
      // Columns: p ⟂ axis, axis·len, p × axis (a right-handed completion).
      const ux = Math.abs(ax) < 0.9 ? 1 : 0,
        uy = Math.abs(ax) < 0.9 ? 0 : 1;
      let px = uy * az - 0 * ay,
        py = 0 * ax - ux * az,
        pz = ux * ay - uy * ax;
      const pl = Math.hypot(px, py, pz);
      px /= pl;
      py /= pl;
      pz /= pl;
      const qx = py * az - pz * ay,
        qy = pz * ax - px * az,
        qz = px * ay - py * ax; // p × axis: det > 0
      rodMatrix.set(px, ax * len, qx, CENTER[0], py, ay * len, qy, CENTER[1], pz, az * len, qz, CENTER[2], 0, 0, 0, 1);
      lockAxis.matrix.copy(rodMatrix);
      lockAxis.matrixWorldNeedsUpdate = true;
      labels.set('lock', m.lock === 'locked' ? `gimbal lock: a${m.rings[0].slider}, a${m.rings[2].slider} → 같은 축` : 'gimbal lock 근접');
    }
    labels.show('lock', glow);
    ghost.visible = model.ghost !== null;
    if (model.ghost) {
      const g = model.ghost;
      const ga = ghostDrawn ?? g.angles;
      placeMatrix(scratch, euler.toMat3(rad(ga), g.order, g.kind), 1.08);
      ghost.matrix.copy(scratch);
      ghost.matrixWorldNeedsUpdate = true;
      labels.set('ghost', `ghost: ${g.order} ${g.kind === 'euler' ? 'Euler' : 'Fixed'} (${ga.map((x) => fmt(x, 0)).join(', ')})`);
    }
    labels.show('ghost', model.ghost !== null);
    host.requestRender();
  }

  /** Readout for the drawn angles `a` (and the ghost's drawn angles `ga` during the step-through). */
  function readout(a: Vec3, ga: Vec3 | null = null): void {
    const m = gimbalModel({ order: state.order, kind: state.kind, angles: a, demo: state.demo });
    captionR.textContent = `${state.order} ${state.kind === 'euler' ? 'Euler (moving axes)' : 'Fixed (고정 축)'}: R = ${productText(state.order, state.kind, a)}`;
    renderTex(texR, `R = ${texMatrix(m.R, 3, 3)}`);
    status.textContent = m.lockNote;
    status.style.color = m.lock === 'free' ? '' : ACCENT;
    status.style.fontWeight = m.lock === 'locked' ? '700' : '';
    const g = model.ghost;
    ghostBlock.hidden = !g;
    if (!g) return;
    const kindName = (k: EulerKind) => (k === 'euler' ? 'Euler' : 'Fixed');
    const gAngles = ga ?? g.angles;
    // Compare what is drawn now (both sides partial during the step-through).
    const Rg = euler.toMat3(rad(gAngles), g.order, g.kind);
    let diff = 0;
    for (let i = 0; i < 9; i++) diff = Math.max(diff, Math.abs(m.R[i] - Rg[i]));
    const same = diff <= 1e-9;
    const playing = ga !== null;
    if (state.demo === 'equivalence' && !playing) {
      captionG.textContent = same
        ? `${state.order} ${kindName(state.kind)}: 두 각도가 같은 orientation (최대 차이 ${fmt(diff, 3)}) ✓`
        : `${state.order} ${kindName(state.kind)}: 다른 orientation (최대 차이 ${fmt(diff, 3)}). 성립하는 것은 ZYX Euler = XYZ Fixed (R = Rz Ry Rx)`;
    } else {
      const verdict = same ? '같은 행렬 ✓' : `아직 다름 (최대 차이 ${fmt(diff, 3)})`;
      captionG.textContent = `ghost = ${g.order} ${kindName(g.kind)} (${g.angles.map((x) => fmt(x, 0)).join(', ')})${playing ? ', 단계별 재생 중' : ''}: ${verdict}`;
    }
    const side = (o: EulerOrder, k: EulerKind, v: Vec3) =>
      `R^{${o}}_{\\text{${kindName(k)}}}(${v.map((x) => fmt(x, 0) + '^\\circ').join(',')})`;
    renderTex(texG, `${side(state.order, state.kind, a)} ${same ? '=' : '\\neq'} ${side(g.order, g.kind, gAngles)}`);
  }

  function update(save = true): void {
    stopPlay?.();
    stopPlay = null;
    model = gimbalModel({ order: state.order, kind: state.kind, angles: angles(), demo: state.demo });
    drawn = angles();
    ghostDrawn = null;
    for (let i = 0; i < 3; i++) sliders[i].name(sliderName(state.order, state.kind, i));
    drawGeometry();
    readout(drawn);
    if (save) host.saveState({ order: state.order, kind: state.kind, a0: state.a0, a1: state.a1, a2: state.a2, demo: state.demo });
  }

  /** The step-through: turn 0, then 1, then 2 (and the ghost by its own order and kind). */
  function play(): void {
    update(false);
    if (host.reducedMotion) return;
    const target = angles();
    const gTarget = model.ghost?.angles ?? null;
    let t = 0;
    let sinceReadout = 0;
    const step = () => {
      drawn = partialAngles(target, t);
      ghostDrawn = gTarget ? partialAngles(gTarget, t) : null;
      drawGeometry();
      // The numbers follow at ~12 Hz: re-laying out KaTeX every frame costs frames on software GL.
      if (sinceReadout === 0 || sinceReadout > 0.08) {
        readout(drawn, ghostDrawn);
        sinceReadout = 0;
      }
    };
    step();
    stopPlay = host.animate((dt) => {
      t = Math.min(3, t + dt / STEP_SECONDS);
      sinceReadout += dt;
      step();
      if (t >= 3) {
        stopPlay = null;
        ghostDrawn = null;
        readout(drawn);
      }
      return t < 3;
    });
  }

  const gui = createGui(host);
  const refresh = () => refreshGui(gui);
  gui
    .add(state, 'order', euler.ORDERS as EulerOrder[])
    .name('순서 (order)')
    .onChange(() => {
      // In the lock demo, keep the pose locked: 90° for Tait-Bryan, 0° for proper orders.
      if (state.demo === 'lock') [state.a0, state.a1, state.a2] = lockPose(state.order, angles());
      refresh();
      update();
    });
  gui
    .add(state, 'kind', KIND_LABELS)
    .name('종류')
    .onChange(() => update());
  const sliders = (['a0', 'a1', 'a2'] as const).map((key, i) =>
    gui
      .add(state, key, -180, 180, 1)
      .name(sliderName(state.order, state.kind, i))
      .onChange(() => update()),
  );
  gui
    .add(state, 'demo', DEMO_LABELS)
    .name('보기')
    .onChange((d: GimbalDemo) => {
      if (d === 'lock') [state.a0, state.a1, state.a2] = lockPose(state.order, angles());
      refresh();
      if (d === 'ghost' || d === 'equivalence') play();
      else update();
      host.saveState({ order: state.order, kind: state.kind, a0: state.a0, a1: state.a1, a2: state.a2, demo: state.demo });
    });
  gui.add({ play }, 'play').name('단계별 재생 (a0 → a1 → a2)');
  gui
    .add(
      {
        equal: () => {
          Object.assign(state, { order: 'ZYX', kind: 'euler', a0: 90, a1: 90, a2: 90, demo: 'equivalence' });
          refresh();
          play();
          host.saveState({ order: state.order, kind: state.kind, a0: 90, a1: 90, a2: 90, demo: 'equivalence' });
        },
      },
      'equal',
    )
    .name('ZYX (90, 90, 90) = (0, 90, 0) 보기');
  addReset(gui, () => {
    Object.assign(state, initial);
    stage.orbit.reset();
    update();
  });
  update(false);

  return {
    render(renderer: WebGLRenderer, width: number, height: number) {
      const more = stage.render(renderer, width, height);
      const cam = stage.camera;
      // Ring labels sit just outside each ring's bead (world matrices are fresh after render).
      for (let k = 0; k < 3; k++) {
        anchors[k].getWorldPosition(tmp);
        labels.place(`ring${k}`, tmp.x, tmp.y, tmp.z, cam, width, height);
      }
      if (lockAxis.visible) {
        const e = lockAxis.matrix.elements;
        labels.place('lock', e[12] + e[4] * 0.5, e[13] + e[5] * 0.5 + 0.2, e[14] + e[6] * 0.5, cam, width, height);
      }
      if (ghost.visible) {
        ghostAnchor.getWorldPosition(tmp);
        labels.place('ghost', tmp.x, tmp.y, tmp.z, cam, width, height);
      }
      return more;
    },
    onThemeChange() {
      stage.applyTheme();
      setLabelTheme();
      update(false);
    },
    dispose() {
      stopPlay?.();
      gui.destroy();
      labels.dispose();
      for (const g of geos) g.dispose();
      const mats: Material[] = [...ringMats, bodyMat, wingMat, accentMat, ghostMat, lockMat, haloMat];
      for (const m of mats) m.dispose();
      stage.dispose();
    },
  };
}
