// A 2D scene's label spots: each label's anchor, nudged or pushed out along a direction, in
// priority order. Stage2D hands them to the label layer, which moves a label that would cover
// another (or a knob, an arrow, the panel's edge) to a free place nearby (kit/labels.ts).

/** A label to place: key, world anchor, pixel nudge. */
export interface LabelSpot {
  key: string;
  x: number;
  y: number;
  dx?: number;
  dy?: number;
  /** Pushes the label out along the world direction (ux, uy) so that its near edge is `push` px from the anchor. */
  ux?: number;
  uy?: number;
  push?: number;
}

/** A figure's label spots by key, in priority order (an earlier label wins a place): the list placeLabels takes. */
export class LabelSpots {
  readonly list: LabelSpot[];
  private readonly byKey: Map<string, LabelSpot>;

  constructor(keys: readonly string[]) {
    this.list = keys.map((key) => ({ key, x: 0, y: 0 }));
    this.byKey = new Map(this.list.map((s) => [s.key, s]));
  }

  /** Label `key` just beyond the tip (x, y), pushed out along the direction from the origin by `push` px, then nudged by (dx, dy) px. */
  tip(key: string, x: number, y: number, push = 6, dx = 0, dy = 0): void {
    const s = this.byKey.get(key)!;
    s.x = s.ux = x;
    s.y = s.uy = y;
    s.push = push;
    s.dx = dx;
    s.dy = dy;
  }

  /** Label `key` centred at (x, y), nudged by (dx, dy) px. */
  at(key: string, x: number, y: number, dx = 0, dy = 0): void {
    const s = this.byKey.get(key)!;
    s.x = x;
    s.y = y;
    s.push = undefined;
    s.dx = dx;
    s.dy = dy;
  }
}
