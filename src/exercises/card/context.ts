// What every part of one exercise card shares: its element ids, its listeners' abort signal, its
// timers (all cleared by dispose) and its live region.
import { h } from './dom';
import type { Notify } from '../progress';

let uid = 0;

export class CardContext {
  private readonly abort = new AbortController();
  private readonly timers = new Set<number>();
  private readonly n = ++uid;
  private disposed = false;
  /** The visually hidden live region that speaks the card's verdicts. */
  readonly live: HTMLElement;

  /** `notify`: the deck's notices, for what the card cannot say inside itself (progress not saved). */
  constructor(readonly notify: Notify = () => {}) {
    this.live = h('div', 'ex-sr');
    this.live.setAttribute('aria-live', 'polite');
    this.live.setAttribute('aria-atomic', 'true');
  }

  /** Aborts when the card is disposed: pass it to every addEventListener. */
  get signal(): AbortSignal {
    return this.abort.signal;
  }

  get isDisposed(): boolean {
    return this.disposed;
  }

  /** A page-unique element id for part `s` of this card. */
  id(s: string): string {
    return `ex-${this.n}-${s}`;
  }

  /** Runs `fn` after `ms` unless the card is disposed first; returns the timer for `cancel`. */
  later(fn: () => void, ms: number): number {
    const t = window.setTimeout(() => {
      this.timers.delete(t);
      if (!this.disposed) fn();
    }, ms);
    this.timers.add(t);
    return t;
  }

  cancel(t: number): void {
    window.clearTimeout(t);
    this.timers.delete(t);
  }

  /** Speaks `text` (cleared first, so the same message is announced again). */
  announce(text: string): void {
    this.live.textContent = '';
    this.later(() => {
      this.live.textContent = text;
    }, 30);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.abort.abort();
    for (const t of this.timers) window.clearTimeout(t);
    this.timers.clear();
  }
}
