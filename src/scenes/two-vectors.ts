// Scene `two-vectors`: the quaternion that turns v1 onto v2 (slides "Example) Creating Rotation
// Quaternion" and "Special cases"). Both tips are dragged on the unit sphere; the readout shows the
// chosen formula with live numbers (basic: r̂ and θ = acos(v1·v2); stable: q = (s/2, r/s);
// robust: quat.fromUnitVectors) and how far q v1 q⁻¹ lands from v2 for all three. Presets show the
// nearly parallel and the (nearly) antiparallel cases, where the formulas differ.
import {
  BufferAttribute,
  BufferGeometry,
  CylinderGeometry,
  Line,
  LineBasicMaterial,
  LineLoop,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  Quaternion,
  SphereGeometry,
  Vector3,
  type WebGLRenderer,
} from 'three';
import type { SceneParams } from './catalog';
import type { SceneHost } from './types';
import { twoVectorsModel, type TwoVectorsFormula, type TwoVectorsModel } from './logic/two-vectors';
import { fromAzEl, toAzEl } from './logic/axis-angle';
import { createStage3D } from './kit/3d/stage';
import { Arrow } from './kit/arrow';
import { ACCENT, PURPLE } from './kit/constants';
import { addReset, createGui, refreshGui } from './kit/gui';
import { LabelLayer } from './kit/labels';
import { renderTex, texBlock } from './kit/tex';
import { fmt, fmtShort } from './kit/format';
import { createDrag, throttleTrailing } from './kit/3d/drag';
import { axisAngle, type Vec3 } from '../math';

const GOLD = '#bf8700';
const ARC_POINTS = 64;
const UP = new Vector3(0, 1, 0);

const short = (x: number, d = 3): string => fmtShort(x, d);
/** For KaTeX: a tuple whose tiny non-zero entries show in scientific notation instead of as 0. */
const tuple = (v: readonly number[], d = 3) =>
  `(${v.map((x) => (x !== 0 && Math.abs(x) < 0.5 * 10 ** -d ? sci(x, true) : short(x, d))).join(',\\ ')})`;
const SUP: Record<string, string> = {
  '-': '⁻',
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
};
/** Tiny errors in scientific notation (2.2×10⁻¹⁶), exact zeros as 0; `tex` for KaTeX. */
function sci(x: number, tex = false): string {
  if (x === 0 || !Number.isFinite(x)) return fmt(x, 0);
  if (Math.abs(x) >= 1e-3) return fmt(x, 3);
  const [m, e] = x.toExponential(1).split('e');
  const exp = String(Number(e));
  return tex ? `${m} \\times 10^{${exp}}` : `${m}×10${[...exp].map((c) => SUP[c] ?? c).join('')}`;
}
/** v1·v2 with enough digits to see how close to ±1 it is. */
const dotText = (d: number): string => (1 - Math.abs(d) < 1e-3 ? d.toFixed(12).replace(/\.?0+$/, '') : fmt(d, 4));

const FORMULA_LABELS: Record<string, TwoVectorsFormula> = {
  'basic (acos)': 'basic',
  'stable (s/2, r/s)': 'stable',
  'robust (fromUnitVectors)': 'robust',
};

const PRESETS: Record<string, { v1: Vec3; v2: Vec3 }> = {
  near: { v1: [1, 0, 0], v2: [1, 0.0001, 0] },
  opposite: { v1: [1, 0, 0], v2: [-1, 0, 0] },
  nearOpposite: { v1: [1, 0, 0], v2: [-1, 0.0001, 0] },
};

export function mount(host: SceneHost, params: SceneParams) {
  const initial = { v1: params.v1 as Vec3, v2: params.v2 as Vec3, formula: params.formula as TwoVectorsFormula };
  let v1: Vec3 = initial.v1;
  let v2: Vec3 = initial.v2;
  const d1 = toAzEl(v1),
    d2 = toAzEl(v2);
  const ui = { az1: d1.azimuth, el1: d1.elevation, az2: d2.azimuth, el2: d2.elevation, formula: initial.formula };

  const stage = createStage3D(host, { eye: [2.2, 1.9, 3.1], target: [0, 0.15, 0], grid: 4, axes: 0, minDistance: 1.8, maxDistance: 12 });
  const root = stage.root;

  // The unit sphere (faint) and its equator.
  const sphereGeo = new SphereGeometry(1, 32, 20);
  const sphereMat = new MeshLambertMaterial({ color: '#9aa4b1', transparent: true, opacity: 0.16, depthWrite: false });
  const sphere = new Mesh(sphereGeo, sphereMat);
  sphere.renderOrder = -1;
  const ringPos = new BufferAttribute(new Float32Array(ARC_POINTS * 3), 3);
  for (let i = 0; i < ARC_POINTS; i++) {
    const t = (2 * Math.PI * i) / ARC_POINTS;
    ringPos.setXYZ(i, Math.cos(t), 0, Math.sin(t));
  }
  const equatorGeo = new BufferGeometry().setAttribute('position', ringPos);
  const equatorMat = new LineBasicMaterial({ color: '#8c959f', transparent: true, opacity: 0.6 });
  const equator = new LineLoop(equatorGeo, equatorMat);

  const v1Arrow = new Arrow(ACCENT, 0.025, 0.12);
  const v2Arrow = new Arrow(PURPLE, 0.025, 0.12);
  const landedArrow = new Arrow('#24292f', 0.011, 0.08);
  const crossArrow = new Arrow(GOLD, 0.02, 0.1);
  const handleGeo = new SphereGeometry(0.07, 16, 12);
  const h1Mat = new MeshLambertMaterial({ color: ACCENT });
  const h2Mat = new MeshLambertMaterial({ color: PURPLE });
  const h1 = new Mesh(handleGeo, h1Mat);
  const h2 = new Mesh(handleGeo, h2Mat);
  // The axis the chosen q turns about, through the origin.
  const axisGeo = new CylinderGeometry(0.008, 0.008, 3, 6);
  const axisMat = new MeshBasicMaterial({ color: GOLD, transparent: true, opacity: 0.7 });
  const qAxisLine = new Mesh(axisGeo, axisMat);
  // The path q takes v1 along (v1 turned about q's axis from 0 to q's angle).
  const arcPos = new BufferAttribute(new Float32Array((ARC_POINTS + 1) * 3), 3);
  const arcGeo = new BufferGeometry().setAttribute('position', arcPos);
  const arcMat = new LineBasicMaterial({ color: '#24292f' });
  const arc = new Line(arcGeo, arcMat);
  arc.frustumCulled = false;
  root.add(sphere, equator, qAxisLine, arc, v1Arrow, v2Arrow, landedArrow, crossArrow, h1, h2);

  const labels = new LabelLayer(host.viewport);
  const setTheme = () => {
    const c = host.colors();
    labels.set('v1', 'v₁', ACCENT);
    labels.set('v2', 'v₂', PURPLE);
    labels.set('r', 'r = v₁ × v₂', GOLD);
    labels.set('land', 'q v₁ q⁻¹', c.foreground);
    labels.set('axis', 'q 의 회전축', GOLD);
    landedArrow.material.color.set(c.foreground);
    arcMat.color.set(c.foreground);
  };
  setTheme();

  const texQ = texBlock(host.readout, ' ');
  const captionQ = texQ.previousElementSibling as HTMLElement;
  const texQ2 = texBlock(host.readout);
  const check = document.createElement('p');
  check.className = 'readout-caption';
  const note = document.createElement('p');
  note.className = 'readout-caption';
  note.setAttribute('role', 'status');
  host.readout.append(check, note);
  for (const el of [texQ, texQ2]) el.style.fontSize = '0.9em';

  const o = new Vector3();
  const a = new Vector3();
  const q3 = new Quaternion();
  let model: TwoVectorsModel = twoVectorsModel({ v1, v2, formula: ui.formula });

  /** The readout for the current model (throttled while dragging). */
  function readout(): void {
    const m = model;
    const q = m.q;
    const qText = tuple([q.w, q.x, q.y, q.z], 4);
    if (ui.formula === 'basic') {
      captionQ.textContent = 'basic (슬라이드, r 정규화): r̂ = (v₁ × v₂)/|v₁ × v₂|, θ = arccos(v₁·v₂), q = (cos θ/2, sin θ/2·r̂)';
      renderTex(texQ, `v_1\\cdot v_2 = ${dotText(m.dot)},\\ \\hat r = ${tuple(m.rHat)},\\ \\theta = ${short(m.thetaDeg, 4)}^\\circ`);
    } else if (ui.formula === 'stable') {
      captionQ.textContent = 'stable (Special cases, 정정): s = √(2(1 + v₁·v₂)), q = (s/2, r/s), r = v₁ × v₂ (정규화 안 함)';
      renderTex(texQ, `v_1\\cdot v_2 = ${dotText(m.dot)},\\ s = ${m.s < 1e-3 ? sci(m.s, true) : short(m.s, 4)}`);
    } else {
      captionQ.textContent = 'robust: quat.fromUnitVectors (cos θ/2 = |v₁ + v₂|/2, sin θ/2 = |v₁ − v₂|/2, 반대 방향이면 직각 축)';
      renderTex(texQ, `v_1\\cdot v_2 = ${dotText(m.dot)},\\ \\text{축} = ${tuple(m.qAxis)}`);
    }
    renderTex(texQ2, `q = ${qText},\\quad |q| - 1 = ${sci(m.chosen.normError, true)}`);
    const r = m.results;
    check.textContent = `|q v₁ q⁻¹ − v₂|: basic ${sci(r.basic.error)} · stable ${sci(r.stable.error)} · robust ${sci(r.robust.error)}`;
    note.textContent = m.note;
    note.hidden = !m.note;
  }
  const readoutSoon = throttleTrailing(readout);

  function update(save = true): void {
    model = twoVectorsModel({ v1, v2, formula: ui.formula });
    const m = model;
    o.set(0, 0, 0);
    v1Arrow.set(o, a.set(...m.u1));
    h1.position.copy(a);
    v2Arrow.set(o, a.set(...m.u2));
    h2.position.copy(a);
    landedArrow.set(o, a.set(...m.landed));
    crossArrow.set(o, a.set(...m.cross));
    const hasAxis = Math.hypot(...m.qAxis) > 0;
    qAxisLine.visible = hasAxis;
    if (hasAxis) qAxisLine.quaternion.copy(q3.setFromUnitVectors(UP, a.set(...m.qAxis)));
    // Path of v1 under q: rotate about q's axis by t·angle (angle = 2·atan2(|v|, w)).
    const angle = 2 * Math.atan2(Math.hypot(m.q.x, m.q.y, m.q.z), m.q.w);
    arc.visible = hasAxis && m.case !== 'zero';
    if (arc.visible) {
      for (let i = 0; i <= ARC_POINTS; i++) {
        const p = axisAngle.rotate(m.u1, m.qAxis, (angle * i) / ARC_POINTS);
        arcPos.setXYZ(i, p[0] * 1.002, p[1] * 1.002, p[2] * 1.002);
      }
      arcPos.needsUpdate = true;
    }

    readoutSoon();
    if (save) host.saveState({ v1: round(v1), v2: round(v2), formula: ui.formula });
    host.requestRender();
  }
  const round = (v: Vec3): Vec3 => [Math.round(v[0] * 1e4) / 1e4, Math.round(v[1] * 1e4) / 1e4, Math.round(v[2] * 1e4) / 1e4];

  const gui = createGui(host);
  const refresh = () => refreshGui(gui);
  const syncSliders = () => {
    const a1 = toAzEl(v1, ui.az1),
      a2 = toAzEl(v2, ui.az2);
    // (the vectors keep full precision; only the sliders show rounded angles)
    ui.az1 = a1.azimuth;
    ui.el1 = a1.elevation;
    ui.az2 = a2.azimuth;
    ui.el2 = a2.elevation;
    refresh();
  };
  gui
    .add(ui, 'formula', FORMULA_LABELS)
    .name('공식')
    .onChange(() => update());
  gui
    .add(ui, 'az1', -180, 180, 0.5)
    .name('v₁ 방위각 (°)')
    .decimals(1)
    .onChange(() => ((v1 = fromAzEl(ui.az1, ui.el1)), update()));
  gui
    .add(ui, 'el1', -90, 90, 0.5)
    .name('v₁ 고도 (°)')
    .decimals(1)
    .onChange(() => ((v1 = fromAzEl(ui.az1, ui.el1)), update()));
  gui
    .add(ui, 'az2', -180, 180, 0.5)
    .name('v₂ 방위각 (°)')
    .decimals(1)
    .onChange(() => ((v2 = fromAzEl(ui.az2, ui.el2)), update()));
  gui
    .add(ui, 'el2', -90, 90, 0.5)
    .name('v₂ 고도 (°)')
    .decimals(1)
    .onChange(() => ((v2 = fromAzEl(ui.az2, ui.el2)), update()));
  const preset = (key: keyof typeof PRESETS) => () => {
    ({ v1, v2 } = PRESETS[key]);
    syncSliders();
    update();
  };
  gui.add({ near: preset('near') }, 'near').name('거의 평행 (0.0057°)');
  gui.add({ opposite: preset('opposite') }, 'opposite').name('반대 방향');
  gui.add({ nearOpposite: preset('nearOpposite') }, 'nearOpposite').name('거의 반대');
  addReset(gui, () => {
    v1 = initial.v1;
    v2 = initial.v2;
    ui.formula = initial.formula;
    syncSliders();
    stage.orbit.reset();
    update();
  });

  const center = new Vector3();
  const drag = createDrag(host, {
    camera: stage.camera,
    orbit: stage.orbit,
    handles: [h1, h2],
    surface: () => ({ kind: 'sphere', center, radius: 1 }),
    onDrag: (i, p) => {
      if (i === 0) v1 = [p.x, p.y, p.z];
      else v2 = [p.x, p.y, p.z];
      syncSliders();
      update();
    },
  });
  update(false);

  return {
    render(renderer: WebGLRenderer, width: number, height: number) {
      const more = stage.render(renderer, width, height);
      const cam = stage.camera;
      const m = model;
      const place = (key: string, v: readonly number[], k: number, dy = 0) =>
        labels.place(key, v[0] * k, v[1] * k + dy, v[2] * k, cam, width, height);
      place('v1', m.u1, 1.18);
      place('v2', m.u2, 1.18);
      place('land', m.landed, 0.6, -0.08);
      place('r', m.cross, 1, 0.12);
      place('axis', m.qAxis, 1.45);
      labels.show('r', m.crossLength > 0.08);
      labels.show('axis', Math.hypot(...m.qAxis) > 0 && m.crossLength <= 0.08);
      labels.show('land', m.chosen.error > 1e-3);
      return more;
    },
    onThemeChange() {
      stage.applyTheme();
      setTheme();
    },
    dispose() {
      readoutSoon.cancel();
      drag.dispose();
      gui.destroy();
      labels.dispose();
      for (const x of [v1Arrow, v2Arrow, landedArrow, crossArrow]) x.dispose();
      for (const x of [sphereGeo, equatorGeo, handleGeo, axisGeo, arcGeo]) x.dispose();
      for (const x of [sphereMat, equatorMat, h1Mat, h2Mat, axisMat, arcMat]) x.dispose();
      stage.dispose();
    },
  };
}
