// Scene `angle-2d`: one angle is a 2D orientation. "결합": the frame turned by θ then by φ lands
// where φ then θ lands (addition commutes). "보간": the naive (1 − t)θ + tφ from 30° to 390°
// spins a whole turn although both are one orientation; wrapped into [0°, 360°) it stays put;
// the shortest way turns by Δ in (−180°, 180°]. Drag the knobs (θ, φ) round and round; t and play.
import type { WebGLRenderer } from 'three';
import type { SceneParams } from './catalog';
import type { SceneHost } from './types';
import { angle2dModel, concatPath, frameAxes, turns, type Angle2DMode, type Angle2DModel } from './logic/angle-2d';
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
  Knob,
  Plot,
  throttled,
  type DragHandle,
  type LabelSpot,
  type Rect,
} from './kit/stage2d';
import { Arrow } from './kit/arrow';
import { ACCENT, AXIS_X, AXIS_Y, GREY, PURPLE } from './kit/colors';
import { createGui, addReset } from './kit/gui';
import { renderTex, texBlock } from './kit/tex';
import { fmt } from './kit/format';

const TEAL = '#1b7c83';
const RAD = Math.PI / 180;
/** Radii of the trails (start radius; growth per turn). */
const TRACK1 = 0.36,
  TRACK2 = 0.7,
  LERP_NAIVE = 0.3,
  LERP_WRAP = 0.56,
  LERP_SHORT = 0.8,
  GROW = 0.07;

export function mount(host: SceneHost, params: SceneParams) {
  const initial = {
    theta: params.theta as number,
    phi: params.phi as number,
    t: params.t as number,
    mode: params.mode as Angle2DMode,
    shortest: params.shortest === true,
  };
  const state = { ...initial };
  const stage = createStage2D(host, { extent: { cx: 0, cy: 0, hw: 1.4, hh: 1.4 }, unitCircle: true });
  const u = stage.u;
  const bg = stage.colors.background;

  // Reference frame (0°), the turned frame (x red, y green), comparison arrows.
  const refX = new Arrow(GREY, u * 1.1, u * 10);
  const refY = new Arrow(GREY, u * 1.1, u * 10);
  const frameX = new Arrow(AXIS_X, u * 2.3, u * 15);
  const frameY = new Arrow(AXIS_Y, u * 2.3, u * 15);
  const wrapArrow = new Arrow(PURPLE, u * 1.8, u * 13);
  const shortArrow = new Arrow(TEAL, u * 1.8, u * 13);
  // Ghost x axes at the intermediate / end angles.
  const ghostA = new Stroke(2, ACCENT, u * 1.4, { dash: [u * 6, u * 5], maxQuads: 24, z: 0.2 });
  const ghostB = new Stroke(2, PURPLE, u * 1.4, { dash: [u * 6, u * 5], maxQuads: 24, z: 0.2 });
  // Trails: concat tracks (θ part orange, φ part purple), lerp spirals.
  const cap = 400;
  const t1a = new Stroke(cap, ACCENT, u * 3, { z: 0.3 });
  const t1b = new Stroke(cap, PURPLE, u * 3, { z: 0.3 });
  const t2a = new Stroke(cap, PURPLE, u * 3, { z: 0.3 });
  const t2b = new Stroke(cap, ACCENT, u * 3, { z: 0.3 });
  const trailNaive = new Stroke(cap, ACCENT, u * 3, { z: 0.3 });
  const trailWrap = new Stroke(cap, PURPLE, u * 3, { z: 0.3 });
  const trailShort = new Stroke(cap, TEAL, u * 3, { z: 0.3 });
  const knobTheta = new Knob(u * 6.5, ACCENT, bg);
  const knobPhi = new Knob(u * 6.5, PURPLE, bg);
  const knobFinal = new Knob(u * 6.5, AXIS_X, bg);
  stage.root.add(
    refX,
    refY,
    frameX,
    frameY,
    wrapArrow,
    shortArrow,
    ghostA,
    ghostB,
    t1a,
    t1b,
    t2a,
    t2b,
    trailNaive,
    trailWrap,
    trailShort,
    knobTheta,
    knobPhi,
    knobFinal,
  );
  aim(refX, 0, 0, 1, 0, 0);
  aim(refY, 0, 0, 0, 1, 0);

  stage.label('ref', '기준 0°', 'var(--scene-muted)');
  stage.label('theta', '', ACCENT);
  stage.label('phi', '', PURPLE);
  stage.label('final', '', ACCENT);
  stage.label('x', 'x', AXIS_X);
  stage.label('y', 'y', AXIS_Y);
  stage.label('wrap', '', PURPLE);
  stage.label('short', '', TEAL);
  stage.label('t1', 'θ 다음 φ', 'var(--scene-muted)');
  stage.label('t2', 'φ 다음 θ', 'var(--scene-muted)');
  // Label order = priority when two would overlap.
  const spots: LabelSpot[] = ['x', 'y', 'final', 'wrap', 'short', 'theta', 'phi', 't1', 't2', 'ref'].map((key) => ({ key, x: 0, y: 0 }));
  const spotOf = new Map(spots.map((sp) => [sp.key, sp]));
  /** Label `key` outside the circle of radius r at angle `deg` (pushed out along that direction). */
  const setAt = (key: string, deg: number, r: number, push = 4) => {
    const sp = spotOf.get(key)!;
    sp.x = sp.ux = r * Math.cos(deg * RAD);
    sp.y = sp.uy = r * Math.sin(deg * RAD);
    sp.push = push;
  };
  setAt('ref', 0, 1.02, 8);

  // The angle against t: naive lerp vs wrapped vs shortest (lerp mode), beside the circle.
  const plot = new Plot(host.viewport, '각도와 t', 't', '', [
    { key: 'naive', color: ACCENT, label: 'lerp (1−t)θ + tφ' },
    { key: 'wrap', color: PURPLE, label: '[0°, 360°) 로 감싼 lerp', dash: '6 3' },
    { key: 'short', color: TEAL, label: '짧은 쪽 (−180°, 180°]', dash: '2 3' },
  ]);
  const plotRect: Rect = { x: 0, y: 0, w: 0, h: 0 };
  let plotKey = '';
  const SAMPLES = 33;
  const ys = [new Float64Array(SAMPLES), new Float64Array(SAMPLES), new Float64Array(SAMPLES)];
  stage.region = (w, h, out) => {
    out.x = 0;
    out.y = 0;
    out.w = w;
    out.h = h;
    if (state.mode !== 'lerp') return;
    splitForPlot(w, h, out, plotRect, 0.4, 270);
  };

  const texA = texBlock(host.readout);
  const texB = texBlock(host.readout);
  const texC = texBlock(host.readout);
  const note = document.createElement('p');
  note.className = 'readout-caption';
  host.readout.append(note);

  let model: Angle2DModel = angle2dModel(state);
  /** Concat play progress s ∈ [0, 2] (2 = done). */
  let s = 2;
  let stopPlay: (() => void) | null = null;
  const refreshReadout = throttled(() => readout(), 90);
  // Label anchors (world), filled by update(), placed in render().

  function drawFrame(deg: number): void {
    const f = frameAxes(deg);
    aim(frameX, 0, 0, f.x[0], f.x[1], 0.6);
    aim(frameY, 0, 0, f.y[0], f.y[1], 0.6);
    setAt('x', deg, 1.0);
    setAt('y', deg + 90, 1.0);
    knobFinal.at(f.x[0], f.x[1]);
  }

  function ghost(stroke: Stroke, deg: number, on: boolean): void {
    stroke.visible = on;
    if (on) stroke.setLine(0, 0, Math.cos(deg * RAD), Math.sin(deg * RAD));
  }

  /** An arc trail from a0 by sweep (degrees) starting at radius r, growing per turn; returns the end radius. */
  function trail(stroke: Stroke, a0: number, sweep: number, r: number): number {
    const r1 = r + GROW * turns(sweep);
    stroke.visible = Math.abs(sweep) > 1e-9;
    if (stroke.visible) stroke.setSpiral(a0 * RAD, (a0 + sweep) * RAD, r, r1, cap - 1);
    return r1;
  }

  let disposed = false;
  function update(save = true): void {
    if (disposed) return;
    model = angle2dModel(state);
    const concat = state.mode === 'concat';
    const { theta, phi } = state;
    t1a.visible = t1b.visible = t2a.visible = t2b.visible = concat;
    trailNaive.visible = trailWrap.visible = trailShort.visible = !concat;
    wrapArrow.visible = !concat && model.wrapChanges;
    shortArrow.visible = !concat && state.shortest;
    knobFinal.visible = concat;
    for (const k of ['t1', 't2']) stage.showLabel(k, concat && phi !== 0);
    stage.showLabel('wrap', !concat && model.wrapChanges);
    stage.showLabel('short', !concat && state.shortest);
    plot.show(!concat);
    if (concat) {
      const [p1] = concatPath(theta, phi, s);
      drawFrame(p1);
      const a = Math.min(1, s),
        b = Math.max(0, s - 1);
      // Track 1: θ then φ. Track 2: φ then θ (hidden when φ = 0: nothing to compare).
      const r1 = trail(t1a, 0, theta * a, TRACK1);
      trail(t1b, theta, phi * b, r1);
      const two = phi !== 0;
      const r2 = two ? trail(t2a, 0, phi * a, TRACK2) : TRACK2;
      if (two) trail(t2b, phi, theta * b, r2);
      else t2a.visible = t2b.visible = false;
      ghost(ghostA, theta, theta % 360 !== 0);
      ghost(ghostB, phi, two);
      knobTheta.at(Math.cos(theta * RAD), Math.sin(theta * RAD));
      knobPhi.visible = two;
      knobPhi.at(Math.cos(phi * RAD), Math.sin(phi * RAD));
      stage.label('theta', `θ = ${fmtAngle(theta)}`);
      stage.label('phi', `φ = ${fmtAngle(phi)}`);
      stage.showLabel('phi', two);
      setAt('theta', theta, 1.0, 10);
      setAt('phi', phi, 1.0, 10);
      stage.showLabel('final', false);
      // Track names where the tracks start, on the far side of their first turn.
      const side = (first: number) => (first >= 0 ? -1 : 1);
      setAt('t1', 12 * side(theta), TRACK1, 0);
      setAt('t2', 8 * side(phi), TRACK2 - 0.06, 0);
    } else {
      drawFrame(model.naive);
      trail(trailNaive, theta, model.naive - theta, LERP_NAIVE);
      trail(trailWrap, model.wrapFrom, model.wrapped - model.wrapFrom, LERP_WRAP);
      trailWrap.visible = trailWrap.visible && model.wrapChanges;
      trail(trailShort, theta, model.shortest - theta, LERP_SHORT);
      trailShort.visible = trailShort.visible && state.shortest;
      aim(wrapArrow, 0, 0, 0.82 * Math.cos(model.wrapped * RAD), 0.82 * Math.sin(model.wrapped * RAD), 0.5);
      aim(shortArrow, 0, 0, 0.7 * Math.cos(model.shortest * RAD), 0.7 * Math.sin(model.shortest * RAD), 0.45);
      // aim() shows an arrow again: decide visibility after it.
      wrapArrow.visible = model.wrapChanges;
      shortArrow.visible = state.shortest;
      ghost(ghostA, theta, true);
      ghost(ghostB, phi, true);
      knobTheta.at(Math.cos(theta * RAD), Math.sin(theta * RAD));
      knobPhi.visible = true;
      knobPhi.at(Math.cos(phi * RAD), Math.sin(phi * RAD));
      stage.label('theta', `θ = ${fmtAngle(theta)} (t=0)`);
      stage.label('phi', `φ = ${fmtAngle(phi)} (t=1)`);
      stage.showLabel('phi', true);
      setAt('theta', theta, 1.0, 10);
      setAt('phi', phi, 1.0, 10);
      stage.showLabel('final', true);
      stage.label('final', `lerp ${fmtAngle(model.naive)}`);
      setAt('final', model.naive - 18, 0.66, 0);
      stage.label('wrap', `wrap ${fmtAngle(model.wrapped)}`);
      setAt('wrap', model.wrapped, 0.82, 6);
      stage.label('short', `짧은 쪽 ${fmtAngle(model.shortest)}`);
      setAt('short', model.shortest, 0.7, 6);
      updatePlot();
    }
    refreshReadout();
    if (save) host.saveState({ theta: state.theta, phi: state.phi, t: state.t, mode: state.mode, shortest: state.shortest });
    host.requestRender();
  }

  function updatePlot(): void {
    const key = `${state.theta}|${state.phi}`;
    if (key !== plotKey) {
      plotKey = key;
      let lo = Infinity,
        hi = -Infinity;
      for (let k = 0; k < SAMPLES; k++) {
        const mk = angle2dModel({ ...state, t: k / (SAMPLES - 1) });
        ys[0][k] = mk.naive;
        ys[1][k] = mk.wrapped;
        ys[2][k] = mk.shortest;
        lo = Math.min(lo, mk.naive, mk.wrapped, mk.shortest);
        hi = Math.max(hi, mk.naive, mk.wrapped, mk.shortest);
      }
      const pad = Math.max(10, (hi - lo) * 0.06);
      const ticks = [
        { value: state.phi, label: fmtAngle(state.phi) },
        { value: state.theta, label: fmtAngle(state.theta) },
      ];
      if (Math.abs(model.wrapTo - state.phi) > 1 && Math.abs(model.wrapTo - state.theta) > 1)
        ticks.push({ value: model.wrapTo, label: fmtAngle(model.wrapTo) });
      plot.setY(lo - pad, hi + pad, ticks);
      plot.setSeries('naive', ys[0], SAMPLES);
      plot.setSeries('wrap', ys[1], SAMPLES);
      plot.setSeries('short', ys[2], SAMPLES);
    }
    plot.setMarker(
      state.t,
      state.shortest ? { naive: model.naive, wrap: model.wrapped, short: model.shortest } : { naive: model.naive, wrap: model.wrapped },
    );
    plot.setSeriesVisible('short', state.shortest);
  }

  function readout(): void {
    const { theta, phi, t } = state;
    if (state.mode === 'concat') {
      const wrapNote = (d: number) => (d >= 360 || d < 0 ? ` \\equiv ${texAngle(model.concatWrapped)}` : '');
      renderTex(
        texA,
        `\\theta + \\phi = ${texAngle(theta)} + ${texAngle(phi)} = ${texAngle(model.thetaThenPhi)}${wrapNote(model.thetaThenPhi)}`,
      );
      renderTex(texB, `\\phi + \\theta = ${texAngle(phi)} + ${texAngle(theta)} = ${texAngle(model.phiThenTheta)}`);
      texC.parentElement!.hidden = true;
      note.textContent =
        phi === 0
          ? '좌표계 전체가 기준(회색)에서 θ 만큼 돌아갑니다. 원 위의 손잡이를 끌어 θ 를 바꿔 보세요.'
          : '안쪽 호: θ 다음 φ, 바깥 호: φ 다음 θ. 두 순서가 같은 자리에 옵니다 (2D 회전은 교환 법칙 성립). 손잡이: θ(주황), φ(보라), 끝 프레임(빨강).';
    } else {
      renderTex(
        texA,
        `(1-t)\\theta + t\\phi = ${fmt(1 - t, 2)}\\cdot ${texAngle(theta)} + ${fmt(t, 2)}\\cdot ${texAngle(phi)} = \\color{${ACCENT}}{${texAngle(model.naive)}}`,
      );
      if (model.wrapChanges) {
        renderTex(
          texB,
          `[0^\\circ, 360^\\circ)\\text{: } ${texAngle(model.wrapFrom)} \\to ${texAngle(model.wrapTo)},\\ \\text{lerp} = \\color{${PURPLE}}{${texAngle(model.wrapped)}}`,
        );
      } else
        renderTex(texB, `\\theta, \\phi \\in [0^\\circ, 360^\\circ) \\Rightarrow \\text{wrap} = \\text{lerp} = ${texAngle(model.wrapped)}`);
      texC.parentElement!.hidden = !state.shortest;
      if (state.shortest)
        renderTex(
          texC,
          `\\theta + t\\Delta,\\ \\Delta = ${texAngle(model.delta)} \\in (-180^\\circ, 180^\\circ] \\Rightarrow \\color{${TEAL}}{${texAngle(model.shortest)}}`,
        );
      note.textContent =
        model.sameOrientation && Math.abs(phi - theta) > 1e-9
          ? `${fmtAngle(theta)} 와 ${fmtAngle(phi)} 는 같은 orientation 인데, lerp 는 ${fmtAngle(Math.abs(phi - theta))} 를 돕니다 (재생해 보세요).`
          : Math.abs(model.wrapTo - model.wrapFrom) > 180
            ? `[0°, 360°) 로 감싸도 먼 쪽(${fmtAngle(Math.abs(model.wrapTo - model.wrapFrom))})으로 돕니다. 차이를 (−180°, 180°] 로 맞추면 짧은 쪽 ${fmtAngle(Math.abs(model.delta))}.`
            : 't 를 끌거나 재생: 프레임이 θ 에서 φ 로 돕니다. 손잡이로 θ, φ 를 바꿀 수 있습니다.';
    }
  }

  // Controls.
  const gui = createGui(host);
  const ctrls = {
    mode: gui
      .add(state, 'mode', { '결합: θ 다음 φ': 'concat', '보간: lerp': 'lerp' })
      .name('보기')
      .onChange(() => {
        stop();
        s = 2;
        showControls();
        update();
      }),
    theta: gui
      .add(state, 'theta', -720, 720, 1)
      .name('θ (°)')
      .onChange(() => update()),
    phi: gui
      .add(state, 'phi', -720, 720, 1)
      .name('φ (°)')
      .onChange(() => update()),
    t: gui
      .add(state, 't', 0, 1, 0.01)
      .name('t')
      .onChange(() => update()),
    shortest: gui
      .add(state, 'shortest')
      .name('짧은 쪽 보간도')
      .onChange(() => update()),
  };
  const actions = {
    play: () => {
      if (stopPlay) {
        stop();
        return;
      }
      const concat = state.mode === 'concat';
      if (!concat && state.t >= 1) state.t = 0;
      const t0 = concat ? 0 : state.t;
      const dur = concat ? 2.4 : Math.max(1.6, Math.min(4, 1.2 + turns(state.phi - state.theta) * 2)) * (1 - t0);
      playBtn.name('■ 정지');
      stopPlay = playFor(
        host,
        Math.max(0.2, dur),
        (p) => {
          if (concat) s = 2 * p;
          else state.t = Math.round((t0 + (1 - t0) * p) * 1e4) / 1e4;
          ctrls.t.updateDisplay();
          update(false);
        },
        () => {
          stopPlay = null;
          playBtn.name('▶ 재생');
          s = 2;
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
    const lerp = state.mode === 'lerp';
    ctrls.t.show(lerp);
    ctrls.shortest.show(lerp);
  }
  addReset(gui, () => {
    stop();
    Object.assign(state, initial);
    s = 2;
    showControls();
    update();
  });
  showControls();

  // Direct manipulation: θ and φ knobs (accumulating turns), the end frame's x tip (sets φ in concat).
  const handles: DragHandle[] = [
    {
      pos: (o) => {
        o[0] = Math.cos(state.theta * RAD);
        o[1] = Math.sin(state.theta * RAD);
      },
      drag: (x, y) => {
        state.theta = Math.round(dragAngleDeg(state.theta, x, y, -720, 720));
        ctrls.theta.updateDisplay();
        update();
      },
      start: stop,
    },
    {
      pos: (o) => {
        o[0] = Math.cos(state.phi * RAD);
        o[1] = Math.sin(state.phi * RAD);
      },
      enabled: () => state.mode === 'lerp' || state.phi !== 0,
      drag: (x, y) => {
        state.phi = Math.round(dragAngleDeg(state.phi, x, y, -720, 720));
        ctrls.phi.updateDisplay();
        update();
      },
      start: stop,
    },
    {
      pos: (o) => {
        o[0] = Math.cos(model.thetaThenPhi * RAD);
        o[1] = Math.sin(model.thetaThenPhi * RAD);
      },
      enabled: () => state.mode === 'concat',
      drag: (x, y) => {
        const total = dragAngleDeg(model.thetaThenPhi, x, y);
        state.phi = Math.round(Math.min(720, Math.max(-720, total - state.theta)));
        ctrls.phi.updateDisplay();
        update();
      },
      start: stop,
    },
  ];
  const dragger = createDragger(host, stage, handles);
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
      for (const k of [knobTheta, knobPhi, knobFinal]) k.setBackground(stage.colors.background);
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
