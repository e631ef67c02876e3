// The "slerp 단계" view of `circle-lerp-slerp` (@slide slerp-three-steps: SLERP
// process): ① M = M₁M₀⁻¹, ② θ = atan2(M₁₀, M₀₀), ③ M_tθ M₀, drawn as the θ arc, its part tθ and
// the result frame; optionally where the printed atan2(M01, M00) would turn instead.
import { View2D } from '../kit/2d/view';
import type { Figure } from './figure';
import { stepsText } from './text';
import { setProse } from '../kit/tex';
import { describeSteps } from './describe';

export class StepsView extends View2D<Figure> {
  readonly controls = ['printed'];

  update(): void {
    const { f } = this;
    const m = f.model;
    const { a0, t } = f.kit.state;
    f.frames.draw(m, false, true);
    f.basis.frame(m.result, true, 'M_tθ M₀');
    f.arcs.draw(a0, m.theta, t, 0.42);
    if (f.kit.state.printed) f.arcs.printed(a0, m.thetaPrinted, t);
    f.arcs.label(a0, m.theta, t);
    f.knobAt(m.slerp[0], m.slerp[2]);
    f.plot.hide();
  }

  describe(): string {
    return describeSteps(this.f.kit.state, this.f.model);
  }

  readout(): void {
    const { lines, note } = stepsText(this.f.model, this.f.kit.state.t);
    lines.forEach(([caption, tex], i) => this.lines.line(i, caption, tex));
    setProse(this.lines.note, note);
  }
}
