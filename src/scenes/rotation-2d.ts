// Scene `rotation-2d`: the vector p = (x, y) rotated by θ. The basis (1, 0) → (cos θ, sin θ) (red)
// and (0, 1) → (−sin θ, cos θ) (green) are the columns of the live 2×2 matrix R, and
// R p = x·(cos θ, sin θ) + y·(−sin θ, cos θ) is drawn as that sum; R⁻¹ = Rᵀ in the readout.
// Drag p, R p or either basis tip; sliders do the same.
import type { WebGLRenderer } from 'three';
import type { SceneParams } from './catalog';
import type { SceneHost } from './types';
import { rotation2dModel, type Rotation2DModel } from './logic/rotation-2d';
import {
  createStage2D,
  createDragger,
  dragAngleDeg,
  fmtAngle,
  texAngle,
  aim,
  Stroke,
  Knob,
  throttled,
  type DragHandle,
  type LabelSpot,
} from './kit/stage2d';
import { Arrow } from './kit/arrow';
import { ACCENT, AXIS_X, AXIS_Y, GREY } from './kit/constants';
import { createGui, addReset } from './kit/gui';
import { renderTex, texBlock } from './kit/tex';
import { fmt } from './kit/format';

const RAD = Math.PI / 180;
const LIMIT = 1.5;
/** The smallest half height in view (world units). */
const BASE = 1.4;

export function mount(host: SceneHost, params: SceneParams) {
  const initial = { theta: params.theta as number, x: params.x as number, y: params.y as number };
  const state = { ...initial };
  const extentFor = (r: number) => {
    const hh = Math.max(BASE, Math.ceil((r + 0.4) * 4) / 4);
    return { cx: 0, cy: 0, hw: hh, hh };
  };
  const stage = createStage2D(host, { extent: extentFor(0), grid: 0.5, gridExtent: 6, unitCircle: true });
  const u = stage.u;
  const zoom = stage.zoom;
  const bg = stage.colors.background;

  const baseX = new Arrow(GREY, u * 1.1, u * 10);
  const baseY = new Arrow(GREY, u * 1.1, u * 10);
  const ex = new Arrow(AXIS_X, u * 2.2, u * 14);
  const ey = new Arrow(AXIS_Y, u * 2.2, u * 14);
  const pArrow = new Arrow(GREY, u * 1.6, u * 12);
  const qArrow = new Arrow(ACCENT, u * 2.2, u * 14);
  const partX = new Stroke(2, AXIS_X, u * 1.6, { zoom, dash: [u * 6, u * 5], maxQuads: 60, z: 0.25 });
  const partY = new Stroke(2, AXIS_Y, u * 1.6, { zoom, dash: [u * 6, u * 5], maxQuads: 60, z: 0.25 });
  const sweep = new Stroke(200, ACCENT, u * 1.5, { zoom, dash: [u * 5, u * 5], maxQuads: 400, z: 0.2 });
  const thetaArc = new Stroke(200, ACCENT, u * 3, { zoom, z: 0.3 });
  const knobP = new Knob(u * 6.5, GREY, bg, 0.8, zoom);
  const knobQ = new Knob(u * 6.5, ACCENT, bg, 0.8, zoom);
  const knobX = new Knob(u * 6, AXIS_X, bg, 0.8, zoom);
  const knobY = new Knob(u * 6, AXIS_Y, bg, 0.8, zoom);
  stage.root.add(baseX, baseY, ex, ey, pArrow, qArrow, partX, partY, sweep, thetaArc, knobP, knobQ, knobX, knobY);

  stage.label('bx', '(1, 0)', 'var(--scene-muted)');
  stage.label('by', '(0, 1)', 'var(--scene-muted)');
  stage.label('ex', '', AXIS_X);
  stage.label('ey', '', AXIS_Y);
  stage.label('p', '', 'var(--scene-muted)');
  stage.label('q', '', ACCENT);
  stage.label('th', '', ACCENT);
  let draggingP = false;
  const refreshReadout = throttled(() => readout(), 90);

  const texR = texBlock(host.readout);
  const texInv = texBlock(host.readout);
  const note = document.createElement('p');
  note.className = 'readout-caption';
  host.readout.append(note);

  let model: Rotation2DModel = rotation2dModel(state);
  const at: Record<'ex' | 'ey' | 'p' | 'q' | 'th', [number, number, number]> = {
    ex: [0, 0, 0],
    ey: [0, 0, 0],
    p: [0, 0, 0],
    q: [0, 0, 0],
    th: [0, 0, 0],
  };
  /** A label just beyond the tip (x, y), pushed outward by `push` px. */
  const tipLabel = (k: keyof typeof at, x: number, y: number, push = 10) => {
    at[k][0] = x;
    at[k][1] = y;
    at[k][2] = push;
  };

  let disposed = false;
  function update(save = true): void {
    if (disposed) return;
    model = rotation2dModel(state);
    const m = model;
    if (!draggingP) {
      const e = extentFor(m.radius);
      if (Math.abs(e.hh - stage.zoom.k * BASE) > 1e-9) stage.setExtent(e);
    }
    aim(baseX, 0, 0, 1, 0, 0, zoom);
    aim(baseY, 0, 0, 0, 1, 0, zoom);
    aim(ex, 0, 0, m.ex[0], m.ex[1], 0.6, zoom);
    aim(ey, 0, 0, m.ey[0], m.ey[1], 0.6, zoom);
    aim(pArrow, 0, 0, m.p[0], m.p[1], 0.4, zoom);
    aim(qArrow, 0, 0, m.pOut[0], m.pOut[1], 0.5, zoom);
    // R p = x·x′ + y·y′: along x′ by x (red), then along y′ by y (green).
    const mx = state.x * m.ex[0],
      my = state.x * m.ex[1];
    partX.setLine(0, 0, mx, my);
    partY.setLine(mx, my, m.pOut[0], m.pOut[1]);
    partX.visible = Math.abs(state.x) > 1e-9 && Math.abs(state.y) > 1e-9;
    partY.visible = partX.visible;
    sweep.visible = !m.atOrigin;
    if (sweep.visible) sweep.setArc(0, 0, m.radius, m.pAngle * RAD, (m.pAngle + state.theta) * RAD, 199);
    thetaArc.setArc(0, 0, 0.32 * zoom.k, 0, state.theta * RAD, 199);
    knobP.at(m.p[0], m.p[1]);
    knobQ.at(m.pOut[0], m.pOut[1]);
    knobX.at(m.ex[0], m.ex[1]);
    knobY.at(m.ey[0], m.ey[1]);
    // Coinciding tips share one label: Rp = x′ when p = (1, 0), p = (1, 0) itself, …
    const near = (a: readonly number[], x: number, y: number) => Math.hypot(a[0] - x, a[1] - y) < 0.06;
    const qIsX = near(m.pOut, m.ex[0], m.ex[1]),
      qIsY = near(m.pOut, m.ey[0], m.ey[1]);
    const xy = (v: readonly number[]) => `(${fmt(v[0], 2)}, ${fmt(v[1], 2)})`;
    stage.label('ex', `x′ = ${xy(m.ex)}`);
    stage.label('ey', `y′ = ${xy(m.ey)}`);
    stage.label('p', `p = ${xy(m.p)}`);
    stage.label('q', `Rp ${qIsX ? '= x′ ' : qIsY ? '= y′ ' : ''}= ${xy(m.pOut)}`);
    stage.label('th', `θ = ${fmtAngle(state.theta)}`);
    stage.showLabel('ex', !qIsX);
    stage.showLabel('ey', !qIsY);
    stage.showLabel('bx', !near(m.p, 1, 0) && !near(m.ex, 1, 0));
    stage.showLabel('by', !near(m.p, 0, 1) && !near(m.ey, 0, 1));
    tipLabel('ex', m.ex[0], m.ex[1]);
    tipLabel('ey', m.ey[0], m.ey[1]);
    tipLabel('p', m.p[0], m.p[1]);
    tipLabel('q', m.pOut[0], m.pOut[1]);
    const half = (state.theta / 2) * RAD;
    tipLabel('th', 0.32 * zoom.k * Math.cos(half), 0.32 * zoom.k * Math.sin(half), 4);
    stage.showLabel('p', !m.atOrigin);
    stage.showLabel('q', !m.atOrigin);

    refreshReadout();
    if (save) host.saveState({ theta: state.theta, x: state.x, y: state.y });
    host.requestRender();
  }

  function readout(): void {
    const m = model;
    const c = (v: number) => fmt(v, 3);
    const r = m.r;
    renderTex(
      texR,
      `R(${texAngle(state.theta)})\\,p = \\begin{bmatrix} \\color{${AXIS_X}}{${c(r[0])}} & \\color{${AXIS_Y}}{${c(r[1])}} \\\\ \\color{${AXIS_X}}{${c(r[2])}} & \\color{${AXIS_Y}}{${c(r[3])}} \\end{bmatrix} \\begin{bmatrix} ${fmt(state.x, 2)} \\\\ ${fmt(state.y, 2)} \\end{bmatrix} = \\color{${ACCENT}}{\\begin{bmatrix} ${c(m.pOut[0])} \\\\ ${c(m.pOut[1])} \\end{bmatrix}}`,
    );
    const rt = m.rt,
      rtr = m.rtr;
    renderTex(
      texInv,
      `R^{-1} = R^T = \\begin{bmatrix} ${c(rt[0])} & ${c(rt[1])} \\\\ ${c(rt[2])} & ${c(rt[3])} \\end{bmatrix},\\ R^TR = \\begin{bmatrix} ${fmt(rtr[0], 0)} & ${fmt(rtr[1], 0)} \\\\ ${fmt(rtr[2], 0)} & ${fmt(rtr[3], 0)} \\end{bmatrix}`,
    );
    note.textContent = m.atOrigin
      ? 'p 가 원점이면 어떤 θ 로 돌려도 그대로 원점입니다.'
      : `열(column) = 돌아간 basis: 1열 x′ (빨강), 2열 y′ (초록). Rp = ${fmt(state.x, 2)}·x′ + ${fmt(state.y, 2)}·y′ (점선). 점·축 끝을 끌어 보세요.`;
  }

  const gui = createGui(host);
  const ctrls = [
    gui
      .add(state, 'theta', -360, 360, 1)
      .name('θ (°)')
      .onChange(() => update()),
    gui
      .add(state, 'x', -LIMIT, LIMIT, 0.01)
      .name('p 의 x')
      .onChange(() => update()),
    gui
      .add(state, 'y', -LIMIT, LIMIT, 0.01)
      .name('p 의 y')
      .onChange(() => update()),
  ];
  const refresh = () => ctrls.forEach((c) => c.updateDisplay());
  addReset(gui, () => {
    Object.assign(state, initial);
    update();
  });

  const clampP = (v: number) => Math.round(Math.min(LIMIT, Math.max(-LIMIT, v)) * 100) / 100;
  const setTheta = (deg: number) => {
    state.theta = Math.round(Math.min(360, Math.max(-360, deg)));
    refresh();
    update();
  };
  const handles: DragHandle[] = [
    {
      pos: (o) => {
        o[0] = state.x;
        o[1] = state.y;
      },
      drag: (x, y) => {
        state.x = clampP(x);
        state.y = clampP(y);
        refresh();
        update();
      },
      start: () => {
        draggingP = true;
      },
      end: () => {
        draggingP = false;
        update();
      },
    },
    {
      pos: (o) => {
        o[0] = model.pOut[0];
        o[1] = model.pOut[1];
      },
      enabled: () => !model.atOrigin,
      drag: (x, y) => setTheta(dragAngleDeg(state.theta + model.pAngle, x, y) - model.pAngle),
    },
    {
      pos: (o) => {
        o[0] = model.ex[0];
        o[1] = model.ex[1];
      },
      drag: (x, y) => setTheta(dragAngleDeg(state.theta, x, y)),
    },
    {
      pos: (o) => {
        o[0] = model.ey[0];
        o[1] = model.ey[1];
      },
      drag: (x, y) => setTheta(dragAngleDeg(state.theta + 90, x, y) - 90),
    },
  ];
  const dragger = createDragger(host, stage, handles);
  // Label order = priority when they would overlap.
  const spots: LabelSpot[] = [
    { key: 'q', x: 0, y: 0 },
    { key: 'ex', x: 0, y: 0 },
    { key: 'ey', x: 0, y: 0 },
    { key: 'p', x: 0, y: 0 },
    { key: 'th', x: 0, y: 0 },
    { key: 'bx', x: 1, y: 0, dx: 16, dy: 12 },
    { key: 'by', x: 0, y: 1, dx: -24, dy: -8 },
  ];
  update(false);

  return {
    render(renderer: WebGLRenderer, w: number, h: number) {
      stage.fit(w, h);
      spots[5].x = 1;
      spots[6].y = 1;
      for (let i = 0; i < 5; i++) {
        const a = at[spots[i].key as keyof typeof at];
        spots[i].x = spots[i].ux = a[0];
        spots[i].y = spots[i].uy = a[1];
        spots[i].push = a[2];
      }
      stage.placeLabels(spots);
      stage.render(renderer, w, h);
    },
    onThemeChange() {
      stage.applyTheme();
      for (const k of [knobP, knobQ, knobX, knobY]) k.setBackground(stage.colors.background);
    },
    dispose() {
      disposed = true;
      refreshReadout.cancel();
      dragger.dispose();
      gui.destroy();
      stage.dispose();
    },
  };
}
