// Touch controller: a horizontal swipe runs the next or previous action. Drags that start inside
// a scene, an exercise or a form control belong to them, not to the deck.
import type { Actions } from './actions';
import { tr } from '../i18n/text';

const MIN_DISTANCE = 50;
const NO_SWIPE = '.scene-host, .exercise, input, textarea, select, button, .lil-gui, pre';

export class TouchController {
  private start: { x: number; y: number; t: number } | null = null;
  private readonly onStart = (e: TouchEvent) => {
    const target = e.target instanceof Element ? e.target : null;
    this.start =
      e.touches.length === 1 && !target?.closest(NO_SWIPE) ? { x: e.touches[0].clientX, y: e.touches[0].clientY, t: e.timeStamp } : null;
  };
  private readonly onEnd = (e: TouchEvent) => {
    const s = this.start;
    this.start = null;
    if (!s || e.changedTouches.length !== 1) return;
    const dx = e.changedTouches[0].clientX - s.x;
    const dy = e.changedTouches[0].clientY - s.y;
    if (Math.abs(dx) < MIN_DISTANCE || Math.abs(dx) < 1.5 * Math.abs(dy) || e.timeStamp - s.t > 1000) return;
    this.actions.run(dx < 0 ? 'next' : 'prev', 'touch');
  };
  private readonly offHelp: () => void;

  constructor(
    private readonly actions: Actions,
    private readonly root: HTMLElement,
  ) {
    root.addEventListener('touchstart', this.onStart, { passive: true });
    root.addEventListener('touchend', this.onEnd, { passive: true });
    this.offHelp = actions.describe({
      keyLabel: tr('스와이프', 'Swipe'),
      help: tr('터치 화면에서 이전/다음', 'Previous / next on a touch screen'),
    });
  }

  destroy(): void {
    this.offHelp();
    this.root.removeEventListener('touchstart', this.onStart);
    this.root.removeEventListener('touchend', this.onEnd);
  }
}
