// What the views of `complex-plane` draw with: the stage (Re, Im axes, unit circle), the pieces' sizes and colours (arrows to points of the plane, arcs, dashed lines,
// dots, knobs), the shared labels a–h (each view says what they mean) and the zoom.
import type { Stage2D } from '../kit/2d/stage';
import { aim, Dot, Stroke, type Knob } from '../kit/2d/shapes';
import { LabelSpots } from '../kit/2d/label-layout';
import { angleValue, type DragHandle } from '../kit/2d/drag';
import { Arrow } from '../kit/arrow';
import { RAD } from '../kit/constants';
import type { SceneKit } from '../kit/scene';
import type { Complex } from '../../math';
import { complexModel, type ComplexModel } from './logic';

/** Half the height in view at zoom 1 (world units). */
export const BASE = 1.3;
/** Label keys, in placement priority. */
const LABELS = ['a', 'b', 'c', 'd', 'e', 'f', 'g', 'h'] as const;
export type LabelKey = (typeof LABELS)[number];

export { cx } from './text';

export class Figure {
  /** The numbers of the current state (the scene's update sets it first). */
  model: ComplexModel;
  readonly spots = new LabelSpots(LABELS);
  /** While true the zoom stays (the pointer drags a point whose distance sets the zoom). */
  holdZoom = false;

  constructor(
    readonly kit: SceneKit<'complex-plane'>,
    readonly stage: Stage2D,
  ) {
    this.model = complexModel(kit.state);
    for (const k of LABELS) stage.label(k, '');
  }

  /** An arrow from the origin: thick (w = 2.2) for the points, thin (1.6) for helpers. */
  arrow(color: string, w = 2.2): Arrow {
    const u = this.stage.u;
    return new Arrow(color, u * w, u * (w > 2 ? 14 : 12));
  }

  /** A solid arc of `width` nominal px at layer z (dashed with `dash`, translucent with `opacity`). */
  arcStroke(color: string, width: number, z: number, more: { dash?: boolean; opacity?: number } = {}): Stroke {
    const u = this.stage.u;
    const dash = more.dash ? ([u * 5, u * 4] as const) : undefined;
    return new Stroke(200, color, u * width, { z, zoom: this.stage.zoom, dash, maxQuads: dash ? 300 : undefined, opacity: more.opacity });
  }

  /** A dashed segment. */
  dashed(color: string, w = 1.4, z = 0.2): Stroke {
    const u = this.stage.u;
    return new Stroke(2, color, u * w, { dash: [u * 5, u * 4], maxQuads: 80, z, zoom: this.stage.zoom });
  }

  /** A solid segment. */
  segment(color: string, w: number, z: number): Stroke {
    return new Stroke(2, color, this.stage.u * w, { z, zoom: this.stage.zoom });
  }

  dot(color: string): Dot {
    return new Dot(this.stage.u * 3.5, color, 0.7, 1, this.stage.zoom);
  }

  knob(color: string): Knob {
    return this.stage.knob(this.stage.u * 6.5, color, 0.9, this.stage.zoom);
  }

  /** Points `arrow` from the origin to z at layer `layer`. */
  to(arrow: Arrow, z: Complex, layer = 0.5): void {
    aim(arrow, 0, 0, z.re, z.im, layer, this.stage.zoom);
  }

  /** The arc of radius r from `fromDeg` by `sweepDeg`. */
  arc(stroke: Stroke, r: number, fromDeg: number, sweepDeg: number): void {
    stroke.setArc(0, 0, r, fromDeg * RAD, (fromDeg + sweepDeg) * RAD, 199);
  }

  /** Label `key` beyond the point `at` (null: hidden), pushed out by `push` px, nudged by (dx, dy). */
  label(key: LabelKey, text: string, color: string, at: Complex | null, push = 6, dx = 0, dy = 0): void {
    this.stage.label(key, text, color);
    this.stage.showLabel(key, at !== null);
    if (at) this.spots.tip(key, at.re, at.im, push, dx, dy);
  }

  hideLabels(): void {
    for (const k of LABELS) this.stage.showLabel(k, false);
  }

  /** Zooms out so that a point at distance `need` stays in view (back to the base view when it fits). */
  zoomFor(need: number): void {
    if (this.holdZoom) return; // keep the view still under the pointer
    const hh = need > BASE ? Math.ceil(need * 4) / 4 : BASE;
    if (Math.abs(hh - this.stage.zoom.k * BASE) > 1e-9) this.stage.setExtent({ cx: 0, cy: 0, hw: hh, hh });
  }

  /** Sets θ (or φ) to `deg` rounded, within the slider's range. */
  setAngle(key: 'theta' | 'phi', deg: number): void {
    this.kit.state[key] = Math.round(Math.min(360, Math.max(-360, deg)));
    this.kit.changed();
  }

  /**
   * A drag handle on `knob` (pressing it stops play), called `name`; `keys` says what the arrows do
   * and what a screen reader hears (default: they turn it, and it says θ).
   */
  handle(knob: Knob, name: string, drag: (x: number, y: number) => void, keys: Pick<DragHandle, 'key' | 'value'> = {}): DragHandle {
    const state = this.kit.state;
    return {
      name,
      key: 'turn',
      value: () => angleValue('θ', state.theta),
      ...keys,
      pos: (o) => knob.pos(o),
      drag,
      start: () => this.kit.stop(),
    };
  }
}
