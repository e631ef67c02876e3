// The "곱셈 = 회전" view of `complex-plane` (@slide complex-multiply, complex-rotation): e^{iθ}·e^{iφ} = e^{i(θ+φ)}, the
// angles add (arcs θ, then φ, and θ + φ) and the length stays 1; the product's components against
// the dot product ac + bd. Drag z₁ (θ), z₂ (φ) or z₁z₂ (φ).
import type { Arrow } from '../kit/arrow';
import type { Knob, Stroke } from '../kit/2d/shapes';
import type { DragHandle } from '../kit/2d/drag';
import { angleValue, dragAngleDeg } from '../kit/2d/drag';
import { ACCENT, PURPLE, TEAL } from '../kit/constants';
import { fmtAngle, operand } from '../kit/format';
import { View2D } from '../kit/2d/view';
import type { Figure } from './figure';
import { MULTIPLY_NOTE, multiplyLines } from './text';
import { setProse } from '../kit/tex';
import { describeMultiply } from './describe';
import { tr } from '../../i18n/text';

export class MultiplyView extends View2D<Figure> {
  readonly controls = ['phi'];
  readonly handles: readonly DragHandle[];
  private readonly arrows: readonly [Arrow, Arrow, Arrow];
  private readonly arcs: readonly [Stroke, Stroke, Stroke];
  private readonly knobs: readonly [Knob, Knob, Knob];

  constructor(f: Figure) {
    super(f);
    this.arrows = [f.arrow(ACCENT), f.arrow(PURPLE), f.arrow(TEAL)];
    this.arcs = [f.arcStroke(ACCENT, 3, 0.3), f.arcStroke(PURPLE, 3, 0.3), f.arcStroke(TEAL, 2, 0.25, { dash: true })];
    this.knobs = [f.knob(ACCENT), f.knob(PURPLE), f.knob(TEAL)];
    this.layer.add(...this.arrows, ...this.arcs, ...this.knobs);
    const state = f.kit.state;
    const [k1, k2, k3] = this.knobs;
    const phi = () => angleValue('φ', state.phi);
    this.handles = [
      f.handle(k1, 'z₁', (x, y) => f.setAngle('theta', dragAngleDeg(state.theta, x, y))),
      f.handle(k2, 'z₂', (x, y) => f.setAngle('phi', dragAngleDeg(state.phi, x, y)), { value: phi }),
      // Dragging the product turns φ: θ + φ follows the pointer.
      f.handle(k3, tr('곱 z₁z₂', 'Product z₁z₂'), (x, y) => f.setAngle('phi', dragAngleDeg(state.theta + state.phi, x, y) - state.theta), {
        value: phi,
      }),
    ];
  }

  update(): void {
    const { f } = this;
    const m = f.model;
    const { theta, phi } = f.kit.state;
    const [a, b, c] = this.arrows;
    const [arc1, arc2, arc3] = this.arcs;
    const [k1, k2, k3] = this.knobs;
    f.to(a, m.z1);
    f.to(b, m.z2);
    f.to(c, m.prod, 0.6);
    a.visible = b.visible = c.visible = true;
    f.arc(arc1, 0.28, 0, theta);
    f.arc(arc2, 0.36, theta, phi);
    f.arc(arc3, 0.44, 0, m.sumAngle);
    k1.at(m.z1.re, m.z1.im);
    k2.at(m.z2.re, m.z2.im);
    k3.at(m.prod.re, m.prod.im);
    f.label('a', `z₁: ${fmtAngle(theta)}`, ACCENT, m.z1);
    f.label('b', `z₂: ${fmtAngle(phi)}`, PURPLE, m.z2);
    f.label('c', `z₁z₂: ${fmtAngle(theta)} + ${operand(fmtAngle(phi))}`, TEAL, m.prod);
  }

  describe(): string {
    return describeMultiply(this.f.kit.state, this.f.model);
  }

  readout(): void {
    const m = this.f.model;
    const { theta, phi } = this.f.kit.state;
    const { line, note } = this.lines;
    multiplyLines(m, theta, phi).forEach(([caption, tex], i) => line(i, caption, tex));
    setProse(note, MULTIPLY_NOTE);
  }
}
