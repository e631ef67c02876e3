// The "현 나누기 (lerp)" view of `circle-lerp-slerp` (@slide chord-lerp): the chord between
// the x axes cut into n equal lengths gives unequal angles (large in the middle); the plot shows
// the normalized chord point running ahead of the arc's. Drag the orange point along the chord (t).
import { fmt } from '../kit/format';
import { PartsView } from './slerp';

export class ChordView extends PartsView {
  protected readonly note = '길이는 같게 나눴지만 각도는 가운데가 크고 양 끝이 작습니다. (n 을 바꿔 보세요)';

  update(): void {
    const { f } = this;
    const m = f.model;
    this.drawParts(m.chord, m.chordParts, m.arc, m.chordTurn);
    f.chords.draw(m, false, false);
    f.basis.frame(m.mt, false, m.collapsed ? null : `lerp t=${fmt(f.kit.state.t, 2)}`);
    f.basis.drawShortfall(m);
    f.knobAt(m.xt[0], m.xt[1], !m.collapsed);
  }
}
