// Scene `axis-angle`: Rodrigues' rotation, drawn as the slides decompose it. p = a + b with a
// along the axis (stays) and b across it (turns by θ in the plane ⟂ r̂, on the circle drawn there),
// the rotated p′, and R(p, r̂, θ) = cos θ p + (1 − cos θ)(p·r̂) r̂ + sin θ (r̂ × p) with live numbers.
// The axis tip and p's tip can be dragged; sliders do the same from the keyboard.
import {
  BufferAttribute,
  BufferGeometry,
  DoubleSide,
  LineBasicMaterial,
  LineLoop,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  SphereGeometry,
  Vector3,
  type WebGLRenderer,
} from 'three';
import type { SceneParams } from './catalog';
import type { SceneHost } from './types';
import { axisAngleModel, fromAzEl, toAzEl, type AxisAngleModel } from './logic/axis-angle';
import { createStage3D } from './kit/3d/stage';
import { Arrow } from './kit/arrow';
import { ACCENT, GREY, PURPLE } from './kit/constants';
import { addReset, createGui, refreshGui } from './kit/gui';
import { LabelLayer } from './kit/labels';
import { renderTex, texBlock } from './kit/tex';
import { fmt, fmtShort } from './kit/format';
import { createDrag, throttleTrailing } from './kit/3d/drag';
import type { Vec3 } from '../math';

/** b and the circle it sweeps. */
const GOLD = '#bf8700';
const CIRCLE_POINTS = 96;
const SECTOR_POINTS = 64;
/** Distance of the axis handle from the origin (the axis is drawn from −AXIS_LEN to +AXIS_LEN). */
const HANDLE_R = 1.6;
const AXIS_LEN = 2.2;
const PLAY_SECONDS = 2.5;

const short = (x: number, d = 2): string => fmtShort(x, d);
const col = (v: Vec3, d = 2) => `\\begin{bmatrix}${v.map((x) => short(x, d)).join('\\\\')}\\end{bmatrix}`;
const sign = (x: number) => (fmt(x, 2).startsWith('-') ? '-' : '+');
const tuple = (v: Vec3, d = 2) => `(${v.map((x) => short(x, d)).join(',\\,')})`;

export function mount(host: SceneHost, params: SceneParams) {
  const axis0 = params.axis as Vec3;
  const p0 = params.p as Vec3;
  const dir0 = toAzEl(axis0);
  const initial = { theta: params.theta as number, az: dir0.azimuth, el: dir0.elevation, px: p0[0], py: p0[1], pz: p0[2] };
  const state = { ...initial };
  let axis: Vec3 = axis0;
  /** θ drawn: equals state.theta except while playing. */
  let shownTheta = state.theta;
  let stopPlay: (() => void) | null = null;

  const stage = createStage3D(host, {
    eye: [2.3, 2.1, 3.2],
    target: [0.25, 0.6, 0],
    grid: 4,
    axes: 0.7,
    minDistance: 1.5,
    maxDistance: 14,
  });
  const root = stage.root;

  const axisArrow = new Arrow(PURPLE, 0.014, 0.14);
  const handleGeo = new SphereGeometry(0.075, 16, 12);
  const axisHandleMat = new MeshLambertMaterial({ color: PURPLE });
  const axisHandle = new Mesh(handleGeo, axisHandleMat);
  const pArrow = new Arrow(GREY, 0.022, 0.12);
  const pHandleMat = new MeshLambertMaterial({ color: GREY });
  const pHandle = new Mesh(handleGeo, pHandleMat);
  const aArrow = new Arrow(PURPLE, 0.03, 0.13);
  const bArrow = new Arrow(GOLD, 0.02, 0.11);
  const rxbArrow = new Arrow(GOLD, 0.01, 0.08);
  (rxbArrow.material as MeshBasicMaterial).transparent = true;
  (rxbArrow.material as MeshBasicMaterial).opacity = 0.55;
  const bRotArrow = new Arrow(ACCENT, 0.02, 0.11);
  const pRotArrow = new Arrow(ACCENT, 0.03, 0.14);
  const pRotDot = new Mesh(new SphereGeometry(0.04, 12, 8), new MeshBasicMaterial({ color: ACCENT }));

  const circlePos = new BufferAttribute(new Float32Array(CIRCLE_POINTS * 3), 3);
  const circleGeo = new BufferGeometry().setAttribute('position', circlePos);
  const circleMat = new LineBasicMaterial({ color: GOLD });
  const circle = new LineLoop(circleGeo, circleMat);
  circle.frustumCulled = false;
  // The swept sector (angle 0 → θ), a triangle fan around a's tip.
  const sectorPos = new BufferAttribute(new Float32Array((SECTOR_POINTS + 2) * 3), 3);
  const sectorGeo = new BufferGeometry().setAttribute('position', sectorPos);
  const idx: number[] = [];
  for (let i = 1; i <= SECTOR_POINTS; i++) idx.push(0, i, i + 1);
  sectorGeo.setIndex(idx);
  const sectorMat = new MeshBasicMaterial({ color: ACCENT, transparent: true, opacity: 0.22, side: DoubleSide, depthWrite: false });
  const sector = new Mesh(sectorGeo, sectorMat);
  sector.frustumCulled = false;
  root.add(axisArrow, axisHandle, pArrow, pHandle, aArrow, bArrow, rxbArrow, bRotArrow, pRotArrow, pRotDot, circle, sector);

  const labels = new LabelLayer(host.viewport);
  const setLabels = () => {
    const muted = host.colors().muted;
    labels.set('r', 'r̂', PURPLE);
    labels.set('p', 'p', muted);
    labels.set('a', 'a', PURPLE);
    labels.set('b', 'b', GOLD);
    labels.set('rxb', 'r̂ × b', GOLD);
    labels.set('pp', 'p′', ACCENT);
    labels.set('th', 'θ', ACCENT);
  };
  setLabels();

  const texR = texBlock(host.readout, 'R(p, r̂, θ) = cos θ·p + (1 − cos θ)(p·r̂)·r̂ + sin θ·(r̂ × p)');
  const texD = texBlock(host.readout, 'a = (p·r̂)r̂ 는 그대로, b = p − a 는 축에 직각인 평면에서 θ 만큼 회전');
  for (const el of [texR, texD]) el.style.fontSize = '0.86em';
  const note = document.createElement('p');
  note.className = 'readout-caption';
  note.setAttribute('role', 'status');
  host.readout.append(note);

  const v = new Vector3();
  const w = new Vector3();
  const o = new Vector3();
  let model: AxisAngleModel = axisAngleModel({ theta: shownTheta, axis, p: [state.px, state.py, state.pz] });

  const set3 = (target: Vector3, a: Vec3) => target.set(a[0], a[1], a[2]);

  function draw(): void {
    model = axisAngleModel({ theta: shownTheta, axis, p: [state.px, state.py, state.pz] });
    const m = model;
    const [rx, ry, rz] = m.r;
    axisArrow.visible = !m.zeroAxis;
    if (!m.zeroAxis) axisArrow.setXYZ(-rx * AXIS_LEN, -ry * AXIS_LEN, -rz * AXIS_LEN, rx * AXIS_LEN, ry * AXIS_LEN, rz * AXIS_LEN);
    // The axis handle stays where the axis points (or at its slider direction when the axis is zero).
    const hd = m.zeroAxis ? fromAzEl(state.az, state.el) : m.r;
    axisHandle.position.set(hd[0] * HANDLE_R, hd[1] * HANDLE_R, hd[2] * HANDLE_R);
    pArrow.set(o.set(0, 0, 0), set3(v, m.p));
    pHandle.position.copy(v);
    aArrow.set(o.set(0, 0, 0), set3(v, m.a));
    bArrow.set(set3(o, m.a), set3(w, m.p));
    rxbArrow.set(o, w.set(m.a[0] + m.rxb[0], m.a[1] + m.rxb[1], m.a[2] + m.rxb[2]));
    bRotArrow.set(o, w.set(m.a[0] + m.bRot[0], m.a[1] + m.bRot[1], m.a[2] + m.bRot[2]));
    pRotArrow.set(v.set(0, 0, 0), set3(w, m.pRot));
    pRotDot.position.copy(w);
    // Circle and sector: a + cos φ b + sin φ (r̂ × b), written straight into the buffers.
    const show = m.radius > 1e-9;
    circle.visible = show;
    sector.visible = show && Math.abs(shownTheta) > 1e-9;
    if (show) {
      const [ax, ay, az] = m.a,
        [bx, by, bz] = m.b,
        [cx, cy, cz] = m.rxb;
      const cp = circlePos.array as Float32Array;
      for (let i = 0; i < CIRCLE_POINTS; i++) {
        const phi = (2 * Math.PI * i) / CIRCLE_POINTS,
          c = Math.cos(phi),
          s = Math.sin(phi);
        cp[i * 3] = ax + c * bx + s * cx;
        cp[i * 3 + 1] = ay + c * by + s * cy;
        cp[i * 3 + 2] = az + c * bz + s * cz;
      }
      circlePos.needsUpdate = true;
      const sp = sectorPos.array as Float32Array;
      sp[0] = ax;
      sp[1] = ay;
      sp[2] = az;
      const th = (shownTheta * Math.PI) / 180;
      for (let i = 0; i <= SECTOR_POINTS; i++) {
        const phi = (th * i) / SECTOR_POINTS,
          c = Math.cos(phi),
          s = Math.sin(phi),
          k = (i + 1) * 3;
        sp[k] = ax + c * bx + s * cx;
        sp[k + 1] = ay + c * by + s * cy;
        sp[k + 2] = az + c * bz + s * cz;
      }
      sectorPos.needsUpdate = true;
    }
    readoutSoon();
    host.requestRender();
  }

  /** The formula readout for the current model (throttled while dragging or playing). */
  function readout(): void {
    const m = model;
    const r = m.r;
    const coef2 = (1 - m.cos) * m.pDotR;
    renderTex(
      texR,
      `R = ${short(m.cos)}${col(m.p)} ${sign(coef2)} ${short(Math.abs(coef2))}${col(r)} ${sign(m.sin)} ${short(Math.abs(m.sin))}${col(m.rxp)} = ${col(m.pRot)}`,
    );
    renderTex(texD, `\\theta = ${fmt(shownTheta, 0)}^\\circ,\\ a = ${tuple(m.a)},\\ b = ${tuple(m.b)}`);
    note.textContent = m.note;
    note.hidden = !m.note;
  }
  const readoutSoon = throttleTrailing(readout);

  function update(save = true): void {
    if (stopPlay) {
      stopPlay();
      stopPlay = null;
    }
    shownTheta = state.theta;
    draw();
    if (save)
      host.saveState({
        theta: state.theta,
        axis: axis.map((x) => Math.round(x * 1e4) / 1e4) as unknown as Vec3,
        p: [state.px, state.py, state.pz],
      });
  }

  const gui = createGui(host);
  const refresh = () => refreshGui(gui);
  gui
    .add(state, 'theta', -360, 360, 1)
    .name('회전각 θ (°)')
    .onChange(() => update());
  const onDir = () => {
    axis = fromAzEl(state.az, state.el);
    update();
  };
  gui.add(state, 'az', -180, 180, 1).name('축 방위각 (°)').decimals(1).onChange(onDir);
  gui.add(state, 'el', -90, 90, 1).name('축 고도 (°)').decimals(1).onChange(onDir);
  gui
    .add(state, 'px', -2, 2, 0.05)
    .name('p_x')
    .onChange(() => update());
  gui
    .add(state, 'py', -2, 2, 0.05)
    .name('p_y')
    .onChange(() => update());
  gui
    .add(state, 'pz', -2, 2, 0.05)
    .name('p_z')
    .onChange(() => update());
  gui
    .add(
      {
        play: () => {
          update(false);
          if (host.reducedMotion) return;
          const target = state.theta;
          let t = 0;
          shownTheta = 0;
          draw();
          stopPlay = host.animate((dt) => {
            t = Math.min(1, t + dt / PLAY_SECONDS);
            shownTheta = target * t;
            draw();
            if (t >= 1) stopPlay = null;
            return t < 1;
          });
        },
      },
      'play',
    )
    .name('재생: θ 를 0° 부터');
  addReset(gui, () => {
    Object.assign(state, initial);
    axis = axis0;
    stage.orbit.reset();
    update();
  });

  const drag = createDrag(host, {
    camera: stage.camera,
    orbit: stage.orbit,
    handles: [axisHandle, pHandle],
    surface: (i) => (i === 0 ? { kind: 'sphere', center: new Vector3(), radius: HANDLE_R } : { kind: 'plane', normal: 'camera' }),
    onDrag: (i, pt) => {
      if (i === 0) {
        axis = [pt.x / HANDLE_R, pt.y / HANDLE_R, pt.z / HANDLE_R];
        const d = toAzEl(axis, state.az);
        state.az = d.azimuth;
        state.el = d.elevation;
      } else {
        const clamp = (x: number) => Math.round(Math.min(2, Math.max(-2, x)) * 100) / 100;
        state.px = clamp(pt.x);
        state.py = clamp(pt.y);
        state.pz = clamp(pt.z);
      }
      refresh();
      update();
    },
  });
  update(false);

  return {
    render(renderer: WebGLRenderer, width: number, height: number) {
      const more = stage.render(renderer, width, height);
      const cam = stage.camera;
      const m = model;
      const place = (key: string, x: number, y: number, z: number) => labels.place(key, x, y, z, cam, width, height);
      place('r', axisHandle.position.x * 1.18, axisHandle.position.y * 1.18, axisHandle.position.z * 1.18);
      place('p', m.p[0] * 1.1, m.p[1] * 1.1 + 0.08, m.p[2] * 1.1);
      place('a', m.a[0] * 0.5 - m.b[0] * 0.12, m.a[1] * 0.5 - m.b[1] * 0.12, m.a[2] * 0.5 - m.b[2] * 0.12);
      place('b', m.a[0] + m.b[0] * 0.55, m.a[1] + m.b[1] * 0.55 + 0.08, m.a[2] + m.b[2] * 0.55);
      place('rxb', m.a[0] + m.rxb[0] * 1.12, m.a[1] + m.rxb[1] * 1.12, m.a[2] + m.rxb[2] * 1.12);
      place('pp', m.pRot[0] * 1.1, m.pRot[1] * 1.1 + 0.1, m.pRot[2] * 1.1);
      const half = ((shownTheta / 2) * Math.PI) / 180;
      const c = Math.cos(half) * 0.45,
        s = Math.sin(half) * 0.45;
      place('th', m.a[0] + c * m.b[0] + s * m.rxb[0], m.a[1] + c * m.b[1] + s * m.rxb[1], m.a[2] + c * m.b[2] + s * m.rxb[2]);
      const visible = m.radius > 1e-9;
      labels.show('b', visible);
      labels.show('rxb', visible);
      labels.show('th', visible && Math.abs(shownTheta) > 1e-9);
      labels.show('a', Math.hypot(...m.a) > 1e-9);
      labels.show('r', true);
      return more;
    },
    onThemeChange() {
      stage.applyTheme();
      setLabels();
    },
    dispose() {
      stopPlay?.();
      readoutSoon.cancel();
      drag.dispose();
      gui.destroy();
      labels.dispose();
      for (const a of [axisArrow, pArrow, aArrow, bArrow, rxbArrow, bRotArrow, pRotArrow]) a.dispose();
      handleGeo.dispose();
      axisHandleMat.dispose();
      pHandleMat.dispose();
      pRotDot.geometry.dispose();
      (pRotDot.material as MeshBasicMaterial).dispose();
      circleGeo.dispose();
      circleMat.dispose();
      sectorGeo.dispose();
      sectorMat.dispose();
      stage.dispose();
    },
  };
}
