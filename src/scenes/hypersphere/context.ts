// What `hypersphere`'s views share: the kit, the stage, one label layer, and a readout panel maker.
import type { SceneKit } from '../kit/scene';
import type { Stage3D } from '../kit/3d/stage';
import type { LabelLayer } from '../kit/labels';
import { setProse, texLines } from '../kit/tex';
import type { Line } from './text';

export type Kit = SceneKit<'hypersphere'>;

export interface Ctx {
  readonly kit: Kit;
  readonly stage: Stage3D;
  readonly labels: LabelLayer;
}

/** A view's readout: its panel (in the readout) with `count` lines and a note; `show` fills them. */
export function panel(kit: Kit, count: number): { el: HTMLElement; show(lines: readonly Line[], note: string): void } {
  const el = document.createElement('div');
  kit.host.readout.append(el);
  const t = texLines(el, count);
  t.note.setAttribute('role', 'status');
  return {
    el,
    show(lines, note) {
      for (let i = 0; i < count; i++) t.line(i, lines[i]?.caption ?? '', lines[i]?.tex ?? null);
      setProse(t.note, note);
      t.note.hidden = note === '';
    },
  };
}

/** Hides labels `keys`. */
export function hideLabels(ctx: Ctx, keys: readonly string[]): void {
  for (const k of keys) ctx.labels.show(k, false);
}

/** Keeps the labels off a dot at world point `p` (null: none) this frame: a box of radius r px. */
export function dotObstacle(ctx: Ctx, p: readonly [number, number, number] | null, r = 9): void {
  if (p) ctx.labels.handle(ctx.stage.camera, p[0], p[1], p[2], r);
}
