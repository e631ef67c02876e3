// Scene `complex-plane`: unit complex numbers on the complex plane (Re red, Im green).
// multiply: e^{iθ}·e^{iφ} = e^{i(θ+φ)}; conjugate: z*, z⁻¹ = z*/r²; slerp: q0, its orthogonal q1′ and
// q_t = cos(tα) q0 + sin(tα) q1′ against the normalized lerp, with a plot of angle against t;
// half-angle: q and −q turn p to the same q p q (double cover). Drag the points; sliders do the same.
import type { WebGLRenderer } from 'three';
import type { SceneParams } from './catalog';
import type { SceneHost } from './types';
import { complexModel, turnCurves, tOnSlerpArc, type ComplexModel, type ComplexView } from './logic/complex-plane';
import {
  createStage2D,
  createDragger,
  splitForPlot,
  dragAngleDeg,
  fmtAngle,
  texAngle,
  playFor,
  aim,
  Stroke,
  Dot,
  Knob,
  Plot,
  throttled,
  type DragHandle,
  type LabelSpot,
  type Rect,
} from './kit/stage2d';
import { Arrow } from './kit/arrow';
import { ACCENT, GREY, PURPLE } from './kit/constants';
import { addReset, createGui } from './kit/gui';
import { texLines } from './kit/tex';
import { fmt } from './kit/format';
import type { Complex } from '../math';

const RAD = Math.PI / 180;
const TEAL = '#1b7c83';
const SAMPLES = 65;
const BASE = 1.3;

export function mount(host: SceneHost, params: SceneParams) {
  const initial = {
    theta: params.theta as number,
    phi: params.phi as number,
    t: params.t as number,
    r: params.r as number,
    view: params.view as ComplexView,
  };
  const state = { ...initial };
  const stage = createStage2D(host, {
    extent: { cx: 0, cy: 0, hw: BASE, hh: BASE },
    axes: 2.6,
    axisNames: ['Re', 'Im'],
    unitCircle: true,
    margin: 22,
  });
  const u = stage.u,
    zoom = stage.zoom,
    bg = stage.colors.background;

  const arrow = (color: string, w = 2.2) => new Arrow(color, u * w, u * (w > 2 ? 14 : 12));
  const A = {
    a: arrow(ACCENT),
    b: arrow(PURPLE),
    c: arrow(TEAL),
    d: arrow(GREY, 1.6),
    e: arrow(PURPLE, 1.6),
  };
  const dash = (color: string, w = 1.4, z = 0.2) => new Stroke(2, color, u * w, { dash: [u * 5, u * 4], maxQuads: 80, z, zoom });
  const S = {
    arc1: new Stroke(200, ACCENT, u * 3, { z: 0.3, zoom }),
    arc2: new Stroke(200, PURPLE, u * 3, { z: 0.3, zoom }),
    arc3: new Stroke(200, TEAL, u * 2, { dash: [u * 5, u * 4], maxQuads: 300, z: 0.25, zoom }),
    half1: new Stroke(200, ACCENT, u * 6, { z: -0.8, opacity: 0.18, zoom }),
    half2: new Stroke(200, PURPLE, u * 6, { z: -0.8, opacity: 0.18, zoom }),
    l1: dash(GREY),
    l2: dash(GREY),
    l3: dash(ACCENT),
    l4: dash(PURPLE),
    l5: dash(PURPLE),
    chord: new Stroke(2, GREY, u * 1.3, { z: 0.15, zoom }),
  };
  const dots = {
    d1: new Dot(u * 3.5, GREY, 0.7, 1, zoom),
    d2: new Dot(u * 3.5, GREY, 0.7, 1, zoom),
    d3: new Dot(u * 3.5, ACCENT, 0.7, 1, zoom),
  };
  const K = {
    k1: new Knob(u * 6.5, ACCENT, bg, 0.9, zoom),
    k2: new Knob(u * 6.5, PURPLE, bg, 0.9, zoom),
    k3: new Knob(u * 6.5, TEAL, bg, 0.9, zoom),
  };
  stage.root.add(...Object.values(A), ...Object.values(S), ...Object.values(dots), ...Object.values(K));

  const keys = ['a', 'b', 'c', 'd', 'e', 'f', 'g', 'h'];
  for (const k of keys) stage.label(k, '');
  const spots: LabelSpot[] = keys.map((key) => ({ key, x: 0, y: 0 }));
  const spot = new Map(spots.map((s) => [s.key, s]));
  const label = (key: string, text: string, color: string, at: Complex | null, push = 6, dx = 0, dy = 0) => {
    stage.label(key, text, color);
    stage.showLabel(key, at !== null);
    if (!at) return;
    const s = spot.get(key)!;
    s.x = s.ux = at.re;
    s.y = s.uy = at.im;
    s.push = push;
    s.dx = dx;
    s.dy = dy;
  };
  const hideLabels = () => keys.forEach((k) => stage.showLabel(k, false));

  const plot = new Plot(host.viewport, 'q₀ 에서 돈 각도와 t', 't', '', [
    { key: 'sl', color: ACCENT, label: 'slerp: 등속 (직선)' },
    { key: 'nl', color: GREY, label: '정규화한 lerp: 가운데 빠름', dash: '5 3' },
  ]);
  const plotRect: Rect = { x: 0, y: 0, w: 0, h: 0 };
  let plotKey = '';
  const ys1 = new Float64Array(SAMPLES),
    ys2 = new Float64Array(SAMPLES);
  stage.region = (w, h, out) => {
    out.x = 0;
    out.y = 0;
    out.w = w;
    out.h = h;
    if (state.view !== 'slerp') return;
    splitForPlot(w, h, out, plotRect);
  };

  // Readout lines (caption + formula) and a note.
  const { line, note } = texLines(host.readout, 3);

  let model: ComplexModel = complexModel(state);
  let stopPlay: (() => void) | null = null;
  const refreshReadout = throttled(() => readout(model), 90);
  let draggingZ = false;

  const to = (ar: Arrow, z: Complex, layer = 0.5) => aim(ar, 0, 0, z.re, z.im, layer, zoom);
  const arc = (st: Stroke, r: number, fromDeg: number, sweepDeg: number) =>
    st.setArc(0, 0, r, fromDeg * RAD, (fromDeg + sweepDeg) * RAD, 199);
  const cx = (z: Complex, d = 2) => `${fmt(z.re, d)} ${z.im < 0 && fmt(z.im, d) !== fmt(0, d) ? '-' : '+'} ${fmt(Math.abs(z.im), d)}i`;
  const tcx = (z: Complex, d = 3) => cx(z, d);

  function setZoom(): void {
    if (draggingZ) return; // keep the view still under the pointer
    const need = state.view === 'conjugate' ? Math.max(state.r, 1 / state.r) + 0.35 : 0;
    const hh = need > BASE ? Math.ceil(need * 4) / 4 : BASE;
    if (Math.abs(hh - zoom.k * BASE) > 1e-9) stage.setExtent({ cx: 0, cy: 0, hw: hh, hh });
  }

  let disposed = false;
  function update(save = true): void {
    if (disposed) return;
    const m = (model = complexModel(state));
    const v = state.view;
    setZoom();
    for (const o of [...Object.values(A), ...Object.values(S), ...Object.values(dots), ...Object.values(K)]) o.visible = false;
    hideLabels();
    plot.show(v === 'slerp');
    const { theta, phi, t } = state;
    if (v === 'multiply') {
      to(A.a, m.z1);
      to(A.b, m.z2);
      to(A.c, m.prod, 0.6);
      A.a.visible = A.b.visible = A.c.visible = true;
      arc(S.arc1, 0.28, 0, theta);
      arc(S.arc2, 0.36, theta, phi);
      arc(S.arc3, 0.44, 0, m.sumAngle);
      S.arc1.visible = S.arc2.visible = S.arc3.visible = true;
      K.k1.at(m.z1.re, m.z1.im);
      K.k2.at(m.z2.re, m.z2.im);
      K.k3.at(m.prod.re, m.prod.im);
      K.k1.visible = K.k2.visible = K.k3.visible = true;
      label('a', `z₁: ${fmtAngle(theta)}`, ACCENT, m.z1);
      label('b', `z₂: ${fmtAngle(phi)}`, PURPLE, m.z2);
      label('c', `z₁z₂: ${fmtAngle(theta)} + ${fmtAngle(phi)}`, TEAL, m.prod);
    } else if (v === 'conjugate') {
      to(A.a, m.z);
      to(A.b, m.zc);
      to(A.c, m.zinv, 0.45);
      A.a.visible = A.b.visible = true;
      const unit = Math.abs(m.absZ - 1) < 1e-9;
      A.c.visible = !unit;
      S.l1.setLine(m.z.re, m.z.im, m.zc.re, m.zc.im);
      S.l1.visible = Math.abs(m.z.im) > 1e-9;
      arc(S.arc1, 0.3, 0, theta);
      arc(S.arc2, 0.38, 0, -theta);
      S.arc1.visible = S.arc2.visible = true;
      K.k1.at(m.z.re, m.z.im);
      K.k1.visible = true;
      K.k2.at(m.zc.re, m.zc.im);
      K.k2.visible = true;
      label('a', `z = ${cx(m.z)}`, ACCENT, m.z);
      label('b', unit ? `z* = z⁻¹ = ${cx(m.zc)}` : `z* = ${cx(m.zc)}`, PURPLE, m.zc);
      label('c', `z⁻¹ = ${cx(m.zinv)}`, TEAL, unit ? null : m.zinv);
    } else if (v === 'slerp') {
      to(A.a, m.qt, 0.6);
      to(A.b, m.q0);
      to(A.c, m.q1);
      to(A.e, m.q1p, 0.4);
      A.a.visible = A.b.visible = A.c.visible = A.e.visible = true;
      // The basis construction: q_t = cos(tα)·q0 + sin(tα)·q1′ (dashed parallelogram sides).
      const ta = m.alpha * t * RAD;
      const c = Math.cos(ta);
      S.l3.setLine(0, 0, c * m.q0.re, c * m.q0.im);
      S.l4.setLine(c * m.q0.re, c * m.q0.im, m.qtBasis.re, m.qtBasis.im);
      S.l3.visible = S.l4.visible = true;
      // Gram-Schmidt: the projection (q0·q1) q0 and what is left, q1 − (q0·q1) q0 ∥ q1′.
      S.l1.setLine(m.proj.re, m.proj.im, m.q1.re, m.q1.im);
      S.l1.visible = !m.same;
      dots.d1.at(m.proj.re, m.proj.im);
      dots.d1.visible = !m.same;
      // The chord and the normalized lerp.
      S.chord.setLine(m.q0.re, m.q0.im, m.q1.re, m.q1.im);
      S.chord.visible = !m.same;
      dots.d2.at(m.chord.re, m.chord.im);
      dots.d2.visible = !m.same;
      S.l2.setLine(m.chord.re, m.chord.im, m.nlerp.re, m.nlerp.im);
      S.l2.visible = !m.same;
      to(A.d, m.nlerp, 0.35);
      A.d.visible = !m.same && !(m.opposite && Math.abs(t - 0.5) < 1e-9);
      arc(S.arc1, 1, theta, m.alphaSigned * t);
      S.arc1.visible = true;
      arc(S.arc3, 0.24, theta, m.alphaSigned);
      S.arc3.visible = !m.same;
      K.k1.at(m.qt.re, m.qt.im);
      K.k2.at(m.q0.re, m.q0.im);
      K.k3.at(m.q1.re, m.q1.im);
      K.k1.visible = K.k2.visible = K.k3.visible = true;
      label('a', `q_t (t=${fmt(t, 2)})`, ACCENT, m.qt);
      label('b', 'q₀', PURPLE, m.q0);
      label('c', 'q₁', TEAL, m.q1);
      // q1′ = ±i·q0: the sign is the turning direction from q0 to q1 (the slide's question).
      label('d', `q₁′ = ${m.alphaSigned < 0 ? '−' : ''}i·q₀ ⟂ q₀`, PURPLE, m.q1p);
      label('e', '정규화 lerp', 'var(--scene-muted)', m.same ? null : m.nlerp, 6);
      const mid = (theta + m.alphaSigned / 2) * RAD;
      label('f', `α = ${fmtAngle(m.alpha)}`, TEAL, m.same ? null : { re: 0.24 * Math.cos(mid), im: 0.24 * Math.sin(mid) }, 4);
      updatePlot(m);
    } else {
      const hq = theta / 2;
      to(A.a, m.q);
      to(A.b, m.negq);
      to(A.c, m.qpq, 0.6);
      A.a.visible = A.b.visible = A.c.visible = true;
      // The half circles q and −q cover while θ goes once round (0° → 360°).
      arc(S.half1, 1, 0, 180);
      arc(S.half2, 1, 180, 180);
      S.half1.visible = S.half2.visible = true;
      // p → qp → qpq (two half turns, orange), p → (−q)p → (−q)p(−q) (purple, inside).
      arc(S.arc1, m.p.re, 0, theta);
      S.arc1.visible = true;
      // With −q the first half turn lands on the opposite side, the second brings it back.
      S.l4.setLine(m.p.re, m.p.im, m.nqp.re, m.nqp.im);
      S.l5.setLine(m.nqp.re, m.nqp.im, m.nqpnq.re, m.nqpnq.im);
      S.l4.visible = S.l5.visible = true;
      dots.d1.at(m.p.re, m.p.im);
      dots.d1.visible = true;
      dots.d2.at(m.nqp.re, m.nqp.im);
      dots.d2.visible = true;
      dots.d3.at(m.qp.re, m.qp.im);
      dots.d3.visible = true;
      K.k1.at(m.q.re, m.q.im);
      K.k2.at(m.negq.re, m.negq.im);
      K.k3.at(m.qpq.re, m.qpq.im);
      K.k1.visible = K.k2.visible = K.k3.visible = true;
      label('a', `q (θ/2 = ${fmtAngle(hq)})`, ACCENT, m.q);
      label('b', `−q (${fmtAngle(hq + 180)})`, PURPLE, m.negq);
      label('c', `qpq = (−q)p(−q)`, TEAL, m.qpq, 8);
      label('d', 'p', 'var(--scene-muted)', m.p, 4, 0, 10);
      label('e', 'qp', ACCENT, m.qp, 4);
      label('f', '(−q)p', PURPLE, m.nqp, 4);
      label('g', 'θ: 0°→360° 일 때 q 의 반원', ACCENT, { re: Math.cos(2.1), im: Math.sin(2.1) }, 6);
    }
    refreshReadout();
    if (save) host.saveState({ theta: state.theta, phi: state.phi, t: state.t, r: state.r, view: state.view });
    host.requestRender();
  }

  function updatePlot(m: ComplexModel): void {
    const key = `${state.theta}|${state.phi}`;
    if (key !== plotKey) {
      plotKey = key;
      turnCurves(state, SAMPLES, ys1, ys2);
      const a = m.alphaSigned;
      const lo = Math.min(0, a),
        hi = Math.max(0, a);
      plot.setY(lo, hi === lo ? lo + 1 : hi, [
        { value: a, label: `α = ${fmtAngle(a)}` },
        { value: a / 2, label: fmtAngle(a / 2) },
        { value: 0, label: '0°' },
      ]);
      plot.setSeries('sl', ys1, SAMPLES);
      plot.setSeries('nl', ys2, SAMPLES);
    }
    plot.setMarker(state.t, { sl: m.slerpTurn, nl: m.nlerpTurn });
  }

  function readout(m: ComplexModel): void {
    const v = state.view;
    if (v === 'multiply') {
      const a = m.z1.re,
        b = m.z1.im,
        c = m.z2.re,
        d = m.z2.im;
      line(
        0,
        '곱셈 (a + bi)(c + di) = (ac − bd) + (bc + ad)i',
        `z_1 z_2 = (${fmt(a * c - b * d, 3)}) + (${fmt(b * c + a * d, 3)})i = e^{i(${texAngle(state.theta)} + ${texAngle(state.phi)})}`,
      );
      line(1, '', `|z_1 z_2| = ${fmt(m.prodAbs, 3)},\\quad \\arg(z_1z_2) = ${texAngle(m.prodAngle)}`);
      line(2, '내적은 스칼라 (곱셈이 아님)', `z_1 \\cdot z_2 = ac + bd = ${fmt(m.dot12, 3)}`);
      note.textContent = '길이 1 인 복소수를 곱하면 각도가 더해지고 길이는 1 그대로입니다. 점을 끌어 보세요 (z₁z₂ 를 끌면 φ 가 바뀝니다).';
    } else if (v === 'conjugate') {
      line(0, '', `z = ${tcx(m.z)},\\ z^* = ${tcx(m.zc)}`);
      line(1, 'r = |z| = √(x² + y²)', `z^{-1} = \\frac{z^*}{r^2} = ${tcx(m.zinv)},\\quad r = ${fmt(m.absZ, 3)}`);
      line(2, '', `z z^* = r^2 = ${fmt(m.zzc.re, 3)},\\quad z z^{-1} = ${tcx(m.zzinv, 3)}`);
      note.textContent =
        Math.abs(m.absZ - 1) < 1e-9
          ? 'r = 1 이면 z* = z⁻¹ (역회전). r 을 바꾸면 z⁻¹ 은 길이 1/r 로 갈라집니다.'
          : `r = ${fmt(m.absZ, 2)}: z* 는 길이 r, z⁻¹ 은 같은 방향에 길이 1/r = ${fmt(1 / m.absZ, 2)}.`;
    } else if (v === 'slerp') {
      line(
        0,
        'α: 두 복소수 사이 각 (내적)',
        `\\alpha = \\operatorname{acos}(q_0 \\cdot q_1) = \\operatorname{acos}(${fmt(m.cosAlpha, 3)}) = ${texAngle(m.alpha)}`,
      );
      line(
        1,
        'q₀ 에 직각인 축 (q₀ 를 ±90° 돌린 것)',
        m.same ? `q_1' = i\\,q_0 = ${tcx(m.q1p)}` : `q_1' = \\frac{q_1 - \\cos\\alpha\\, q_0}{\\sin\\alpha} = ${tcx(m.q1p)}`,
      );
      line(2, '', `q_t = \\cos(t\\alpha)q_0 + \\sin(t\\alpha)q_1' = ${tcx(m.qt)}`);
      note.textContent = m.same
        ? 'α = 0: sin α 로 나눌 수 없어 q₁′ 는 q₀ 를 +90° 돌린 것으로 정합니다. q_t 는 q₀ 에 머뭅니다.'
        : m.opposite
          ? 'α = 180°: 현이 원점을 지나 정규화한 lerp 는 t = 0.5 에서 정의되지 않습니다 (그래프가 튐). slerp 은 한쪽으로 돕니다.'
          : 'q_t 는 원 위를 일정한 속도로 갑니다 (그래프의 직선). 정규화한 lerp(회색)은 가운데서 빠릅니다. α 가 작으면 sin α 로 나누기가 불안정.';
    } else {
      line(0, 'half-angle: q = cos(θ/2) + i sin(θ/2)', `q = ${tcx(m.q)},\\quad -q = ${tcx(m.negq)}`);
      const same = Math.hypot(m.qpq.re - m.nqpnq.re, m.qpq.im - m.nqpnq.im) < 1e-12;
      line(
        1,
        'p = 0.75 를 두 번 반씩 돌림',
        same ? `q\\,p\\,q = (-q)\\,p\\,(-q) = ${tcx(m.qpq)}` : `q\\,p\\,q = ${tcx(m.qpq)},\\ (-q)\\,p\\,(-q) = ${tcx(m.nqpnq)}`,
      );
      line(2, '', `p\\,e^{i\\theta} = p\\,e^{i\\,${texAngle(state.theta)}} = ${tcx(m.rotated)}`);
      note.textContent =
        'q 와 −q 는 원 위에서 180° 떨어져 있지만 같은 회전입니다: θ 가 한 바퀴(360°) 도는 동안 q 는 반원(180°)만 갑니다. 재생해 보세요.';
    }
  }

  // Controls.
  const gui = createGui(host);
  const ctrls = {
    view: gui
      .add(state, 'view', { '곱셈 = 회전': 'multiply', '켤레와 역': 'conjugate', 'slerp 구성': 'slerp', 'half-angle': 'half-angle' })
      .name('보기')
      .onChange(() => {
        stop();
        showControls();
        update();
      }),
    theta: gui
      .add(state, 'theta', -360, 360, 1)
      .name('θ (°)')
      .onChange(() => update()),
    phi: gui
      .add(state, 'phi', -360, 360, 1)
      .name('φ (°)')
      .onChange(() => update()),
    r: gui
      .add(state, 'r', 0.5, 2, 0.01)
      .name('r = |z|')
      .onChange(() => update()),
    t: gui
      .add(state, 't', 0, 1, 0.01)
      .name('t')
      .onChange(() => update()),
  };
  const actions = {
    play: () => {
      if (stopPlay) {
        stop();
        return;
      }
      playBtn.name('■ 정지');
      const done = () => {
        stopPlay = null;
        playBtn.name('▶ 재생');
        update();
      };
      if (state.view === 'half-angle') {
        stopPlay = playFor(
          host,
          4,
          (p) => {
            state.theta = Math.round(360 * p);
            ctrls.theta.updateDisplay();
            update(false);
          },
          done,
        );
      } else {
        if (state.t >= 1) state.t = 0;
        const t0 = state.t;
        stopPlay = playFor(
          host,
          Math.max(0.3, 2.6 * (1 - t0)),
          (p) => {
            state.t = Math.round((t0 + (1 - t0) * p) * 1e4) / 1e4;
            ctrls.t.updateDisplay();
            update(false);
          },
          done,
        );
      }
    },
  };
  const playBtn = gui.add(actions, 'play').name('▶ 재생');
  function stop(): void {
    stopPlay?.();
    stopPlay = null;
  }
  function showControls(): void {
    const v = state.view;
    ctrls.phi.show(v === 'multiply' || v === 'slerp');
    ctrls.r.show(v === 'conjugate');
    ctrls.t.show(v === 'slerp');
    playBtn.show(v === 'slerp' || v === 'half-angle');
  }
  addReset(gui, () => {
    stop();
    Object.assign(state, initial);
    showControls();
    update();
  });
  showControls();

  const setTheta = (deg: number) => {
    state.theta = Math.round(Math.min(360, Math.max(-360, deg)));
    ctrls.theta.updateDisplay();
    update();
  };
  const setPhi = (deg: number) => {
    state.phi = Math.round(Math.min(360, Math.max(-360, deg)));
    ctrls.phi.updateDisplay();
    update();
  };
  const knobPos = (k: Knob) => (o: number[]) => {
    const ring = k.children[0];
    o[0] = ring.position.x;
    o[1] = ring.position.y;
  };
  const handles: DragHandle[] = [
    {
      // k1: z1 (multiply), z (conjugate), q_t (slerp), q (half-angle)
      pos: knobPos(K.k1),
      drag: (x, y) => {
        const v = state.view;
        if (v === 'multiply') setTheta(dragAngleDeg(state.theta, x, y));
        else if (v === 'conjugate') {
          state.r = Math.round(Math.min(2, Math.max(0.5, Math.hypot(x, y))) * 100) / 100;
          ctrls.r.updateDisplay();
          setTheta(dragAngleDeg(state.theta, x, y));
        } else if (v === 'slerp') {
          state.t = Math.round(tOnSlerpArc(model, x, y) * 100) / 100;
          ctrls.t.updateDisplay();
          update();
        } else setTheta(2 * dragAngleDeg(state.theta / 2, x, y));
      },
      start: () => {
        stop();
        draggingZ = state.view === 'conjugate';
      },
      end: () => {
        draggingZ = false;
        update();
      },
    },
    {
      // k2: z2 (multiply), z* (conjugate), q0 (slerp), −q (half-angle)
      pos: knobPos(K.k2),
      drag: (x, y) => {
        const v = state.view;
        if (v === 'multiply') setPhi(dragAngleDeg(state.phi, x, y));
        else if (v === 'conjugate') setTheta(-dragAngleDeg(-state.theta, x, y));
        else if (v === 'slerp') setTheta(dragAngleDeg(state.theta, x, y));
        else setTheta(2 * (dragAngleDeg(state.theta / 2 + 180, x, y) - 180));
      },
      enabled: () => K.k2.visible,
      start: stop,
    },
    {
      // k3: z1 z2 (multiply: sets φ), q1 (slerp), q p q (half-angle)
      pos: knobPos(K.k3),
      drag: (x, y) => {
        const v = state.view;
        if (v === 'multiply') setPhi(dragAngleDeg(state.theta + state.phi, x, y) - state.theta);
        else if (v === 'slerp') setPhi(dragAngleDeg(state.phi, x, y));
        else setTheta(dragAngleDeg(state.theta, x, y));
      },
      enabled: () => K.k3.visible,
      start: stop,
    },
  ];
  const dragger = createDragger(host, stage, handles, {
    background: (vx, vy) => {
      if (state.view !== 'slerp') return false;
      const t = plot.xAt(vx, vy);
      if (t === null) return false;
      stop();
      state.t = Math.round(t * 100) / 100;
      ctrls.t.updateDisplay();
      update();
      return true;
    },
  });
  update(false);

  return {
    render(renderer: WebGLRenderer, w: number, h: number) {
      stage.fit(w, h);
      plot.setRect(plotRect);
      stage.placeLabels(spots);
      stage.render(renderer, w, h);
    },
    onThemeChange() {
      stage.applyTheme();
      for (const k of Object.values(K)) k.setBackground(stage.colors.background);
    },
    dispose() {
      disposed = true;
      refreshReadout.cancel();
      stop();
      dragger.dispose();
      gui.destroy();
      plot.dispose();
      stage.dispose();
    },
  };
}
