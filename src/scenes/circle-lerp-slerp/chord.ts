// The "현 나누기 (lerp)" view of `circle-lerp-slerp` (@slide chord-lerp): the chord between
// the x axes cut into n equal lengths gives unequal angles (large in the middle); the plot shows
// the normalized chord point running ahead of the arc's. Drag the orange point along the chord (t).
import { PartsView } from './slerp';
import { frameLabel } from './text';

export class ChordView extends PartsView {
  protected readonly chord = true;

  update(): void {
    const { f } = this;
    const m = f.model;
    this.drawParts(m.chord, m.chordParts, m.arc, m.chordTurn);
    f.chords.draw(m, false, false);
    f.basis.frame(m.mt, false, m.collapsed ? null : frameLabel('lerp', f.kit.state.t));
    f.basis.drawShortfall(m);
    f.knobAt(m.xt[0], m.xt[1], !m.collapsed);
  }
}
