// The "slerp 단계" view of `circle-lerp-slerp` (@slide slerp-three-steps: SLERP
// process): ① M = M₁M₀⁻¹, ② θ = atan2(M₁₀, M₀₀), ③ M_tθ M₀, drawn as the θ arc, its part tθ and
// the result frame; optionally where the printed atan2(M01, M00) would turn instead.
import { fmt, fmtAngle, texAngle, texMatrix } from '../kit/format';
import { View2D } from '../kit/2d/view';
import type { Figure } from './figure';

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

  readout(): void {
    const m = this.f.model;
    const t = this.f.kit.state.t;
    const { line, note } = this.lines;
    line(0, '① 곱셈 M = M₁M₀⁻¹ (M₀⁻¹ = M₀ᵀ)', `M = M_1 M_0^T = ${texMatrix(m.diff, 2, 3)}`);
    line(
      1,
      '② 각도 θ = atan2(M₁₀, M₀₀)',
      `\\theta = \\operatorname{atan2}(${fmt(m.diff[2], 3)}, ${fmt(m.diff[0], 3)}) = ${texAngle(m.theta)}`,
    );
    line(2, `③ t = ${fmt(t, 2)}: M_tθ M₀`, `M_{${texAngle(t * m.theta)}}M_0 = ${texMatrix(m.result, 2, 3)}`);
    note.textContent = m.opposite
      ? 'θ = 180°: 두 방향이 똑같이 짧습니다. M₁₀ 이 0 (반올림 오차 ±1e−16 도 0) 이라 atan2(0, −1) = +180°, 반시계 방향으로 돕니다.'
      : `인쇄된 atan2(M01, M00) 는 ${fmtAngle(m.thetaPrinted)} (반대 방향): M01 = −sin θ.`;
  }
}
