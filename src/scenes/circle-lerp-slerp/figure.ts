// What the views of `circle-lerp-slerp` share: the layers (layers.ts) in drawing order, the knob at
// t, the label spots in priority order, the plot, and the drag handles: t along the chord or the
// arc, and the frames' x tips (their angles).
import type { Group } from 'three';
import type { Stage2D } from '../kit/2d/stage';
import type { Knob } from '../kit/2d/shapes';
import { LabelSpots } from '../kit/2d/label-layout';
import { angleValue, dragAngleDeg, stepKey, type DragHandle } from '../kit/2d/drag';
import { fmt } from '../kit/format';
import { ACCENT } from '../kit/constants';
import type { SceneKit } from '../kit/scene';
import type { Mat2 } from '../../math';
import { circleModel, tOnArc, tOnChord, type CircleModel } from './logic';
import { Arcs, Basis, Chords, Frames, MAX_N, Parts, type Canvas } from './layers';
import { CirclePlot } from './plot';
import { tr } from '../../i18n/text';

/** Label keys, in placement priority. */
const LABELS = [
  'xt',
  'yt',
  'x0',
  'x1',
  'y0',
  'y1',
  'ang',
  'ttheta',
  'theta',
  'printed',
  ...Array.from({ length: MAX_N }, (_, k) => `p${k}`),
];

export class Figure implements Canvas {
  /** The numbers of the current state (the scene's update sets it first). */
  model: CircleModel;
  readonly spots = new LabelSpots(LABELS);
  readonly root: Group;
  readonly frames: Frames;
  readonly basis: Basis;
  readonly chords: Chords;
  readonly parts: Parts;
  readonly arcs: Arcs;
  readonly plot: CirclePlot;
  private readonly knobT: Knob;

  constructor(
    readonly kit: SceneKit<'circle-lerp-slerp'>,
    readonly stage: Stage2D,
  ) {
    this.model = circleModel(kit.state);
    this.root = stage.root;
    this.frames = new Frames(this);
    this.basis = new Basis(this);
    this.chords = new Chords(this);
    this.parts = new Parts(this);
    this.arcs = new Arcs(this);
    this.knobT = stage.knob(stage.u * 6.5, ACCENT, 0.9);
    this.root.add(this.knobT);
    for (const k of LABELS) stage.label(k, '');
    this.plot = new CirclePlot(kit);
  }

  /** Hides the layers only some views show (each view then draws its own). */
  hide(): void {
    this.basis.hide();
    this.chords.hide();
    this.parts.hide();
    this.arcs.hide();
  }

  /** The knob at t, at (x, y); hidden when there is nothing to drag (M_t = 0). */
  knobAt(x: number, y: number, visible = true): void {
    this.knobT.at(x, y);
    this.knobT.visible = visible;
  }

  private setT(t: number): void {
    this.kit.state.t = Math.round(t * 100) / 100;
    this.kit.changed();
  }

  /** A press on the plot sets t (and keeps following the pointer); false when it misses the plot. */
  pressPlot(vx: number, vy: number): boolean {
    const t = this.plot.xAt(vx, vy);
    if (t === null) return false;
    this.kit.stop();
    this.setT(t);
    return true;
  }

  /** The drag handles: t on the chord (lerp, chord) or on the arc (slerp, steps), then M₀'s and M₁'s x tips. */
  handles(): DragHandle[] {
    const { kit } = this;
    const { state } = kit;
    const stop = () => kit.stop();
    /** The x tip of the frame m(). */
    const xTip = (m: () => Mat2) => (o: number[]) => {
      o[0] = m()[0];
      o[1] = m()[2];
    };
    const angle = (key: 'a0' | 'a1', m: () => Mat2): DragHandle => ({
      name: tr(`${key === 'a0' ? 'M₀' : 'M₁'} 의 x축 끝`, `Tip of the x axis of ${key === 'a0' ? 'M₀' : 'M₁'}`),
      value: () => angleValue(key === 'a0' ? tr('M₀ 의 각도', 'Angle of M₀') : tr('M₁ 의 각도', 'Angle of M₁'), state[key]),
      key: 'turn',
      pos: xTip(m),
      drag: (x, y) => {
        state[key] = Math.round(dragAngleDeg(state[key], x, y, -180, 180));
        kit.changed();
      },
      start: stop,
    });
    // t's handles: the arrows step t (along the chord or the arc alike).
    const tKey = stepKey(
      () => state.t,
      (t) => this.setT(t),
      0.05,
    );
    const tValue = () => ({ now: state.t, text: `t = ${fmt(state.t, 2)}` });
    return [
      {
        name: tr('현 위의 점 (t)', 'Point on the chord (t)'),
        value: tValue,
        key: tKey,
        pos: xTip(() => this.model.mt),
        enabled: () => state.mode === 'lerp' || state.mode === 'chord',
        drag: (x, y) => this.setT(tOnChord(this.model, x, y)),
        start: stop,
      },
      {
        name: tr('호 위의 점 (t)', 'Point on the arc (t)'),
        value: tValue,
        key: tKey,
        pos: xTip(() => (state.mode === 'steps' ? this.model.result : this.model.slerp)),
        enabled: () => state.mode === 'slerp' || state.mode === 'steps',
        drag: (x, y) => this.setT(tOnArc(this.model, x, y)),
        start: stop,
      },
      angle('a0', () => this.model.m0),
      angle('a1', () => this.model.m1),
    ];
  }
}
