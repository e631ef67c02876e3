// Idle cursor controller: the mouse cursor hides after 2 s of stillness over the slide, as video
// players do, and comes back on the next move. Only over the deck: the toolbar and dialogs keep it.
import { setMode } from '../shell';

export const IDLE_MS = 2000;

export class IdleCursorController {
  private timer = 0;
  private readonly onMove = (e: PointerEvent) => {
    if (e.pointerType !== 'mouse') return;
    this.show();
    const over = e.target instanceof Node && this.root.contains(e.target);
    if (over) this.timer = window.setTimeout(() => setMode('cursor-hidden', true), IDLE_MS);
  };

  constructor(private readonly root: HTMLElement) {
    window.addEventListener('pointermove', this.onMove, { passive: true });
    window.addEventListener('pointerdown', this.onMove, { passive: true });
  }

  private show(): void {
    window.clearTimeout(this.timer);
    setMode('cursor-hidden', false);
  }

  destroy(): void {
    window.removeEventListener('pointermove', this.onMove);
    window.removeEventListener('pointerdown', this.onMove);
    this.show();
  }
}
