// Pointer controller: the laser pointer (L) and the spotlight (hold X). The windows share one
// pointer: the mouse over the audience's slide, or over the presenter's preview of the current
// slide, moves it to the same spot of the 1280×720 frame in all. Each window puts its own pointer
// in the awareness (field `pointer`: laser on, spotlight key held, position), so a window that
// closes takes its pointer with it; turning the laser on or off in one turns it in all. Its pictures
// (pointer-view.ts) load on first use. Neither is printed, and neither takes a press: scenes under
// them keep working.
import type { Actions } from '../actions';
import type { Awareness } from 'y-protocols/awareness';
import type { SyncController } from '../sync';
import { framePoint } from '../frame';
import type { PointerView } from './pointer-view';
import { tr } from '../../i18n/text';

export interface PointerState {
  laser: boolean;
  spot: boolean;
  /** Where the pointer is in the current slide's frame, or null when it is off the slide. */
  pos: { x: number; y: number } | null;
}

const SPOT_KEYS = ['x', 'X'];

/** One window's pointer, as it says it in the awareness. */
interface PointerEntry {
  readonly laser: boolean;
  readonly spot: boolean;
  readonly pos: { x: number; y: number } | null;
}

/** Another window's entry, or null when it is not one. */
function parseEntry(x: unknown): PointerEntry | null {
  const m = (x ?? {}) as { laser?: unknown; spot?: unknown; pos?: unknown };
  if (typeof m.laser !== 'boolean' || typeof m.spot !== 'boolean') return null;
  const p = m.pos as { x?: unknown; y?: unknown } | null;
  const ok = (v: unknown, max: number) => typeof v === 'number' && v >= 0 && v <= max;
  return { laser: m.laser, spot: m.spot, pos: p && ok(p.x, 1280) && ok(p.y, 720) ? { x: p.x as number, y: p.y as number } : null };
}

export class PointerController {
  private readonly state: PointerState = { laser: false, spot: false, pos: null };
  /** The spotlight is on while its key is held in either window: here, and there. */
  private readonly held = { here: false, there: false };
  private view: PointerView | null = null;
  private loading: Promise<PointerView> | null = null;
  private frame = 0;
  private posDirty = false;
  private destroyed = false;
  private readonly offs: (() => void)[];
  private readonly onMove = (e: PointerEvent) => this.move(e);
  private readonly onKeyUp = (e: KeyboardEvent) => {
    if (SPOT_KEYS.includes(e.key)) this.spotlight(false);
  };
  private readonly onBlur = () => this.spotlight(false);
  /** The other windows' last entries, by awareness client. */
  private readonly seen = new Map<number, PointerEntry>();
  /** The window whose pointer position is shown (this one: -1): when it goes, its dot goes with it. */
  private posFrom = -1;
  private readonly onAwareness = () => this.receive();

  /** The windows' awareness, once the session is loaded. */
  private awareness: Awareness | null = null;

  constructor(
    private readonly actions: Actions,
    sync: SyncController,
    /** The current slide's 16:9 box in this window (the section, or the presenter's preview), or null. */
    private readonly box: () => Element | null,
    /** Presenter window: keeps an element over the preview (the pointer's echo goes there). */
    private readonly overlay: ((el: Element) => () => void) | null,
  ) {
    this.offs = [
      actions.add({
        name: 'laser',
        keys: ['l', 'L'],
        keyLabel: 'L',
        label: tr('레이저 포인터', 'Laser pointer'),
        help: tr('레이저 포인터 (발표자 창의 현재 슬라이드 위에서도)', 'Laser pointer (also over the presenter window’s current slide)'),
        icon: '<circle cx="7" cy="13" r="3" fill="currentColor"/><path d="M11 9l5-5M12 13h5M7 8V3"/>',
        pressed: () => this.state.laser,
        run: () => this.toggleLaser(),
      }),
      // Held: the keyboard repeats the press while X is down; its release (onKeyUp) turns it off.
      actions.add({
        name: 'spotlight',
        keys: SPOT_KEYS,
        keyLabel: 'X',
        label: tr('스포트라이트', 'Spotlight'),
        help: tr('스포트라이트: 누르고 있는 동안 포인터 주변만 밝게', 'Spotlight: while held, only the area around the pointer stays lit'),
        run: () => this.spotlight(true),
      }),
      sync.withSession(({ provider: { awareness } }) => {
        this.awareness = awareness;
        awareness.on('change', this.onAwareness);
        // A laser turned on (or the spotlight held) before the session was in: the other windows learn it now.
        if (this.state.laser || this.held.here) this.publish();
        this.receive();
        return () => awareness.off('change', this.onAwareness);
      }),
    ];
    window.addEventListener('pointermove', this.onMove, { passive: true });
    window.addEventListener('keyup', this.onKeyUp);
    window.addEventListener('blur', this.onBlur);
  }

  toggleLaser(on = !this.state.laser): void {
    if (on === this.state.laser) return;
    this.state.laser = on;
    this.actions.refresh('laser');
    this.publish();
  }

  /** The spotlight is on while its key is held (the keyboard controller repeats the press). */
  spotlight(on: boolean): void {
    if (on === this.held.here) return;
    this.held.here = on;
    this.publish();
  }

  /** Puts this window's pointer in the awareness, and shows the result. */
  private publish(): void {
    const entry: PointerEntry = { laser: this.state.laser, spot: this.held.here, pos: this.state.pos };
    this.awareness?.setLocalStateField('pointer', entry);
    this.state.spot = this.held.here || this.held.there;
    this.show();
  }

  private move(e: PointerEvent): void {
    if (!(this.state.laser || this.state.spot) || e.pointerType === 'touch') return;
    const box = this.box();
    const pos = box && box.contains(e.target as Node) ? framePoint(box, e.clientX, e.clientY) : null;
    if (!pos && !this.state.pos) return;
    this.state.pos = pos;
    this.posFrom = -1;
    this.posDirty = true;
    // One message and one picture per frame, however fast the mouse.
    this.frame ||= requestAnimationFrame(() => {
      this.frame = 0;
      if (!this.posDirty) return;
      this.posDirty = false;
      this.publish();
    });
  }

  /** Follows the other windows: a laser turned on or off there, a pointer moved there, a spotlight held there. */
  private receive(): void {
    if (!this.awareness) return;
    let laser = this.state.laser;
    let pos = this.state.pos;
    let moved = false;
    let spot = false;
    const present = new Set<number>();
    for (const [client, state] of this.awareness.getStates()) {
      if (client === this.awareness.clientID) continue;
      const e = parseEntry((state as { pointer?: unknown }).pointer);
      if (!e) continue;
      present.add(client);
      const before = this.seen.get(client);
      // A window that has just appeared with its laser off turns nobody's off.
      if (before ? before.laser !== e.laser : e.laser) laser = e.laser;
      if (before ? before.pos?.x !== e.pos?.x || before.pos?.y !== e.pos?.y : e.pos) {
        pos = e.pos;
        moved = true;
        this.posFrom = client;
      }
      spot ||= e.spot;
      this.seen.set(client, e);
    }
    for (const client of this.seen.keys()) {
      if (present.has(client)) continue;
      this.seen.delete(client);
      if (client === this.posFrom) {
        pos = null;
        moved = true;
      }
    }
    const toggled = laser !== this.state.laser;
    if (!toggled && !moved && spot === this.held.there) return;
    this.state.pos = pos;
    this.held.there = spot;
    if (!toggled) {
      this.state.spot = this.held.here || spot;
      return this.show();
    }
    this.state.laser = laser;
    this.actions.refresh('laser');
    this.publish(); // this window's entry says the laser as it is now, so its own next toggle is seen
  }

  /** Draws the state (loading the pictures the first time there is something to draw). */
  private show(): void {
    if (this.view) return this.view.render(this.state);
    if (!this.state.laser && !this.state.spot) return;
    this.loading ??= import('./pointer-view').then(({ PointerView }) => {
      const view = new PointerView(this.box, this.overlay);
      if (this.destroyed) view.destroy();
      else this.view = view;
      return view;
    });
    void this.loading.then((v) => this.view === v && v.render(this.state));
  }

  destroy(): void {
    cancelAnimationFrame(this.frame);
    window.removeEventListener('pointermove', this.onMove);
    window.removeEventListener('keyup', this.onKeyUp);
    window.removeEventListener('blur', this.onBlur);
    for (const off of this.offs) off();
    this.destroyed = true;
    this.view?.destroy();
    this.view = null;
    this.loading = null;
  }
}
