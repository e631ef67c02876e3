// Pointer dragging for the 2D scenes: the nearest enabled handle within reach follows the pointer
// in world coordinates; presses that hit no handle can go to a background (e.g. a plot).
import { angle2d, toDegrees, toRadians } from '../../../math';
import type { SceneHost } from '../../types';
import type { Stage2D } from './stage';

export interface DragHandle {
  /** Current world position of the handle. */
  pos(out: number[]): void;
  /** Called with the pointer's world position while dragging. */
  drag(x: number, y: number): void;
  /** Ignored while this returns false. */
  enabled?(): boolean;
  start?(): void;
  end?(): void;
}

export interface DraggerOptions {
  /** Pick distance in CSS px (default 16 for a mouse, 28 for touch). */
  readonly reach?: number;
  /** Gets presses that hit no handle, in viewport px (e.g. a plot); return true to keep receiving moves. */
  readonly background?: (vx: number, vy: number, first: boolean) => boolean;
  /** After any drag ends. */
  readonly end?: () => void;
}

/** Pointer dragging on `host.viewport`: the nearest enabled handle within reach follows the pointer. */
export class Dragger {
  private readonly el: HTMLElement;
  private readonly w = [0, 0];
  private readonly hp = [0, 0];
  private readonly v = [0, 0];
  private held: DragHandle | null = null;
  private bg = false;
  private pointer = -1;
  private readonly prevCursor: string;

  constructor(
    host: SceneHost,
    private readonly stage: Stage2D,
    private readonly handles: readonly DragHandle[],
    private readonly opts: DraggerOptions = {},
  ) {
    this.el = host.viewport;
    this.prevCursor = this.el.style.cursor;
    this.el.style.cursor = 'default';
    this.el.addEventListener('pointerdown', this.down);
    this.el.addEventListener('pointermove', this.move);
    this.el.addEventListener('pointerup', this.up);
    this.el.addEventListener('pointercancel', this.up);
  }

  /** True while a handle (or the background) is held. */
  get active(): boolean {
    return this.pointer !== -1;
  }

  /** The nearest enabled handle within reach of the pointer, or null. */
  private pick(e: PointerEvent): DragHandle | null {
    const { v, hp } = this;
    this.stage.toViewport(e.clientX, e.clientY, v);
    let best: DragHandle | null = null;
    let bestD = this.opts.reach ?? (e.pointerType === 'touch' ? 28 : 16);
    for (const h of this.handles) {
      if (h.enabled && !h.enabled()) continue;
      h.pos(hp);
      this.stage.toPixels(hp[0], hp[1], hp);
      const d = Math.hypot(hp[0] - v[0], hp[1] - v[1]);
      if (d <= bestD) {
        bestD = d;
        best = h;
      }
    }
    return best;
  }

  private readonly down = (e: PointerEvent) => {
    if (this.pointer !== -1 || (e.pointerType === 'mouse' && e.button !== 0)) return;
    const h = this.pick(e);
    if (h) {
      this.held = h;
      h.start?.();
    } else if (this.opts.background) {
      this.stage.toViewport(e.clientX, e.clientY, this.v);
      this.bg = this.opts.background(this.v[0], this.v[1], true);
      if (!this.bg) return;
    } else return;
    this.pointer = e.pointerId;
    this.el.setPointerCapture?.(e.pointerId);
    e.preventDefault();
    this.move(e);
  };

  private readonly move = (e: PointerEvent) => {
    if (this.pointer === -1) {
      if (e.pointerType === 'mouse') this.el.style.cursor = this.pick(e) ? 'grab' : 'default';
      return;
    }
    if (e.pointerId !== this.pointer) return;
    if (this.held) {
      this.stage.toWorld(e.clientX, e.clientY, this.w);
      this.held.drag(this.w[0], this.w[1]);
      this.el.style.cursor = 'grabbing';
    } else if (this.bg && this.opts.background) {
      this.stage.toViewport(e.clientX, e.clientY, this.v);
      this.opts.background(this.v[0], this.v[1], false);
    }
  };

  private readonly up = (e: PointerEvent) => {
    if (e.pointerId !== this.pointer) return;
    this.held?.end?.();
    const was = this.held !== null || this.bg;
    this.held = null;
    this.bg = false;
    this.pointer = -1;
    if (this.el.hasPointerCapture?.(e.pointerId)) this.el.releasePointerCapture(e.pointerId);
    this.el.style.cursor = 'default';
    if (was) this.opts.end?.();
  };

  dispose(): void {
    this.el.removeEventListener('pointerdown', this.down);
    this.el.removeEventListener('pointermove', this.move);
    this.el.removeEventListener('pointerup', this.up);
    this.el.removeEventListener('pointercancel', this.up);
    this.el.style.cursor = this.prevCursor;
  }
}

/** A dragger over `handles` (the class's constructor, as a function). */
export const createDragger = (host: SceneHost, stage: Stage2D, handles: readonly DragHandle[], opts: DraggerOptions = {}): Dragger =>
  new Dragger(host, stage, handles, opts);

/**
 * Dragging an angle round and round: the new angle (degrees) is the previous one plus the
 * shortest turn to the pointer's direction, so several turns accumulate (30° → 390°), clamped
 * to [min, max]. Pure.
 */
export function dragAngleDeg(prevDeg: number, x: number, y: number, min = -Infinity, max = Infinity): number {
  if (x === 0 && y === 0) return prevDeg;
  const next = prevDeg + toDegrees(angle2d.shortestDelta(toRadians(prevDeg), Math.atan2(y, x)));
  return Math.min(max, Math.max(min, next));
}
