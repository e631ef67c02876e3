// The "켤레와 역" view of `complex-plane` (@slide complex-properties): z = r e^{iθ}, its conjugate
// z* = r e^{−iθ} (mirrored in the real axis) and z⁻¹ = z*/r², which is z* when r = 1. Drag z (θ and
// r) or z* (θ); the view zooms out for r > 1 once the drag ends.
import type { Arrow } from '../kit/arrow';
import type { Knob, Stroke } from '../kit/2d/shapes';
import { dragAngleDeg, type DragHandle } from '../kit/2d/drag';
import { ACCENT, GREY, PURPLE, TEAL } from '../kit/constants';
import { fmt } from '../kit/format';
import { View2D } from '../kit/2d/view';
import { cx, type Figure } from './figure';
import { conjugateNote, DIGITS } from './text';
import { setProse } from '../kit/tex';
import { describeConjugate } from './describe';
import { tr } from '../../i18n/text';

export class ConjugateView extends View2D<Figure> {
  readonly controls = ['r'];
  readonly handles: readonly DragHandle[];
  private readonly arrows: readonly [Arrow, Arrow, Arrow];
  private readonly arcs: readonly [Stroke, Stroke];
  private readonly mirror: Stroke;
  private readonly knobs: readonly [Knob, Knob];

  constructor(f: Figure) {
    super(f);
    this.arrows = [f.arrow(ACCENT), f.arrow(PURPLE), f.arrow(TEAL)];
    this.arcs = [f.arcStroke(ACCENT, 3, 0.3), f.arcStroke(PURPLE, 3, 0.3)];
    this.mirror = f.dashed(GREY);
    this.knobs = [f.knob(ACCENT), f.knob(PURPLE)];
    this.layer.add(...this.arrows, ...this.arcs, this.mirror, ...this.knobs);
    this.handles = [
      this.zHandle(),
      f.handle(this.knobs[1], tr('켤레 z*', 'Conjugate z*'), (x, y) => f.setAngle('theta', -dragAngleDeg(-f.kit.state.theta, x, y))),
    ];
  }

  /** z: its direction sets θ, its distance r; the zoom waits until the drag ends. */
  private zHandle(): DragHandle {
    const { f } = this;
    const { kit } = f;
    const { state } = kit;
    return {
      // The arrows move it in x and y, as the pointer does: its length and its angle change together.
      ...f.handle(
        this.knobs[0],
        tr('복소수 z', 'Complex number z'),
        (x, y) => {
          state.r = Math.round(Math.min(2, Math.max(0.5, Math.hypot(x, y))) * 100) / 100;
          f.setAngle('theta', dragAngleDeg(state.theta, x, y));
        },
        { key: 'move', value: () => ({ now: state.theta, text: `r = ${fmt(state.r, 2)}, θ = ${fmt(state.theta, 0)}°` }) },
      ),
      start: () => {
        kit.stop();
        f.holdZoom = true;
      },
      end: () => {
        f.holdZoom = false;
        kit.changed();
      },
    };
  }

  /** How far from the origin the view must reach: the longer of z and z⁻¹, and a margin. */
  reach(): number {
    const r = this.f.kit.state.r;
    return Math.max(r, 1 / r) + 0.35;
  }

  update(): void {
    const { f } = this;
    const m = f.model;
    const theta = f.kit.state.theta;
    const [a, b, c] = this.arrows;
    const [k1, k2] = this.knobs;
    f.to(a, m.z);
    f.to(b, m.zc);
    f.to(c, m.zinv, 0.45);
    a.visible = b.visible = true;
    const unit = Math.abs(m.absZ - 1) < 1e-9;
    c.visible = !unit;
    this.mirror.setLine(m.z.re, m.z.im, m.zc.re, m.zc.im);
    this.mirror.visible = Math.abs(m.z.im) > 1e-9;
    f.arc(this.arcs[0], 0.3, 0, theta);
    f.arc(this.arcs[1], 0.38, 0, -theta);
    k1.at(m.z.re, m.z.im);
    k2.at(m.zc.re, m.zc.im);
    f.label('a', `z = ${cx(m.z)}`, ACCENT, m.z);
    f.label('b', unit ? `z* = z⁻¹ = ${cx(m.zc)}` : `z* = ${cx(m.zc)}`, PURPLE, m.zc);
    f.label('c', `z⁻¹ = ${cx(m.zinv)}`, TEAL, unit ? null : m.zinv);
  }

  describe(): string {
    return describeConjugate(this.f.kit.state, this.f.model);
  }

  readout(): void {
    const m = this.f.model;
    const { line, note } = this.lines;
    line(0, '', `z = ${cx(m.z)},\\ z^* = ${cx(m.zc)}`);
    line(1, '$r = |z| = \\sqrt{x^2 + y^2}$', `z^{-1} = \\frac{z^*}{r^2} = ${cx(m.zinv)},\\quad r = ${fmt(m.absZ, DIGITS)}`);
    line(2, '', `z z^* = r^2 = ${fmt(m.zzc.re, DIGITS)},\\quad z z^{-1} = ${cx(m.zzinv)}`);
    setProse(note, conjugateNote(m.absZ));
  }
}
