// The "half-angle" view of `complex-plane` (@slide complex-half-angle, complex-half-angle-negation, complex-negation-proof): q = cos(θ/2) + i sin(θ/2)
// and −q turn p = 0.75 to the same q p q = (−q) p (−q) = p e^{iθ}, each in two half turns; while θ
// goes once round, q covers only half the circle (double cover). Drag q, −q or q p q (θ); play
// runs θ from 0° to 360°.
import type { Arrow } from '../kit/arrow';
import type { Dot, Knob, Stroke } from '../kit/2d/shapes';
import { dragAngleDeg, type DragHandle } from '../kit/2d/drag';
import { ACCENT, GREY, PURPLE, TEAL } from '../kit/constants';
import { fmtAngle, fmtShort, texAngle } from '../kit/format';
import type { Animation } from '../kit/scene';
import { View2D } from '../kit/2d/view';
import { cx, type Figure } from './figure';
import { DIGITS, HALF_ANGLE_NOTE } from './text';
import { setProse } from '../kit/tex';
import { describeHalfAngle } from './describe';
import { tr } from '../../i18n/text';

const PLAY_SECONDS = 4;

export class HalfAngleView extends View2D<Figure> {
  readonly handles: readonly DragHandle[];
  /** q, −q, q p q. */
  private readonly arrows: readonly [Arrow, Arrow, Arrow];
  /** p → q p q (orange), the half circles q and −q cover, p → (−q)p → (−q)p(−q) (purple, dashed). */
  private readonly turn: Stroke;
  private readonly halves: readonly [Stroke, Stroke];
  private readonly legs: readonly [Stroke, Stroke];
  /** p, (−q)p, qp. */
  private readonly dots: readonly [Dot, Dot, Dot];
  private readonly knobs: readonly [Knob, Knob, Knob];

  constructor(f: Figure) {
    super(f);
    this.arrows = [f.arrow(ACCENT), f.arrow(PURPLE), f.arrow(TEAL)];
    this.turn = f.arcStroke(ACCENT, 3, 0.3);
    this.halves = [f.arcStroke(ACCENT, 6, -0.8, { opacity: 0.18 }), f.arcStroke(PURPLE, 6, -0.8, { opacity: 0.18 })];
    this.legs = [f.dashed(PURPLE), f.dashed(PURPLE)];
    this.dots = [f.dot(GREY), f.dot(GREY), f.dot(ACCENT)];
    this.knobs = [f.knob(ACCENT), f.knob(PURPLE), f.knob(TEAL)];
    this.layer.add(...this.arrows, this.turn, ...this.halves, ...this.legs, ...this.dots, ...this.knobs);
    const state = f.kit.state;
    const [k1, k2, k3] = this.knobs;
    this.handles = [
      f.handle(k1, 'q (θ/2)', (x, y) => f.setAngle('theta', 2 * dragAngleDeg(state.theta / 2, x, y))),
      f.handle(k2, '−q', (x, y) => f.setAngle('theta', 2 * (dragAngleDeg(state.theta / 2 + 180, x, y) - 180))),
      f.handle(k3, 'qpq', (x, y) => f.setAngle('theta', dragAngleDeg(state.theta, x, y))),
    ];
  }

  update(): void {
    const { f } = this;
    const m = f.model;
    const theta = f.kit.state.theta;
    const [q, nq, qpq] = this.arrows;
    f.to(q, m.q);
    f.to(nq, m.negq);
    f.to(qpq, m.qpq, 0.6);
    q.visible = nq.visible = qpq.visible = true;
    // The half circles q and −q cover while θ goes once round (0° → 360°).
    f.arc(this.halves[0], 1, 0, 180);
    f.arc(this.halves[1], 1, 180, 180);
    // p → qp → qpq (two half turns, orange), p → (−q)p → (−q)p(−q) (purple, inside).
    f.arc(this.turn, m.p.re, 0, theta);
    // With −q the first half turn lands on the opposite side, the second brings it back.
    this.legs[0].setLine(m.p.re, m.p.im, m.nqp.re, m.nqp.im);
    this.legs[1].setLine(m.nqp.re, m.nqp.im, m.nqpnq.re, m.nqpnq.im);
    const [dp, dnqp, dqp] = this.dots;
    dp.at(m.p.re, m.p.im);
    dnqp.at(m.nqp.re, m.nqp.im);
    dqp.at(m.qp.re, m.qp.im);
    const [k1, k2, k3] = this.knobs;
    k1.at(m.q.re, m.q.im);
    k2.at(m.negq.re, m.negq.im);
    k3.at(m.qpq.re, m.qpq.im);
    this.labels(theta / 2);
  }

  private labels(half: number): void {
    const { f } = this;
    const m = f.model;
    f.label('a', `q (θ/2 = ${fmtAngle(half)})`, ACCENT, m.q);
    f.label('b', `−q (${fmtAngle(half + 180)})`, PURPLE, m.negq);
    f.label('c', `qpq = (−q)p(−q)`, TEAL, m.qpq, 8);
    f.label('d', 'p', 'var(--scene-muted)', m.p, 4, 0, 10);
    f.label('e', 'qp', ACCENT, m.qp, 4);
    f.label('f', '(−q)p', PURPLE, m.nqp, 4);
    f.label('g', tr('θ: 0°→360° 일 때 q 의 반원', 'q’s half circle for θ: 0°→360°'), ACCENT, { re: Math.cos(2.1), im: Math.sin(2.1) }, 6);
  }

  describe(): string {
    return describeHalfAngle(this.f.kit.state, this.f.model);
  }

  readout(): void {
    const m = this.f.model;
    const { line, note } = this.lines;
    line(0, 'half-angle: $q = \\cos(\\theta/2) + i\\sin(\\theta/2)$', `q = ${cx(m.q)},\\quad -q = ${cx(m.negq)}`);
    const same = Math.hypot(m.qpq.re - m.nqpnq.re, m.qpq.im - m.nqpnq.im) < 1e-12;
    line(
      1,
      tr(`$p = ${fmtShort(m.p.re, DIGITS)}$ 를 두 번 반씩 돌림`, `$p = ${fmtShort(m.p.re, DIGITS)}$ turned twice by half`),
      same ? `q\\,p\\,q = (-q)\\,p\\,(-q) = ${cx(m.qpq)}` : `q\\,p\\,q = ${cx(m.qpq)},\\ (-q)\\,p\\,(-q) = ${cx(m.nqpnq)}`,
    );
    line(2, '', `p\\,e^{i\\theta} = p\\,e^{i\\,${texAngle(this.f.kit.state.theta)}} = ${cx(m.rotated)}`);
    setProse(note, HALF_ANGLE_NOTE);
  }

  play(): Animation {
    const state = this.f.kit.state;
    return { seconds: PLAY_SECONDS, frame: (p) => (state.theta = Math.round(360 * p)) };
  }
}
