// The instructor's tools for the lecture hall, built for either window and torn down together:
// ink (D, a stylus any time, Ctrl+Z), the laser pointer (L) and spotlight (hold X), the room's QR
// code (Q), scene focus (Z), and the presenting aids (wake lock, idle cursor). The two windows share ink, pointer
// QR and focus over the deck's channel.
import '../styles/hall.css';
import type { Deck } from './deck';
import type { KeyboardController } from './keyboard';
import type { ActionName } from './shortcuts';
import type { Role, SyncController } from './sync';
import type { Toolbar } from './toolbar';
import type { PresenterView } from './presenter-view';
import { InkController } from './ink/controller';
import { PointerController } from './pointer';
import { QrController } from './qr';
import { FocusController } from './focus';
import { WakeLockController } from './wake-lock';
import { IdleCursorController } from './idle-cursor';

export type HallAction = Extract<ActionName, 'draw' | 'undo' | 'laser' | 'spotlight' | 'qr' | 'focus'>;

export interface HallContext {
  readonly role: Role;
  readonly deck: Deck;
  readonly keyboard: KeyboardController;
  readonly sync: SyncController;
  readonly toolbar: Toolbar;
  /** Presenter window: its preview of the current slide (the tools' box and overlay). */
  readonly preview: PresenterView | null;
  /** Audience window: false while the slides are not 16:9 frames (the phone reading layout). */
  slideBox?(): boolean;
}

export class HallTools {
  readonly ink: InkController;
  readonly pointer: PointerController;
  readonly qr: QrController;
  readonly focus: FocusController;
  private readonly wake: WakeLockController;
  private readonly cursor: IdleCursorController | null;

  constructor(ctx: HallContext) {
    const { deck, keyboard, sync, toolbar, preview } = ctx;
    // The current slide's 16:9 box in this window: its section, or the presenter's preview.
    const box = (): Element | null => (preview ? preview.currentFrame : ctx.slideBox?.() === false ? null : deck.section);
    const overlay = preview ? (el: Element) => preview.overlayCurrent(el) : null;
    this.ink = new InkController(deck, keyboard, sync, {
      target: (t) => {
        const b = box();
        return b && t instanceof Node && b.contains(t) ? { box: b, slide: deck.state.index + 1 } : null;
      },
      overlay,
      onMode: (on) => toolbar.setPressed('draw', on),
    });
    this.pointer = new PointerController(sync, box, overlay, (on) => toolbar.setPressed('laser', on));
    this.qr = new QrController(ctx.role, keyboard, sync, (open) => toolbar.setPressed('qr', open));
    this.focus = new FocusController(ctx.role, deck, keyboard, sync, preview?.currentFrame ?? null, () => ctx.slideBox?.() !== false);
    this.wake = new WakeLockController(() => ctx.role === 'presenter' || sync.presenterConnected);
    this.cursor = ctx.role === 'audience' ? new IdleCursorController(deck.root) : null;
  }

  run(action: HallAction): void {
    switch (action) {
      case 'draw':
        return this.ink.toggleDraw();
      case 'undo':
        return this.ink.undo();
      case 'laser':
        return this.pointer.toggleLaser();
      case 'spotlight':
        return this.pointer.spotlight(true);
      case 'qr':
        return this.qr.toggle();
      case 'focus':
        return this.focus.toggle();
    }
  }

  /** A presenter window connected: the screen stays on, and it learns which tools are on. */
  presenterConnected(): void {
    this.wake.update();
    this.pointer.announce();
    this.qr.announce();
    this.focus.announce();
  }

  destroy(): void {
    this.ink.destroy();
    this.pointer.destroy();
    this.qr.destroy();
    this.focus.destroy();
    this.wake.destroy();
    this.cursor?.destroy();
  }
}
