// The "보간" view of `angle-2d` (@slide angle-lerp-setup, angle-range): the naive (1 − t)θ + tφ from
// 30° to 390° spins a whole turn, wrapped into [0°, 360°) it stays put, the shortest way turns
// by Δ in (−180°, 180°]; a plot of the three angles against t beside the circle.
import { Arrow } from '../kit/arrow';
import { fmtAngle } from '../kit/format';
import { ACCENT, PURPLE, RAD, TEAL } from '../kit/constants';
import { aim, type Stroke } from '../kit/2d/shapes';
import { Plot, splitForPlot, type Rect } from '../kit/plot';
import type { Animation } from '../kit/scene';
import { View2D } from '../kit/2d/view';
import { angle2dModel, turns } from './logic';
import { lerpLines, lerpNote } from './text';
import { describeLerp } from './describe';
import type { Figure } from './figure';
import { setProse } from '../kit/tex';
import { tr } from '../../i18n/text';

/** Radii of the three trails. */
const NAIVE = 0.3;
const WRAP = 0.56;
const SHORT = 0.8;
const SAMPLES = 33;

export class LerpView extends View2D<Figure> {
  readonly controls = ['t', 'shortest'];
  private readonly trailNaive: Stroke;
  private readonly trailWrap: Stroke;
  private readonly trailShort: Stroke;
  private readonly wrapArrow: Arrow;
  private readonly shortArrow: Arrow;
  private readonly plot: Plot;
  private readonly plotRect: Rect = { x: 0, y: 0, w: 0, h: 0 };
  private readonly ys = [new Float64Array(SAMPLES), new Float64Array(SAMPLES), new Float64Array(SAMPLES)];
  private plotKey = '';

  constructor(f: Figure) {
    super(f);
    const { kit, stage } = f;
    const u = stage.u;
    this.trailNaive = f.trailStroke(ACCENT);
    this.trailWrap = f.trailStroke(PURPLE);
    this.trailShort = f.trailStroke(TEAL);
    this.wrapArrow = new Arrow(PURPLE, u * 1.8, u * 13);
    this.shortArrow = new Arrow(TEAL, u * 1.8, u * 13);
    this.layer.add(this.trailNaive, this.trailWrap, this.trailShort, this.wrapArrow, this.shortArrow);
    stage.label('wrap', '', PURPLE);
    stage.label('short', '', TEAL);
    this.plot = kit.own(
      new Plot(kit.host.viewport, tr('각도와 t', 'Angle and t'), 't', '', [
        { key: 'naive', color: ACCENT, label: 'lerp (1−t)θ + tφ' },
        { key: 'wrap', color: PURPLE, label: tr('[0°, 360°) 로 감싼 lerp', 'lerp in [0°, 360°)'), dash: '6 3' },
        { key: 'short', color: TEAL, label: tr('짧은 쪽 (−180°, 180°]', 'short way (−180°, 180°]'), dash: '2 3' },
      ]),
    );
  }

  update(): void {
    const { f } = this;
    const m = f.model;
    const { theta, phi, shortest } = f.kit.state;
    f.drawFrame(m.naive);
    f.trail(this.trailNaive, theta, m.naive - theta, NAIVE);
    f.trail(this.trailWrap, m.wrapFrom, m.wrapped - m.wrapFrom, WRAP);
    f.trail(this.trailShort, theta, m.shortest - theta, SHORT);
    this.trailWrap.visible &&= m.wrapChanges;
    this.trailShort.visible &&= shortest;
    point(this.wrapArrow, m.wrapped, 0.82, 0.5);
    point(this.shortArrow, m.shortest, 0.7, 0.45);
    this.wrapArrow.visible = m.wrapChanges; // aim() shows an arrow again: decide after it
    this.shortArrow.visible = shortest;
    f.drawGhosts(true, true);
    f.drawKnobs(true);
    this.labels(theta, phi, shortest);
    this.plot.show(true);
    this.drawPlot();
  }

  private labels(theta: number, phi: number, shortest: boolean): void {
    const { f } = this;
    const m = f.model;
    const stage = f.stage;
    stage.label('theta', `θ = ${fmtAngle(theta)} (t=0)`);
    stage.label('phi', `φ = ${fmtAngle(phi)} (t=1)`);
    stage.label('final', `lerp ${fmtAngle(m.naive)}`, ACCENT);
    stage.label('wrap', `wrap ${fmtAngle(m.wrapped)}`);
    stage.label('short', tr(`짧은 쪽 ${fmtAngle(m.shortest)}`, `short ${fmtAngle(m.shortest)}`));
    stage.showLabel('final', true);
    stage.showLabel('wrap', m.wrapChanges);
    stage.showLabel('short', shortest);
    f.setAt('final', m.naive - 18, 0.66, 0);
    f.setAt('wrap', m.wrapped, 0.82, 6);
    f.setAt('short', m.shortest, 0.7, 6);
  }

  /** The three curves against t, recomputed when θ or φ changed. */
  private drawCurves(): void {
    const state = this.f.kit.state;
    const { ys, plot } = this;
    const key = `${state.theta}|${state.phi}`;
    if (key === this.plotKey) return;
    this.plotKey = key;
    let lo = Infinity;
    let hi = -Infinity;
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
    const wrapTo = this.f.model.wrapTo;
    if (Math.abs(wrapTo - state.phi) > 1 && Math.abs(wrapTo - state.theta) > 1) ticks.push({ value: wrapTo, label: fmtAngle(wrapTo) });
    plot.setY(lo - pad, hi + pad, ticks);
    plot.setSeries('naive', ys[0], SAMPLES);
    plot.setSeries('wrap', ys[1], SAMPLES);
    plot.setSeries('short', ys[2], SAMPLES);
  }

  private drawPlot(): void {
    const m = this.f.model;
    const state = this.f.kit.state;
    this.drawCurves();
    this.plot.setMarker(
      state.t,
      state.shortest ? { naive: m.naive, wrap: m.wrapped, short: m.shortest } : { naive: m.naive, wrap: m.wrapped },
    );
    this.plot.setSeriesVisible('short', state.shortest);
  }

  readout(): void {
    const state = this.f.kit.state;
    const m = this.f.model;
    const [naive, wrapped, shortest] = lerpLines(state, m);
    this.lines.line(0, '', naive);
    this.lines.line(1, '', wrapped);
    this.lines.line(2, '', shortest);
    setProse(this.lines.note, lerpNote(state, m));
  }

  describe(): string {
    return describeLerp(this.f.kit.state, this.f.model);
  }

  hide(): void {
    for (const k of ['final', 'wrap', 'short']) this.f.stage.showLabel(k, false);
    this.plot.show(false);
  }

  play(): Animation {
    const state = this.f.kit.state;
    if (state.t >= 1) state.t = 0;
    const t0 = state.t;
    const seconds = Math.max(0.2, Math.max(1.6, Math.min(4, 1.2 + turns(state.phi - state.theta) * 2)) * (1 - t0));
    return { seconds, frame: (p) => (state.t = Math.round((t0 + (1 - t0) * p) * 1e4) / 1e4) };
  }

  /** The figure's part of a w × h viewport; the plot takes the rest. */
  region(w: number, h: number, out: Rect): void {
    splitForPlot(w, h, out, this.plotRect, 0.4, 270);
    this.plot.setRect(this.plotRect);
  }
}

/** Aims `arrow` at angle `deg`, length r, layer z. */
function point(arrow: Arrow, deg: number, r: number, z: number): void {
  aim(arrow, 0, 0, r * Math.cos(deg * RAD), r * Math.sin(deg * RAD), z);
}
