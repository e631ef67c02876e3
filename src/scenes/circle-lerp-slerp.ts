// Scene `circle-lerp-slerp`: the slides' two frames, M0 at −45° (red) and M1 at 90° (blue).
// lerp: (1 − t)M0 + tM1 shrinks the basis (live lengths and the angle between the axes);
// chord: the chord between the x axes cut into n equal parts gives unequal angles;
// slerp: the arc cut into n equal angles; steps: M = M1 M0⁻¹, θ = atan2(M10, M00), M_tθ M0.
// A plot beside the circle: |x_t| against t (lerp) or the angle turned against t (chord vs slerp).
// Drag the frames' x tips (their angles), the orange point (t), or along the plot.
import type { WebGLRenderer } from 'three';
import type { SceneParams } from './catalog';
import type { SceneHost } from './types';
import { circleModel, tOnArc, tOnChord, type CircleMode, type CircleModel } from './logic/circle-lerp-slerp';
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
  Sector,
  Dot,
  Knob,
  Plot,
  throttled,
  type DragHandle,
  type LabelSpot,
  type Rect,
} from './kit/stage2d';
import { Arrow } from './kit/arrow';
import { ACCENT, AXIS_X, AXIS_Z, GREY, PURPLE } from './kit/constants';
import { addReset, createGui } from './kit/gui';
import { texLines } from './kit/tex';
import { fmt, texMatrix } from './kit/format';
import type { Mat2 } from '../math';

const RAD = Math.PI / 180;
const MAX_N = 12;
const SAMPLES = 65;
const COL0 = AXIS_X; // M0, "빨간 축"
const COL1 = AXIS_Z; // M1, "파란 축"

export function mount(host: SceneHost, params: SceneParams) {
  const initial = {
    t: params.t as number,
    n: params.n as number,
    mode: params.mode as CircleMode,
    a0: params.a0 as number,
    a1: params.a1 as number,
    printed: false,
  };
  const state = { ...initial };
  const stage = createStage2D(host, { extent: { cx: 0, cy: 0, hw: 1.22, hh: 1.22 }, unitCircle: true, margin: 16 });
  const u = stage.u;
  const bg = stage.colors.background;

  const x0 = new Arrow(COL0, u * 2.2, u * 14),
    y0 = new Arrow(COL0, u * 1.4, u * 11);
  const x1 = new Arrow(COL1, u * 2.2, u * 14),
    y1 = new Arrow(COL1, u * 1.4, u * 11);
  const xt = new Arrow(ACCENT, u * 2.4, u * 14),
    yt = new Arrow(ACCENT, u * 1.6, u * 12);
  const ghost = new Arrow(GREY, u * 1.4, u * 11);
  const chordX = new Stroke(2, GREY, u * 1.5, { z: 0.1 });
  const chordY = new Stroke(2, GREY, u * 1.2, { dash: [u * 5, u * 4], maxQuads: 80, z: 0.1 });
  const shortfall = new Stroke(2, ACCENT, u * 1.3, { dash: [u * 4, u * 4], maxQuads: 40, z: 0.15 });
  const rightAngle = new Stroke(3, ACCENT, u * 1.3, { z: 0.55 });
  const rays = new Stroke(2 * (MAX_N + 1), GREY, u * 1.1, { z: 0.05 });
  const ghostRays = new Stroke(2 * (MAX_N + 1), GREY, u * 1, { dash: [u * 4, u * 4], maxQuads: 40 * (MAX_N + 1), z: 0.04 });
  const arcTheta = new Stroke(200, GREY, u * 1.4, { dash: [u * 5, u * 4], maxQuads: 300, z: 0.1 });
  const arcT = new Stroke(200, ACCENT, u * 3.2, { z: 0.3 });
  const arcPrinted = new Stroke(200, GREY, u * 2, { dash: [u * 3, u * 4], maxQuads: 300, z: 0.3 });
  const sectors = Array.from({ length: MAX_N }, (_, k) => new Sector(48, k % 2 ? ACCENT : PURPLE, 0.14));
  const ticks = Array.from({ length: MAX_N + 1 }, () => new Dot(u * 3.2, GREY, 0.5));
  const onCircle = new Dot(u * 4, ACCENT, 0.7);
  const knob0 = new Knob(u * 6.5, COL0, bg);
  const knob1 = new Knob(u * 6.5, COL1, bg);
  const knobT = new Knob(u * 6.5, ACCENT, bg, 0.9);
  stage.root.add(
    x0,
    y0,
    x1,
    y1,
    xt,
    yt,
    ghost,
    chordX,
    chordY,
    shortfall,
    rightAngle,
    rays,
    ghostRays,
    arcTheta,
    arcT,
    arcPrinted,
    ...sectors,
    ...ticks,
    onCircle,
    knob0,
    knob1,
    knobT,
  );

  const labelKeys = [
    'xt',
    'yt',
    'x0',
    'x1',
    'y0',
    'y1',
    'ang',
    'ttheta',
    'theta',
    'printed',
    ...Array.from({ length: MAX_N }, (_, k) => `p${k}`),
  ];
  for (const k of labelKeys) stage.label(k, '');
  const spots: LabelSpot[] = labelKeys.map((key) => ({ key, x: 0, y: 0 }));
  const spot = (key: string) => spots[labelKeys.indexOf(key)];
  /** Label `key` beyond (x, y) along its direction. */
  const tip = (key: string, x: number, y: number, push = 6) => {
    const s = spot(key);
    s.x = s.ux = x;
    s.y = s.uy = y;
    s.push = push;
  };
  const centre = (key: string, x: number, y: number) => {
    const s = spot(key);
    s.x = x;
    s.y = y;
    s.push = undefined;
  };

  const plot = new Plot(host.viewport, '', 't', '', [
    { key: 'a', color: ACCENT, label: '' },
    { key: 'b', color: PURPLE, label: '', dash: '5 3' },
  ]);
  const plotRect: Rect = { x: 0, y: 0, w: 0, h: 0 };
  let plotMode = '';
  stage.region = (w, h, out) => {
    const side = state.mode !== 'steps';
    if (!side) {
      out.x = 0;
      out.y = 0;
      out.w = w;
      out.h = h;
      return;
    }
    splitForPlot(w, h, out, plotRect);
  };

  // Readout: three formula lines with captions, and a note.
  const { line, note } = texLines(host.readout, 3);

  let model: CircleModel = circleModel(state);
  let stopPlay: (() => void) | null = null;
  const refreshReadout = throttled(() => readout(model), 90);
  const ys = new Float64Array(SAMPLES),
    ys2 = new Float64Array(SAMPLES);

  const frame = (ax: Arrow, ay: Arrow | null, m: Mat2, z: number, len = 1) => {
    aim(ax, 0, 0, m[0] * len, m[2] * len, z);
    if (ay) aim(ay, 0, 0, m[1] * len, m[3] * len, z - 0.02);
  };

  let disposed = false;
  function update(save = true): void {
    if (disposed) return;
    const m = (model = circleModel(state));
    const mode = state.mode;
    const n = Math.round(state.n);
    const lerp = mode === 'lerp',
      chord = mode === 'chord',
      slerp = mode === 'slerp',
      steps = mode === 'steps';
    frame(x0, y0, m.m0, 0.45);
    frame(x1, y1, m.m1, 0.45);
    knob0.at(m.m0[0], m.m0[2]);
    knob1.at(m.m1[0], m.m1[2]);
    tip('x0', m.m0[0], m.m0[2]);
    tip('x1', m.m1[0], m.m1[2]);
    tip('y0', m.m0[1], m.m0[3]);
    tip('y1', m.m1[1], m.m1[3]);
    stage.label('x0', lerp || steps ? 'x₀' : 'x₀ (M₀)', COL0);
    stage.label('x1', lerp || steps ? 'x₁' : 'x₁ (M₁)', COL1);
    stage.label('y0', 'y₀', COL0);
    stage.label('y1', 'y₁', COL1);
    stage.showLabel('y0', lerp || steps);
    stage.showLabel('y1', lerp || steps);

    // The chord between the x tips (lerp and chord), and between the y tips (lerp).
    chordX.visible = lerp || chord || slerp;
    chordX.setLine(m.m0[0], m.m0[2], m.m1[0], m.m1[2]);
    chordX.material.opacity = slerp ? 0.5 : 1;
    chordX.material.transparent = slerp;
    chordY.visible = lerp;
    chordY.setLine(m.m0[1], m.m0[3], m.m1[1], m.m1[3]);

    // lerp: the shrunken basis x_t, y_t with their lengths and the angle between them.
    rightAngle.visible = lerp && !m.collapsed;
    shortfall.visible = (lerp || chord) && !m.collapsed;
    frame(xt, yt, m.mt, 0.6);
    if (!m.collapsed) {
      const ux = m.xt[0] / m.lenX,
        uy = m.xt[1] / m.lenX,
        vx = m.yt[0] / m.lenY,
        vy = m.yt[1] / m.lenY;
      const r = Math.min(0.12, m.lenX * 0.4);
      rightAngle.setPoints([ux * r, uy * r, ux * r + vx * r, uy * r + vy * r, vx * r, vy * r], 3);
      shortfall.setLine(m.xt[0], m.xt[1], ux, uy);
    }
    stage.label('xt', lerp ? `|x_t| = ${fmt(m.lenX, 3)}` : `lerp t=${fmt(state.t, 2)}`, ACCENT);
    stage.label('yt', `|y_t| = ${fmt(m.lenY, 3)}`, ACCENT);
    stage.label('ang', `${fmtAngle(m.angleXY)}`, ACCENT);
    tip('xt', m.xt[0], m.xt[1], 4);
    tip('yt', m.yt[0], m.yt[1], 4);
    const bis = m.dirX + 45;
    centre('ang', 0.27 * Math.cos(bis * RAD), 0.27 * Math.sin(bis * RAD));
    stage.showLabel('xt', (lerp || chord) && !m.collapsed);
    stage.showLabel('yt', lerp && !m.collapsed);
    stage.showLabel('ang', lerp && !m.collapsed);

    // chord / slerp: n parts, their rays to the circle, shaded sectors and angle labels.
    const parts = chord ? m.chordParts : m.arcParts;
    const pts = chord ? m.chord : m.arc;
    const showParts = chord || slerp;
    rays.visible = ghostRays.visible = showParts;
    const seg: number[] = [];
    const gseg: number[] = [];
    for (let k = 0; k <= MAX_N; k++) {
      const on = showParts && k <= n;
      ticks[k].visible = on;
      if (!on) continue;
      const p = pts[k];
      const len = Math.hypot(p[0], p[1]);
      ticks[k].at(p[0], p[1]);
      if (len > 1e-9) seg.push(0, 0, p[0] / len, p[1] / len);
      const g = slerp ? m.chord[k] : m.arc[k];
      const gl = Math.hypot(g[0], g[1]);
      if (gl > 1e-9) gseg.push(0, 0, g[0] / gl, g[1] / gl);
    }
    rays.setSegments(seg, seg.length / 4);
    ghostRays.setSegments(gseg, gseg.length / 4);
    let acc = state.a0;
    for (let k = 0; k < MAX_N; k++) {
      const on = showParts && k < n;
      sectors[k].visible = on;
      stage.showLabel(`p${k}`, on && Math.abs(parts[k] ?? 0) > 1e-6);
      if (!on) continue;
      const a = acc,
        b = acc + parts[k];
      acc = b;
      sectors[k].set(0, 0, 0, 0.98, a * RAD, b * RAD);
      const mid = ((a + b) / 2) * RAD;
      const rl = n > 6 ? 1.12 : 0.7;
      stage.label(`p${k}`, fmtAngle(parts[k]), k % 2 ? ACCENT : PURPLE);
      centre(`p${k}`, rl * Math.cos(mid), rl * Math.sin(mid));
    }

    // The point at t: on the chord (normalized onto the circle) or on the arc.
    const turnT = chord || lerp ? m.chordTurn : m.slerpTurn;
    const dirT = (state.a0 + turnT) * RAD;
    onCircle.visible = chord || slerp;
    onCircle.at(Math.cos(dirT), Math.sin(dirT));
    if (chord) knobT.at(m.xt[0], m.xt[1]);
    else if (lerp) knobT.at(m.xt[0], m.xt[1]);
    else knobT.at(m.slerp[0], m.slerp[2]);
    knobT.visible = !(m.collapsed && (lerp || chord));

    // steps: the angle θ, the part tθ, the result frame M_tθ M0 (and the printed formula's).
    arcTheta.visible = steps || slerp;
    arcTheta.setArc(0, 0, steps ? 0.42 : 1.0, state.a0 * RAD, (state.a0 + m.theta) * RAD, 199);
    arcT.visible = steps || slerp;
    arcT.setArc(0, 0, steps ? 0.42 : 1.0, state.a0 * RAD, (state.a0 + state.t * m.theta) * RAD, 199);
    arcPrinted.visible = steps && state.printed;
    const wrongTurn = state.t * m.thetaPrinted;
    arcPrinted.setArc(0, 0, 0.3, state.a0 * RAD, (state.a0 + wrongTurn) * RAD, 199);
    aim(ghost, 0, 0, Math.cos((state.a0 + wrongTurn) * RAD), Math.sin((state.a0 + wrongTurn) * RAD), 0.35);
    if (steps || slerp) {
      frame(xt, yt, steps ? m.result : m.slerp, 0.6);
      stage.label('xt', steps ? 'M_tθ M₀' : `slerp t=${fmt(state.t, 2)}`, ACCENT);
      tip('xt', steps ? m.result[0] : m.slerp[0], steps ? m.result[2] : m.slerp[2], 4);
      stage.showLabel('xt', true);
    }
    stage.label('theta', `θ = ${fmtAngle(m.theta)}`, 'var(--scene-muted)');
    stage.label('ttheta', `tθ = ${fmtAngle(state.t * m.theta)}`, ACCENT);
    const aTheta = (state.a0 + m.theta * 0.85) * RAD,
      aT = (state.a0 + (state.t * m.theta) / 2) * RAD;
    centre('theta', 0.56 * Math.cos(aTheta), 0.56 * Math.sin(aTheta));
    centre('ttheta', 0.26 * Math.cos(aT), 0.26 * Math.sin(aT));
    stage.showLabel('theta', steps && Math.abs(m.theta) > 1e-9);
    stage.showLabel('ttheta', steps && Math.abs(state.t * m.theta) > 1e-9);
    stage.label('printed', `인쇄된 식: ${fmtAngle(m.thetaPrinted)}`, 'var(--scene-muted)');
    const wd = (state.a0 + wrongTurn) * RAD;
    tip('printed', Math.cos(wd), Math.sin(wd), 6);
    stage.showLabel('printed', steps && state.printed);
    // Arrows: aim() above shows them (hides zero-length ones); now keep only this mode's.
    y0.visible = y1.visible = lerp || steps;
    xt.visible = xt.visible && (lerp || chord || slerp || steps);
    yt.visible = yt.visible && (lerp || steps);
    ghost.visible = steps && state.printed;

    updatePlot(m);
    refreshReadout();
    if (save) host.saveState({ t: state.t, n: state.n, mode: state.mode, a0: state.a0, a1: state.a1 });
    host.requestRender();
  }

  function updatePlot(m: CircleModel): void {
    const mode = state.mode;
    plot.show(mode !== 'steps');
    if (mode === 'steps') return;
    const key = `${mode}|${state.a0}|${state.a1}`;
    if (key !== plotMode) {
      plotMode = key;
      if (mode === 'lerp') {
        plot.setTitle('축 길이 |x_t| 와 t');
        for (let k = 0; k < SAMPLES; k++) {
          const mk = circleModel({ ...state, t: k / (SAMPLES - 1) });
          ys[k] = mk.lenX;
          ys2[k] = 1;
        }
        plot.setY(0, 1.05, [
          { value: 1, label: '1' },
          { value: 0.5, label: '0.5' },
          { value: 0, label: '0' },
        ]);
        plot.setSeries('a', ys, SAMPLES);
        plot.setSeries('b', ys2, SAMPLES);
        plot.setLegend('a', 'lerp: |x_t| (줄어듦)');
        plot.setLegend('b', 'slerp: 늘 1');
      } else {
        plot.setTitle('M₀ 에서 돈 각도와 t');
        for (let k = 0; k < SAMPLES; k++) {
          const mk = circleModel({ ...state, t: k / (SAMPLES - 1) });
          ys[k] = mk.chordTurn;
          ys2[k] = mk.slerpTurn;
        }
        const lo = Math.min(0, m.theta),
          hi = Math.max(0, m.theta);
        plot.setY(lo, hi === lo ? lo + 1 : hi, [
          { value: m.theta, label: fmtAngle(m.theta) },
          { value: m.theta / 2, label: fmtAngle(m.theta / 2) },
          { value: 0, label: '0°' },
        ]);
        plot.setSeries('a', ys, SAMPLES);
        plot.setSeries('b', ys2, SAMPLES);
        plot.setLegend('a', '현(lerp) 정규화: 가운데 빠름');
        plot.setLegend('b', 'slerp: 등속 (직선)');
      }
    }
    plot.setMarker(state.t, mode === 'lerp' ? { a: m.lenX, b: 1 } : { a: m.chordTurn, b: m.slerpTurn });
  }

  function readout(m: CircleModel): void {
    const mode = state.mode;
    const list = (a: readonly number[]) => a.map((d) => texAngle(d)).join(',\\ ');
    const same = Math.abs(m.theta) < 1e-9;
    if (mode === 'lerp') {
      line(0, '', `M_t = (1-t)M_0 + tM_1 = ${texMatrix(m.mt, 2, 3)}`);
      line(1, '', `|x_t| = |y_t| = ${fmt(m.lenX, 3)},\\quad \\angle(x_t, y_t) = ${texAngle(m.angleXY)}`);
      line(2, '', null);
      note.textContent = m.collapsed
        ? 'M_t = 0: 정반대 프레임의 중간에서 축이 사라집니다 (회전 행렬이 아님).'
        : m.lenX < 1 - 1e-9
          ? `basis 가 ${fmt(m.lenX, 2)} 로 짧아져 회전 행렬이 아닙니다. 2D 에서는 두 축이 계속 직각(회전 × 크기)이고 길이만 줄어듭니다.`
          : same
            ? '두 프레임이 같습니다.'
            : 't = 0 또는 1: 원래 프레임. t 를 끌거나 재생해 보세요.';
    } else if (mode === 'chord' || mode === 'slerp') {
      const n = Math.round(state.n);
      line(0, `현(chord)을 ${n} 등분한 각도`, `${list(m.chordParts)}`);
      line(1, `호(arc)를 slerp 로 ${n} 등분한 각도`, `${list(m.arcParts)}\\ \\ (${texAngle(m.theta)} / ${n})`);
      line(2, '', null);
      note.textContent = same
        ? '두 프레임이 같아 나눌 각도가 없습니다.'
        : m.opposite
          ? '정반대 프레임: 현이 원점을 지나 가운데 각도가 180° 로 튑니다. slerp 의 방향도 정해지지 않습니다.'
          : mode === 'chord'
            ? '길이는 같게 나눴지만 각도는 가운데가 크고 양 끝이 작습니다. (n 을 바꿔 보세요)'
            : '호를 나누면 각도가 모두 같습니다: 일정한 각속도. (점선: 현을 나눈 경우)';
    } else {
      line(0, '① 곱셈 M = M₁M₀⁻¹ (M₀⁻¹ = M₀ᵀ)', `M = M_1 M_0^T = ${texMatrix(m.diff, 2, 3)}`);
      line(
        1,
        '② 각도 θ = atan2(M₁₀, M₀₀)',
        `\\theta = \\operatorname{atan2}(${fmt(m.diff[2], 3)}, ${fmt(m.diff[0], 3)}) = ${texAngle(m.theta)}`,
      );
      line(2, `③ t = ${fmt(state.t, 2)}: M_tθ M₀`, `M_{${texAngle(state.t * m.theta)}}M_0 = ${texMatrix(m.result, 2, 3)}`);
      note.textContent = m.opposite
        ? 'θ = ±180°: 두 방향이 똑같이 짧아 atan2 가 한쪽을 고릅니다.'
        : `인쇄된 atan2(M01, M00) 는 ${fmtAngle(m.thetaPrinted)} (반대 방향): M01 = −sin θ.`;
    }
  }

  // Controls.
  const gui = createGui(host);
  const ctrls = {
    mode: gui
      .add(state, 'mode', { '행렬 lerp': 'lerp', '현 나누기 (lerp)': 'chord', '호 나누기 (slerp)': 'slerp', 'slerp 단계': 'steps' })
      .name('보기')
      .onChange(() => {
        plotMode = '';
        showControls();
        update();
      }),
    t: gui
      .add(state, 't', 0, 1, 0.01)
      .name('t')
      .onChange(() => update()),
    n: gui
      .add(state, 'n', 2, MAX_N, 1)
      .name('n (등분)')
      .onChange(() => update()),
    a0: gui
      .add(state, 'a0', -180, 180, 1)
      .name('M₀ 각도 (°)')
      .onChange(() => {
        plotMode = '';
        update();
      }),
    a1: gui
      .add(state, 'a1', -180, 180, 1)
      .name('M₁ 각도 (°)')
      .onChange(() => {
        plotMode = '';
        update();
      }),
    printed: gui
      .add(state, 'printed')
      .name('인쇄된 atan2 보기')
      .onChange(() => update()),
  };
  const actions = {
    play: () => {
      if (stopPlay) {
        stop();
        return;
      }
      if (state.t >= 1) state.t = 0;
      const t0 = state.t;
      playBtn.name('■ 정지');
      stopPlay = playFor(
        host,
        Math.max(0.3, 2.6 * (1 - t0)),
        (p) => {
          state.t = Math.round((t0 + (1 - t0) * p) * 1e4) / 1e4;
          ctrls.t.updateDisplay();
          update(false);
        },
        () => {
          stopPlay = null;
          playBtn.name('▶ 재생');
          update();
        },
      );
    },
  };
  const playBtn = gui.add(actions, 'play').name('▶ 재생');
  function stop(): void {
    stopPlay?.();
    stopPlay = null;
  }
  function showControls(): void {
    const parts = state.mode === 'chord' || state.mode === 'slerp';
    ctrls.n.show(parts);
    ctrls.printed.show(state.mode === 'steps');
  }
  addReset(gui, () => {
    stop();
    Object.assign(state, initial);
    plotMode = '';
    showControls();
    update();
  });
  showControls();

  const setT = (t: number) => {
    state.t = Math.round(t * 100) / 100;
    ctrls.t.updateDisplay();
    update();
  };
  const handles: DragHandle[] = [
    {
      pos: (o) => {
        o[0] = model.mt[0];
        o[1] = model.mt[2];
      },
      enabled: () => state.mode === 'lerp' || state.mode === 'chord',
      drag: (x, y) => setT(tOnChord(model, x, y)),
      start: stop,
    },
    {
      pos: (o) => {
        o[0] = state.mode === 'steps' ? model.result[0] : model.slerp[0];
        o[1] = state.mode === 'steps' ? model.result[2] : model.slerp[2];
      },
      enabled: () => state.mode === 'slerp' || state.mode === 'steps',
      drag: (x, y) => setT(tOnArc(model, x, y)),
      start: stop,
    },
    {
      pos: (o) => {
        o[0] = model.m0[0];
        o[1] = model.m0[2];
      },
      drag: (x, y) => {
        state.a0 = Math.round(dragAngleDeg(state.a0, x, y, -180, 180));
        plotMode = '';
        ctrls.a0.updateDisplay();
        update();
      },
      start: stop,
    },
    {
      pos: (o) => {
        o[0] = model.m1[0];
        o[1] = model.m1[2];
      },
      drag: (x, y) => {
        state.a1 = Math.round(dragAngleDeg(state.a1, x, y, -180, 180));
        plotMode = '';
        ctrls.a1.updateDisplay();
        update();
      },
      start: stop,
    },
  ];
  const dragger = createDragger(host, stage, handles, {
    background: (vx, vy) => {
      if (state.mode === 'steps') return false;
      const t = plot.xAt(vx, vy);
      if (t === null) return false;
      stop();
      setT(t);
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
      for (const k of [knob0, knob1, knobT]) k.setBackground(stage.colors.background);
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
