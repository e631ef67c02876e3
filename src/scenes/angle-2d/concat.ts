// The "결합" view of `angle-2d` (@slide angle-concat): the frame turned by θ then
// by φ (inner track) lands where φ then θ (outer track) lands; play runs both tracks.
import { fmtAngle } from '../kit/format';
import { ACCENT, AXIS_X, PURPLE, RAD } from '../kit/constants';
import { angleValue, dragAngleDeg, type DragHandle } from '../kit/2d/drag';
import type { Knob, Stroke } from '../kit/2d/shapes';
import type { Animation } from '../kit/scene';
import { View2D } from '../kit/2d/view';
import { setProse } from '../kit/tex';
import { concatPath } from './logic';
import { concatLines, concatNote } from './text';
import { describeConcat } from './describe';
import type { Figure } from './figure';
import { tr } from '../../i18n/text';

/** Radii where the two tracks start. */
const TRACK1 = 0.36;
const TRACK2 = 0.7;
const PLAY_SECONDS = 2.4;

export class ConcatView extends View2D<Figure> {
  readonly handles: readonly DragHandle[];
  /** Track 1 (θ then φ) and track 2 (φ then θ), each in two parts. */
  private readonly tracks: readonly [Stroke, Stroke, Stroke, Stroke];
  private readonly knobEnd: Knob;
  /** Play progress s ∈ [0, 2]: 0 → 1 turns by the first angle, 1 → 2 by the second (2 = done). */
  private s = 2;

  constructor(f: Figure) {
    super(f, 2);
    this.tracks = [f.trailStroke(ACCENT), f.trailStroke(PURPLE), f.trailStroke(PURPLE), f.trailStroke(ACCENT)];
    this.knobEnd = f.knob(AXIS_X);
    this.layer.add(...this.tracks, this.knobEnd);
    f.stage.label('t1', tr('θ 다음 φ', 'θ then φ'), 'var(--scene-muted)');
    f.stage.label('t2', tr('φ 다음 θ', 'φ then θ'), 'var(--scene-muted)');
    this.handles = [this.endHandle()];
  }

  /** The end frame's x tip: dragging it sets φ so that θ + φ points at the pointer. */
  private endHandle(): DragHandle {
    const { f } = this;
    const state = f.kit.state;
    return {
      name: tr('θ 다음 φ 만큼 돈 좌표계의 x축 끝', 'Tip of the x axis of the frame turned by θ then φ'),
      value: () => angleValue('φ', state.phi),
      key: 'turn',
      pos: (o) => {
        o[0] = Math.cos(f.model.thetaThenPhi * RAD);
        o[1] = Math.sin(f.model.thetaThenPhi * RAD);
      },
      drag: (x, y) => {
        const total = dragAngleDeg(f.model.thetaThenPhi, x, y);
        state.phi = Math.round(Math.min(720, Math.max(-720, total - state.theta)));
        f.kit.changed();
      },
      start: () => f.kit.stop(),
    };
  }

  update(): void {
    const { f, s } = this;
    const { theta, phi } = f.kit.state;
    const [t1a, t1b, t2a, t2b] = this.tracks;
    const two = phi !== 0; // with φ = 0 there is nothing to compare
    const [reached] = concatPath(theta, phi, s);
    f.drawFrame(reached);
    this.knobEnd.at(Math.cos(reached * RAD), Math.sin(reached * RAD));
    const a = Math.min(1, s);
    const b = Math.max(0, s - 1);
    f.trail(t1b, theta, phi * b, f.trail(t1a, 0, theta * a, TRACK1));
    t2a.visible = t2b.visible = two;
    if (two) f.trail(t2b, phi, theta * b, f.trail(t2a, 0, phi * a, TRACK2));
    f.drawGhosts(theta % 360 !== 0, two);
    f.drawKnobs(two);
    f.stage.label('theta', `θ = ${fmtAngle(theta)}`);
    f.stage.label('phi', `φ = ${fmtAngle(phi)}`);
    f.stage.showLabel('t1', two);
    f.stage.showLabel('t2', two);
    // Track names where the tracks start, on the far side of their first turn.
    const side = (first: number) => (first >= 0 ? -1 : 1);
    f.setAt('t1', 12 * side(theta), TRACK1, 0);
    f.setAt('t2', 8 * side(phi), TRACK2 - 0.06, 0);
  }

  readout(): void {
    const { theta, phi } = this.f.kit.state;
    const m = this.f.model;
    const [thetaPhi, phiTheta] = concatLines({ theta, phi }, m);
    this.lines.line(0, '', thetaPhi);
    this.lines.line(1, '', phiTheta);
    setProse(this.lines.note, concatNote(phi));
  }

  describe(): string {
    return describeConcat(this.f.kit.state, this.f.model);
  }

  hide(): void {
    this.f.stage.showLabel('t1', false);
    this.f.stage.showLabel('t2', false);
  }

  play(): Animation {
    return { seconds: PLAY_SECONDS, frame: (p) => (this.s = 2 * p), end: () => (this.s = 2) };
  }
}
