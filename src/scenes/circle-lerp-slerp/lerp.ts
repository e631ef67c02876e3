// The "행렬 lerp" view of `circle-lerp-slerp` (@slide matrix-lerp-problem): the
// element-wise (1 − t)M₀ + tM₁ shrinks the basis (live lengths, still at right angles in 2D);
// the plot shows |x_t| dipping against t. Drag the orange point along the chord (t).
import { texMatrix } from '../kit/format';
import { View2D } from '../kit/2d/view';
import type { Figure } from './figure';
import { setProse } from '../kit/tex';
import { DIGITS, lengthLabel, lengthsLine, lerpNote } from './text';
import { describeLerp } from './describe';

export class LerpView extends View2D<Figure> {
  update(): void {
    const { f } = this;
    const m = f.model;
    f.frames.draw(m, false, true);
    f.chords.draw(m, false, true);
    f.basis.frame(m.mt, true, m.collapsed ? null : lengthLabel('x', m.lenX));
    f.basis.drawShortfall(m);
    f.basis.drawLengths(m);
    f.knobAt(m.xt[0], m.xt[1], !m.collapsed);
    f.plot.lengths(m);
  }

  describe(): string {
    return describeLerp(this.f.kit.state, this.f.model);
  }

  readout(): void {
    const m = this.f.model;
    const { line, note } = this.lines;
    line(0, '', `M_t = (1-t)M_0 + tM_1 = ${texMatrix(m.mt, 2, DIGITS)}`);
    const lengths = lengthsLine(m);
    line(1, lengths.caption, lengths.tex);
    line(2, '', null);
    setProse(note, lerpNote(m));
  }
}
