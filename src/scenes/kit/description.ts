// A scene's state in words, for screen readers: the text of the scene's describe() (Korean, one or
// two sentences built from its logic) kept in the panel as text, in two visually hidden elements:
// - the description, always current (rewritten with the readout), which the viewport is described
//   by (aria-describedby) and a screen reader reads where it sits, first in the readout;
// - a polite live region that speaks it after the user changes something: at most once a second,
//   the final state always (a last call is never dropped), never while a play button's animation
//   runs (the end state once it stops). It starts empty: mounting a scene announces nothing.
import { addDescribedBy, removeDescribedBy } from './described-by';
import type { SceneHost } from '../types';

/** At most one announcement per this many ms while the state keeps changing (a slider dragged). */
export const ANNOUNCE_INTERVAL_MS = 1000;
/** The first announcement after a quiet spell waits this long: a burst of key presses is spoken once. */
export const ANNOUNCE_DELAY_MS = 300;

let uid = 0;

export class SceneDescription {
  private readonly text: HTMLElement;
  private readonly live: HTMLElement;
  /** The text last announced (at first the mount's, which is not announced). */
  private told: string;
  private timer = 0;
  private last = -Infinity;

  constructor(
    private readonly host: SceneHost,
    private readonly describe: () => string,
  ) {
    const hidden = (cls: string) => Object.assign(document.createElement('p'), { className: `visually-hidden ${cls}` });
    this.text = hidden('scene-description');
    this.text.id = `scene-description-${++uid}`;
    this.live = hidden('scene-announcer');
    this.live.setAttribute('aria-live', 'polite');
    this.live.setAttribute('aria-atomic', 'true');
    host.readout.prepend(this.text, this.live);
    addDescribedBy(host.viewport, this.text.id, true); // the state first, then the keys' hint
    this.told = this.refresh();
  }

  /** Writes the description as it is now (unchanged text is left alone); returns it. */
  refresh(): string {
    const t = this.describe();
    if (this.text.textContent !== t) this.text.textContent = t;
    return t;
  }

  /** The user changed the state: it is announced soon (at most once per ANNOUNCE_INTERVAL_MS). */
  changed(): void {
    if (this.timer) return;
    const wait = Math.max(ANNOUNCE_DELAY_MS, this.last + ANNOUNCE_INTERVAL_MS - performance.now());
    this.timer = window.setTimeout(this.announce, wait);
  }

  /** A play started: nothing waiting is announced (its end calls changed() again). */
  hold(): void {
    window.clearTimeout(this.timer);
    this.timer = 0;
  }

  private readonly announce = () => {
    this.timer = 0;
    const t = this.refresh();
    if (t === this.told) return; // back where the user last heard it (or a theme change): nothing new to say
    this.told = t;
    this.last = performance.now();
    this.live.textContent = t;
  };

  dispose(): void {
    this.hold();
    this.text.remove();
    this.live.remove();
    removeDescribedBy(this.host.viewport, this.text.id);
  }
}
