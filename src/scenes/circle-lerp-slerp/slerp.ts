// The "호 나누기 (slerp)" view of `circle-lerp-slerp` (@slide arc-slerp): the
// arc from M₀ to M₁ cut by slerp into n equal angles (the chord's cut dashed behind), θ and tθ
// on the circle; the plot's slerp line is straight. Drag the frame at t along the arc.
import { texAngle } from '../kit/format';
import { frameLabel, partsNote } from './text';
import { setProse } from '../kit/tex';
import { View2D } from '../kit/2d/view';
import type { Vec2 } from '../../math';
import type { Figure } from './figure';
import { runsOf } from './logic';
import { describeParts } from './describe';
import { tr } from '../../i18n/text';

/** What the chord and the slerp views share: both frames named, the n parts, the point at t on the circle, the angle plot, and the readout of both cuts. */
export abstract class PartsView extends View2D<Figure> {
  readonly controls = ['n'];
  /** The chord's cut (else the arc's): which note. */
  protected abstract readonly chord: boolean;

  /** The parts through `pts` (angles `parts`), the other cut's rays through `ghost`, the point `turn` degrees from M₀. */
  protected drawParts(pts: readonly Vec2[], parts: readonly number[], ghost: readonly Vec2[], turn: number): void {
    const { f } = this;
    const { a0, n } = f.kit.state;
    f.frames.draw(f.model, true, false);
    f.parts.draw(a0, Math.round(n), pts, parts, ghost);
    f.parts.point(a0, turn);
    f.plot.angles(f.model);
  }

  describe(): string {
    return describeParts(this.f.kit.state, this.f.model, this.chord);
  }

  readout(): void {
    const m = this.f.model;
    const n = Math.round(this.f.kit.state.n);
    const { line, note } = this.lines;
    // Equal parts in a row are written once with their count ("15° × 12"), so n = 12 fits the panel.
    const list = (a: readonly number[]) =>
      runsOf(a)
        .map(([d, k]) => (k > 1 ? `${texAngle(d)} \\times ${k}` : texAngle(d)))
        .join(',\\ ');
    line(0, tr(`현(chord)을 ${n} 등분한 각도`, `Angles of the chord cut into ${n} equal parts`), `${list(m.chordParts)}`);
    line(
      1,
      tr(`호(arc)를 slerp 로 ${n} 등분한 각도`, `Angles of the arc cut into ${n} by slerp`),
      `${list(m.arcParts)}\\ \\ (${texAngle(m.theta)} / ${n})`,
    );
    line(2, '', null);
    setProse(note, partsNote(m, this.chord));
  }
}

export class SlerpView extends PartsView {
  protected readonly chord = false;

  update(): void {
    const { f } = this;
    const m = f.model;
    const { a0, t } = f.kit.state;
    this.drawParts(m.arc, m.arcParts, m.chord, m.slerpTurn);
    f.chords.draw(m, true, false);
    f.basis.frame(m.slerp, false, frameLabel('slerp', t));
    f.arcs.draw(a0, m.theta, t, 1.0);
    f.knobAt(m.slerp[0], m.slerp[2]);
  }
}
