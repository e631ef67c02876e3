// What both views of `angle-2d` draw: the reference frame (0°), the turned frame (x red, y
// green), the θ and φ knobs with their dashed axes, and the label spots (in priority order),
// plus the trail helpers the views draw with.
import type { SceneKit } from '../kit/scene';
import type { Stage2D } from '../kit/2d/stage';
import { Arrow } from '../kit/arrow';
import { aim, type Knob, Stroke } from '../kit/2d/shapes';
import { LabelSpots } from '../kit/2d/label-layout';
import { ACCENT, AXIS_X, AXIS_Y, GREY, PURPLE, RAD } from '../kit/constants';
import { angle2dModel, frameAxes, turns, type Angle2DModel } from './logic';
import { tr } from '../../i18n/text';

/** Trail points per stroke, and how much a trail's radius grows per turn. */
const CAP = 400;
const GROW = 0.07;
/** Label keys, in placement priority (an earlier label wins a spot). */
const LABELS = ['x', 'y', 'final', 'wrap', 'short', 'theta', 'phi', 't1', 't2', 'ref'] as const;
export type LabelKey = (typeof LABELS)[number];

export class Figure {
  /** The numbers of the current state (the scene's update sets it first). */
  model: Angle2DModel;
  readonly spots = new LabelSpots(LABELS);
  private readonly frameX: Arrow;
  private readonly frameY: Arrow;
  private readonly knobTheta: Knob;
  private readonly knobPhi: Knob;
  private readonly ghostTheta: Stroke;
  private readonly ghostPhi: Stroke;

  constructor(
    readonly kit: SceneKit<'angle-2d'>,
    readonly stage: Stage2D,
  ) {
    const u = stage.u;
    this.model = angle2dModel(kit.state);
    const refX = new Arrow(GREY, u * 1.1, u * 10);
    const refY = new Arrow(GREY, u * 1.1, u * 10);
    this.frameX = new Arrow(AXIS_X, u * 2.3, u * 15);
    this.frameY = new Arrow(AXIS_Y, u * 2.3, u * 15);
    this.knobTheta = this.knob(ACCENT);
    this.knobPhi = this.knob(PURPLE);
    // Dashed x axes at θ (orange) and φ (purple): where the two angles point.
    this.ghostTheta = new Stroke(2, ACCENT, u * 1.4, { dash: [u * 6, u * 5], maxQuads: 24, z: 0.2 });
    this.ghostPhi = new Stroke(2, PURPLE, u * 1.4, { dash: [u * 6, u * 5], maxQuads: 24, z: 0.2 });
    stage.root.add(refX, refY, this.frameX, this.frameY, this.knobTheta, this.knobPhi, this.ghostTheta, this.ghostPhi);
    aim(refX, 0, 0, 1, 0, 0);
    aim(refY, 0, 0, 0, 1, 0);
    for (const key of LABELS) stage.label(key, '', key === 'phi' ? PURPLE : ACCENT);
    stage.label('ref', tr('기준 0°', 'Reference 0°'), 'var(--scene-muted)');
    stage.label('x', 'x', AXIS_X);
    stage.label('y', 'y', AXIS_Y);
    this.setAt('ref', 0, 1.02, 8);
  }

  /** Label `key` outside the circle of radius r at angle `deg` (pushed out along that direction). */
  setAt(key: LabelKey, deg: number, r: number, push = 4): void {
    this.spots.tip(key, r * Math.cos(deg * RAD), r * Math.sin(deg * RAD), push);
  }

  /** A trail stroke in `color`. */
  trailStroke(color: string): Stroke {
    return new Stroke(CAP, color, this.stage.u * 3, { z: 0.3 });
  }

  /** A knob in `color` (its hole follows the theme). */
  knob(color: string): Knob {
    return this.stage.knob(this.stage.u * 6.5, color);
  }

  /** The turned frame at `deg` (and the x, y labels at its tips). */
  drawFrame(deg: number): void {
    const f = frameAxes(deg);
    aim(this.frameX, 0, 0, f.x[0], f.x[1], 0.6);
    aim(this.frameY, 0, 0, f.y[0], f.y[1], 0.6);
    this.setAt('x', deg, 1.0);
    this.setAt('y', deg + 90, 1.0);
  }

  /** The θ and φ knobs on the circle (φ's hidden unless `showPhi`). */
  drawKnobs(showPhi: boolean): void {
    const { theta, phi } = this.kit.state;
    this.knobTheta.at(Math.cos(theta * RAD), Math.sin(theta * RAD));
    this.knobPhi.visible = showPhi;
    this.knobPhi.at(Math.cos(phi * RAD), Math.sin(phi * RAD));
    this.setAt('theta', theta, 1.0, 10);
    this.setAt('phi', phi, 1.0, 10);
    this.stage.showLabel('phi', showPhi);
  }

  /** The dashed x axes at θ and at φ, each shown or hidden. */
  drawGhosts(showTheta: boolean, showPhi: boolean): void {
    const { theta, phi } = this.kit.state;
    this.ghostTheta.visible = showTheta;
    if (showTheta) this.ghostTheta.setLine(0, 0, Math.cos(theta * RAD), Math.sin(theta * RAD));
    this.ghostPhi.visible = showPhi;
    if (showPhi) this.ghostPhi.setLine(0, 0, Math.cos(phi * RAD), Math.sin(phi * RAD));
  }

  /** An arc trail from a0 by `sweep` (degrees) starting at radius r, growing per turn; returns the end radius. */
  trail(stroke: Stroke, a0: number, sweep: number, r: number): number {
    const r1 = r + GROW * turns(sweep);
    stroke.visible = Math.abs(sweep) > 1e-9;
    if (stroke.visible) stroke.setSpiral(a0 * RAD, (a0 + sweep) * RAD, r, r1, CAP - 1);
    return r1;
  }
}
