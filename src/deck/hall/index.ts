// The instructor's tools for the lecture hall, built for either window and torn down together:
// ink (D, a stylus any time, Ctrl+Z), the laser pointer (L) and spotlight (hold X), the room's QR
// code (Q), scene focus (Z), and the presenting aids (wake lock, idle cursor). Each registers its
// own actions; the two windows share ink, pointer, QR and focus over the deck's channel.
import './hall.css';
import type { Deck } from '../deck';
import type { Actions } from '../actions';
import type { KeyboardController } from '../keyboard';
import type { Role, SyncController } from '../sync';
import type { PresenterView } from '../presenter-view';
import { InkController } from '../ink/controller';
import { PointerController } from './pointer';
import { QrController } from './qr';
import { FocusController } from './focus';
import { WakeLockController } from './wake-lock';
import { IdleCursorController } from './idle-cursor';

export interface HallContext {
  readonly role: Role;
  readonly deck: Deck;
  readonly actions: Actions;
  readonly keyboard: KeyboardController;
  readonly sync: SyncController;
  /** Presenter window: its preview of the current slide (the tools' box and overlay). */
  readonly preview: PresenterView | null;
  /** Audience window: false while the slides are not 16:9 frames (the phone reading layout). */
  slideBox?(): boolean;
  /** The students' link while a class is open (Q shows its code), else null. */
  classLink?(): string | null;
}

export class HallTools {
  private readonly ink: InkController;
  private readonly pointer: PointerController;
  private readonly qr: QrController;
  private readonly focus: FocusController;
  private readonly wake: WakeLockController;
  private readonly cursor: IdleCursorController | null;
  private readonly offPresenter: () => void;

  constructor(ctx: HallContext) {
    const { deck, actions, keyboard, sync, preview } = ctx;
    // The current slide's 16:9 box in this window: its section, or the presenter's preview.
    const box = (): Element | null => (preview ? preview.currentFrame : ctx.slideBox?.() === false ? null : deck.section);
    const overlay = preview ? (el: Element) => preview.overlayCurrent(el) : null;
    this.ink = new InkController(deck, actions, keyboard, sync, {
      target: (t) => {
        const b = box();
        return b && t instanceof Node && b.contains(t) ? { box: b, slide: deck.state.index + 1 } : null;
      },
      overlay,
    });
    this.pointer = new PointerController(actions, sync, box, overlay);
    this.qr = new QrController(ctx.role, actions, keyboard, sync, () => ctx.classLink?.() ?? null);
    this.focus = new FocusController(ctx.role, deck, actions, keyboard, sync, () => ctx.slideBox?.() !== false);
    this.wake = new WakeLockController(() => ctx.role === 'presenter' || sync.presenterConnected);
    this.cursor = ctx.role === 'audience' ? new IdleCursorController(deck.root) : null;
    // A presenter window connected: the screen stays on, and it learns which tools are on.
    this.offPresenter = sync.onPresenter(() => {
      this.wake.update();
      this.qr.announce();
    });
  }

  destroy(): void {
    this.offPresenter();
    this.ink.destroy();
    this.pointer.destroy();
    this.qr.destroy();
    this.focus.destroy();
    this.wake.destroy();
    this.cursor?.destroy();
  }
}
