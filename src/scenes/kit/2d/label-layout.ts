// Placing a 2D scene's HTML labels without overlaps: in priority order, each label goes to its
// anchor (nudged, or pushed out along a direction), and a label that would overlap one placed
// before it moves up or down until it is clear. Sizes are measured on a canvas, not with
// offsetWidth: reading layout while labels change every frame would force a layout of the deck.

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

const LINE_HEIGHT = 18;
const TRIES = 9;

export class LabelLayout {
  private readonly sizes = new Map<string, { text: string; w: number }>();
  private readonly placed: number[] = [];
  private ctx: CanvasRenderingContext2D | null = null;

  /** The text's width in `el`'s font, CSS px. */
  private measure(key: string, el: HTMLElement, text: string): number {
    let s = this.sizes.get(key);
    if (s && s.text === text) return s.w;
    if (!this.ctx) {
      this.ctx = document.createElement('canvas').getContext('2d');
      if (this.ctx) {
        const cs = getComputedStyle(el);
        this.ctx.font = `${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
      }
    }
    s = { text, w: this.ctx ? Math.ceil(this.ctx.measureText(text).width) : text.length * 8 };
    this.sizes.set(key, s);
    return s.w;
  }

  /** Starts a new frame: nothing placed yet. */
  begin(): void {
    this.placed.length = 0;
  }

  /**
   * Where label `el` goes, given its anchor in viewport px (`px`, `py`) and the spot's nudges;
   * writes the centre into `out` and reserves its box.
   */
  place(el: HTMLElement, spot: LabelSpot, px: number, py: number, out: number[]): void {
    const hw = this.measure(spot.key, el, el.textContent ?? '') / 2 + 2;
    const hh = LINE_HEIGHT / 2;
    let cx = px + (spot.dx ?? 0);
    let cy0 = py + (spot.dy ?? 0);
    if (spot.push !== undefined) {
      const len = Math.hypot(spot.ux ?? 0, spot.uy ?? 0);
      if (len > 1e-12) {
        const ux = (spot.ux ?? 0) / len;
        const uy = -(spot.uy ?? 0) / len;
        // Distance from the centre to the box edge along (ux, uy), plus the push.
        const reach = Math.min(Math.abs(ux) > 1e-6 ? hw / Math.abs(ux) : Infinity, Math.abs(uy) > 1e-6 ? hh / Math.abs(uy) : Infinity);
        cx += ux * (reach + spot.push);
        cy0 += uy * (reach + spot.push);
      }
    }
    out[0] = cx;
    out[1] = this.clearY(cx, cy0, hw, hh);
    this.placed.push(cx, out[1], hw, hh);
  }

  /** The first y near `cy0` (alternating up and down) where the box overlaps nothing placed; cy0 if none. */
  private clearY(cx: number, cy0: number, hw: number, hh: number): number {
    const p = this.placed;
    for (let step = 0; step < TRIES; step++) {
      const cy = cy0 + (step === 0 ? 0 : Math.ceil(step / 2) * (step % 2 ? 1 : -1) * (LINE_HEIGHT * 0.9));
      let clear = true;
      for (let i = 0; i < p.length && clear; i += 4) {
        clear = !(Math.abs(cx - p[i]) < hw + p[i + 2] && Math.abs(cy - p[i + 1]) < hh + p[i + 3]);
      }
      if (clear) return cy;
    }
    return cy0;
  }
}
