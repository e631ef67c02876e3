// The "slerp 구성" view of `complex-plane` (@slide complex-slerp-angle, complex-slerp-basis):
// q₀ = e^{iθ}, q₁ = e^{iφ}, α = acos(q₀·q₁), the unit q₁′ ⟂ q₀ (Gram–Schmidt: q₁ minus its
// projection on q₀), q_t = cos(tα) q₀ + sin(tα) q₁′ as a parallelogram, against the normalized lerp
// on the chord; a plot of the angle turned against t beside the circle. Drag q_t (t), q₀ (θ), q₁
// (φ) or along the plot (t).
import type { Arrow } from '../kit/arrow';
import type { Dot, Knob, Stroke } from '../kit/2d/shapes';
import { angleValue, dragAngleDeg, stepKey, type DragHandle } from '../kit/2d/drag';
import { Plot, splitForPlot, type Rect } from '../kit/plot';
import { ACCENT, GREY, PURPLE, RAD, TEAL } from '../kit/constants';
import { fmt, fmtAngle } from '../kit/format';
import type { Animation } from '../kit/scene';
import { View2D } from '../kit/2d/view';
import { turnCurves, tOnSlerpArc } from './logic';
import type { Figure } from './figure';
import { slerpText } from './text';
import { setProse } from '../kit/tex';
import { describeSlerp } from './describe';
import { tr } from '../../i18n/text';

const SAMPLES = 65;

export class SlerpView extends View2D<Figure> {
  readonly controls = ['phi', 't'];
  readonly handles: readonly DragHandle[];
  /** q_t, q₀, q₁, the normalized lerp, q₁′. */
  private readonly arrows: readonly [Arrow, Arrow, Arrow, Arrow, Arrow];
  /** The path of q_t (arc of tα) and the α arc. */
  private readonly path: Stroke;
  private readonly alphaArc: Stroke;
  /** Dashed: q₁ to its projection on q₀, chord point to normalized lerp, the parallelogram's two sides. */
  private readonly rest: Stroke;
  private readonly toNlerp: Stroke;
  private readonly side0: Stroke;
  private readonly side1: Stroke;
  private readonly chord: Stroke;
  private readonly projDot: Dot;
  private readonly chordDot: Dot;
  private readonly knobs: readonly [Knob, Knob, Knob];
  private readonly plot: Plot;
  private readonly plotRect: Rect = { x: 0, y: 0, w: 0, h: 0 };
  private readonly ys = [new Float64Array(SAMPLES), new Float64Array(SAMPLES)];
  private plotKey = '';

  constructor(f: Figure) {
    super(f);
    const { kit } = f;
    this.arrows = [f.arrow(ACCENT), f.arrow(PURPLE), f.arrow(TEAL), f.arrow(GREY, 1.6), f.arrow(PURPLE, 1.6)];
    this.path = f.arcStroke(ACCENT, 3, 0.3);
    this.alphaArc = f.arcStroke(TEAL, 2, 0.25, { dash: true });
    this.rest = f.dashed(GREY);
    this.toNlerp = f.dashed(GREY);
    this.side0 = f.dashed(ACCENT);
    this.side1 = f.dashed(PURPLE);
    this.chord = f.segment(GREY, 1.3, 0.15);
    this.projDot = f.dot(GREY);
    this.chordDot = f.dot(GREY);
    this.knobs = [f.knob(ACCENT), f.knob(PURPLE), f.knob(TEAL)];
    this.layer.add(...this.arrows, this.path, this.alphaArc, this.rest, this.toNlerp, this.side0, this.side1, this.chord);
    this.layer.add(this.projDot, this.chordDot, ...this.knobs);
    this.plot = kit.own(
      new Plot(kit.host.viewport, tr('q₀ 에서 돈 각도와 t', 'Angle from q₀'), 't', '', [
        { key: 'sl', color: ACCENT, label: tr('slerp: 등속 (직선)', 'slerp: constant speed') },
        { key: 'nl', color: GREY, label: tr('정규화한 lerp: 가운데 빠름', 'nlerp: fast in the middle'), dash: '5 3' },
      ]),
    );
    const state = kit.state;
    const [k1, k2, k3] = this.knobs;
    this.handles = [
      f.handle(k1, 'qₜ', (x, y) => this.setT(tOnSlerpArc(f.model, x, y)), {
        key: stepKey(
          () => state.t,
          (t) => this.setT(t),
          0.05,
        ),
        value: () => ({ now: state.t, text: `t = ${fmt(state.t, 2)}` }),
      }),
      f.handle(k2, 'q₀', (x, y) => f.setAngle('theta', dragAngleDeg(state.theta, x, y))),
      f.handle(k3, 'q₁', (x, y) => f.setAngle('phi', dragAngleDeg(state.phi, x, y)), { value: () => angleValue('φ', state.phi) }),
    ];
  }

  private setT(t: number): void {
    this.f.kit.state.t = Math.round(t * 100) / 100;
    this.f.kit.changed();
  }

  update(): void {
    const { f } = this;
    const m = f.model;
    const [qt, q0, q1, nl, q1p] = this.arrows;
    f.to(qt, m.qt, 0.6);
    f.to(q0, m.q0);
    f.to(q1, m.q1);
    f.to(q1p, m.q1p, 0.4);
    qt.visible = q0.visible = q1.visible = q1p.visible = true;
    this.construction();
    f.to(nl, m.nlerp, 0.35);
    nl.visible = m.nlerpDefined;
    const [k1, k2, k3] = this.knobs;
    k1.at(m.qt.re, m.qt.im);
    k2.at(m.q0.re, m.q0.im);
    k3.at(m.q1.re, m.q1.im);
    this.labels();
    this.plot.show(true);
    this.drawPlot();
  }

  /** The parallelogram q_t = cos(tα)·q₀ + sin(tα)·q₁′, Gram–Schmidt, the chord and the arcs. */
  private construction(): void {
    const { f } = this;
    const m = f.model;
    const { theta, t } = f.kit.state;
    const c = Math.cos(m.alpha * t * RAD);
    this.side0.setLine(0, 0, c * m.q0.re, c * m.q0.im);
    this.side1.setLine(c * m.q0.re, c * m.q0.im, m.qtBasis.re, m.qtBasis.im);
    // Gram-Schmidt: the projection (q0·q1) q0 and what is left, q1 − (q0·q1) q0 ∥ q1′.
    this.rest.setLine(m.proj.re, m.proj.im, m.q1.re, m.q1.im);
    this.projDot.at(m.proj.re, m.proj.im);
    // The chord and the normalized lerp.
    this.chord.setLine(m.q0.re, m.q0.im, m.q1.re, m.q1.im);
    this.chordDot.at(m.chord.re, m.chord.im);
    this.toNlerp.setLine(m.chord.re, m.chord.im, m.nlerp.re, m.nlerp.im);
    this.rest.visible = this.projDot.visible = this.chord.visible = this.chordDot.visible = this.toNlerp.visible = !m.same;
    f.arc(this.path, 1, theta, m.alphaSigned * t);
    f.arc(this.alphaArc, 0.24, theta, m.alphaSigned);
    this.alphaArc.visible = !m.same;
  }

  private labels(): void {
    const { f } = this;
    const m = f.model;
    const { theta, t } = f.kit.state;
    f.label('a', `q_t (t=${fmt(t, 2)})`, ACCENT, m.qt);
    f.label('b', 'q₀', PURPLE, m.q0);
    f.label('c', 'q₁', TEAL, m.q1);
    // q1′ = ±i·q0: the sign is the turning direction from q0 to q1 (the slide's question).
    f.label('d', `q₁′ = ${m.alphaSigned < 0 ? '−' : ''}i·q₀ ⟂ q₀`, PURPLE, m.q1p);
    f.label('e', tr('정규화 lerp', 'normalized lerp'), 'var(--scene-muted)', m.nlerpDefined ? m.nlerp : null, 6);
    const mid = (theta + m.alphaSigned / 2) * RAD;
    f.label('f', `α = ${fmtAngle(m.alpha)}`, TEAL, m.same ? null : { re: 0.24 * Math.cos(mid), im: 0.24 * Math.sin(mid) }, 4);
  }

  /** The angle-against-t curves (recomputed when θ or φ changed) and the marker at t. */
  private drawPlot(): void {
    const { f, plot, ys } = this;
    const m = f.model;
    const state = f.kit.state;
    const key = `${state.theta}|${state.phi}`;
    if (key !== this.plotKey) {
      this.plotKey = key;
      turnCurves(state, SAMPLES, ys[0], ys[1]);
      const a = m.alphaSigned;
      const lo = Math.min(0, a),
        hi = Math.max(0, a);
      plot.setY(lo, hi === lo ? lo + 1 : hi, [
        { value: a, label: `α = ${fmtAngle(a)}` },
        { value: a / 2, label: fmtAngle(a / 2) },
        { value: 0, label: '0°' },
      ]);
      plot.setSeries('sl', ys[0], SAMPLES);
      plot.setSeries('nl', ys[1], SAMPLES);
    }
    plot.setMarker(state.t, { sl: m.slerpTurn, nl: m.nlerpTurn });
  }

  describe(): string {
    return describeSlerp(this.f.kit.state, this.f.model);
  }

  readout(): void {
    const { lines, note } = slerpText(this.f.model);
    lines.forEach(([caption, tex], i) => this.lines.line(i, caption, tex));
    setProse(this.lines.note, note);
  }

  hide(): void {
    this.plot.show(false);
  }

  play(): Animation {
    const state = this.f.kit.state;
    if (state.t >= 1) state.t = 0;
    const t0 = state.t;
    return { seconds: Math.max(0.3, 2.6 * (1 - t0)), frame: (p) => (state.t = Math.round((t0 + (1 - t0) * p) * 1e4) / 1e4) };
  }

  /** A press on the plot sets t (and keeps following the pointer); false when it misses the plot. */
  pressPlot(vx: number, vy: number): boolean {
    const t = this.plot.xAt(vx, vy);
    if (t === null) return false;
    this.f.kit.stop();
    this.setT(t);
    return true;
  }

  /** The figure's part of a w × h viewport; the plot takes the rest. */
  region(w: number, h: number, out: Rect): void {
    splitForPlot(w, h, out, this.plotRect);
    this.plot.setRect(this.plotRect);
  }
}
