// Pointer dragging for the 2D scenes: the nearest enabled handle within reach follows the pointer
// in world coordinates; presses that hit no handle can go to a background (e.g. a plot). Handles
// drawn on one spot (a stack) are all reachable: a press takes the first in the list (list the
// one the slide talks about first), and a click (press and release without moving) on the stack
// makes the next press take the next one. The keyboard moves the same handles (kit/figure-keys.ts):
// each press is a drag of its own, start, drag to the handle's next spot, end.
import { angle2d, toDegrees, toRadians } from '../../../math';
import type { SceneHost } from '../../types';
import { figureKeysOf, type HandleSet, type HandleValue } from '../figure-keys';
import { fmt } from '../format';
import { arrowAmount, FINE_FACTOR, MOVE_STEP_2D, turnDeg, turnPoint } from '../keys';
import type { Stage2D } from './stage';
import { tr } from '../../../i18n/text';

/**
 * What an arrow press does to a handle: 'move' (the default) drags it one step in x or y; 'turn'
 * drags it round the origin by one angle step (→ and ↑ counterclockwise), for handles that set an
 * angle; a function does something else (t along a chord), given the arrow's direction (x right,
 * y up) and whether Shift (a fine step) is held.
 */
export type KeyMove = 'move' | 'turn' | ((dx: number, dy: number, fine: boolean) => void);

export interface DragHandle {
  /** Current world position of the handle. */
  pos(out: number[]): void;
  /** Called with the pointer's world position while dragging. */
  drag(x: number, y: number): void;
  /** Ignored while this returns false. */
  enabled?(): boolean;
  start?(): void;
  end?(): void;
  /** Its name for the keyboard and screen readers, in the slide's words ("벡터 p 의 끝"). */
  name?: string;
  /** Its value for screen readers (default: its position). */
  value?(): HandleValue;
  /** What the arrow keys do to it (default 'move'). */
  key?: KeyMove;
}

/** A handle that sets angle `deg` (degrees), as screen readers hear it: "θ = 30°". */
export const angleValue = (symbol: string, deg: number): HandleValue => ({ now: deg, text: `${symbol} = ${fmt(deg, 0)}°` });

/**
 * The arrows of a handle that sets one number (t along a path) rather than a place: → and ↑ add
 * `step` to `get()`, ← and ↓ take it away (Shift: a fifth), kept in [min, max], and `set` it.
 */
export const stepKey =
  (get: () => number, set: (v: number) => void, step: number, min = 0, max = 1): KeyMove =>
  (dx, dy, fine) =>
    set(Math.min(max, Math.max(min, get() + arrowAmount(dx, dy) * step * (fine ? FINE_FACTOR : 1))));

/** Handles whose pixel positions are this close form a stack (drawn on one spot). */
const STACK_PX = 3;
/** A press that moves less than this (px) is a click. */
const CLICK_PX = 4;

/**
 * Which handle a press at (px, py) takes, from each handle's pixel position (null: disabled): the
 * nearest within `reach`; of a stack the first in the list, or the one after `after` when that is
 * in the stack (a click cycles through it). index −1: none; size: how many handles the stack has.
 */
export function pickIndex(
  pos: readonly (readonly number[] | null)[],
  px: number,
  py: number,
  reach: number,
  after = -1,
): { index: number; size: number } {
  let near = -1;
  let nearD = reach;
  pos.forEach((p, i) => {
    const d = p ? Math.hypot(p[0] - px, p[1] - py) : Infinity;
    if (d < nearD || (near === -1 && d <= nearD)) [near, nearD] = [i, d];
  });
  if (near === -1) return { index: -1, size: 0 };
  const at = pos[near]!;
  const stack = pos.flatMap((p, i) => (p && Math.hypot(p[0] - at[0], p[1] - at[1]) <= STACK_PX ? [i] : []));
  const k = stack.indexOf(after);
  return { index: stack[k === -1 ? 0 : (k + 1) % stack.length], size: stack.length };
}

export interface DraggerOptions {
  /** Pick distance in CSS px (default 16 for a mouse, 28 for touch). */
  readonly reach?: number;
  /** Gets presses that hit no handle, in viewport px (e.g. a plot); return true to keep receiving moves. */
  readonly background?: (vx: number, vy: number, first: boolean) => boolean;
  /** After any drag ends. */
  readonly end?: () => void;
  /** How far an arrow press moves a 'move' handle, world units (default MOVE_STEP_2D; Shift: a fifth). */
  readonly keyStep?: number;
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
  private readonly prevTitle: string;
  /** Pixel positions of the handles (null: disabled), refreshed on each pick. */
  private readonly pos: (number[] | null)[];
  /** The press point, whether the pointer has moved since, and the handle last clicked (a stack cycles from it). */
  private readonly downAt = [0, 0];
  private moved = false;
  private lastClick: number | null = null;
  private readonly offKeys: (() => void) | null;

  constructor(
    host: SceneHost,
    private readonly stage: Stage2D,
    private readonly handles: readonly DragHandle[],
    private readonly opts: DraggerOptions = {},
  ) {
    this.el = host.viewport;
    this.pos = handles.map(() => [0, 0]);
    this.prevCursor = this.el.style.cursor;
    this.prevTitle = this.el.title;
    this.el.style.cursor = 'default';
    this.el.addEventListener('pointerdown', this.down);
    this.el.addEventListener('pointermove', this.move);
    this.el.addEventListener('pointerup', this.up);
    this.el.addEventListener('pointercancel', this.up);
    this.offKeys = figureKeysOf(this.el)?.add(this.keySet()) ?? null;
  }

  /** The handles as the keyboard sees them (kit/figure-keys.ts). */
  private keySet(): HandleSet {
    return {
      count: this.handles.length,
      place: (i, w, h, out) => {
        const handle = this.handles[i];
        if (handle.enabled && !handle.enabled()) return false;
        handle.pos(this.hp);
        this.stage.toPixels(this.hp[0], this.hp[1], out);
        return out[0] >= 0 && out[0] <= w && out[1] >= 0 && out[1] <= h;
      },
      name: (i) => this.handles[i].name ?? tr(`손잡이 ${i + 1}`, `Handle ${i + 1}`),
      value: (i) => {
        const handle = this.handles[i];
        if (handle.value) return handle.value();
        handle.pos(this.hp);
        return { now: this.hp[0], text: `(${fmt(this.hp[0], 2)}, ${fmt(this.hp[1], 2)})` };
      },
      key: (i, dx, dy, fine) => this.keyMove(this.handles[i], dx, dy, fine),
    };
  }

  /** One arrow press on handle `h`: a drag of its own to the handle's next spot (or its own key move). */
  private keyMove(h: DragHandle, dx: number, dy: number, fine: boolean): void {
    if (this.active) return; // the pointer has it
    const { hp, w } = this;
    h.start?.();
    const how = h.key ?? 'move';
    if (typeof how === 'function') how(dx, dy, fine);
    else {
      h.pos(hp);
      if (how === 'turn') turnPoint(hp[0], hp[1], turnDeg(dx, dy, fine), w);
      else {
        const step = (this.opts.keyStep ?? MOVE_STEP_2D) * (fine ? FINE_FACTOR : 1);
        w[0] = hp[0] + dx * step;
        w[1] = hp[1] + dy * step;
      }
      h.drag(w[0], w[1]);
    }
    h.end?.();
    this.opts.end?.();
  }

  /** True while a handle (or the background) is held. */
  get active(): boolean {
    return this.pointer !== -1;
  }

  /** The handle a press at the pointer takes (pickIndex), and how many share its spot. */
  private pick(e: PointerEvent, after = -1): { index: number; size: number } {
    const { v, hp } = this;
    this.stage.toViewport(e.clientX, e.clientY, v);
    this.handles.forEach((h, i) => {
      if (h.enabled && !h.enabled()) {
        this.pos[i] = null;
        return;
      }
      h.pos(hp);
      this.stage.toPixels(hp[0], hp[1], (this.pos[i] ??= [0, 0]));
    });
    return pickIndex(this.pos, v[0], v[1], this.opts.reach ?? (e.pointerType === 'touch' ? 28 : 16), after);
  }

  /** The handle a press takes: after a click on a stack, the next one in it. */
  private pickForPress(e: PointerEvent): DragHandle | null {
    const { index } = this.pick(e, this.lastClick ?? -1);
    this.lastClick = index === -1 ? null : index;
    return index === -1 ? null : this.handles[index];
  }

  private readonly down = (e: PointerEvent) => {
    if (this.pointer !== -1 || (e.pointerType === 'mouse' && e.button !== 0)) return;
    const h = this.pickForPress(e);
    if (h) {
      this.held = h;
      this.moved = false;
      this.stage.toViewport(e.clientX, e.clientY, this.downAt);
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
      if (e.pointerType === 'mouse') this.hover(e);
      return;
    }
    if (e.pointerId !== this.pointer) return;
    if (this.held) {
      this.stage.toViewport(e.clientX, e.clientY, this.v);
      this.moved ||= Math.hypot(this.v[0] - this.downAt[0], this.v[1] - this.downAt[1]) > CLICK_PX;
      if (this.moved) this.lastClick = null; // a drag, not a click: the next press starts the stack again
      this.stage.toWorld(e.clientX, e.clientY, this.w);
      this.held.drag(this.w[0], this.w[1]);
      this.el.style.cursor = 'grabbing';
    } else if (this.bg && this.opts.background) {
      this.stage.toViewport(e.clientX, e.clientY, this.v);
      this.opts.background(this.v[0], this.v[1], false);
    }
  };

  /** The cursor over a handle, and a hint over a stack of handles. */
  private hover(e: PointerEvent): void {
    const { index, size } = this.pick(e);
    this.el.style.cursor = index === -1 ? 'default' : 'grab';
    const hint =
      size > 1
        ? tr(
            `손잡이 ${size}개가 겹쳐 있습니다: 한 번 눌렀다 떼면 다음 손잡이를 잡습니다.`,
            `${size} handles lie on top of each other: press and release once to take the next one.`,
          )
        : this.prevTitle;
    if (this.el.title !== hint) this.el.title = hint;
  }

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
    this.offKeys?.();
    this.el.removeEventListener('pointerdown', this.down);
    this.el.removeEventListener('pointermove', this.move);
    this.el.removeEventListener('pointerup', this.up);
    this.el.removeEventListener('pointercancel', this.up);
    this.el.style.cursor = this.prevCursor;
    this.el.title = this.prevTitle;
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
