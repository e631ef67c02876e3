// Writes the deck's URL through the History API within the browsers' rate limits: Chrome ignores
// calls (with a console warning) past about 200 in 10 s, Safari throws past 100 in 30 s.
// - A move after a quiet moment pushes a history entry at once. Moves that follow within BURST_MS
//   update that same entry, so a burst of moves is one entry and Back leaves the burst.
// - Calls are spaced by MIN_GAP_MS (so a burst of any length stays under BUDGET) and counted over
//   WINDOW_MS; beyond BUDGET the write waits. A call that throws is retried later. Only the
//   latest URL is written, so the URL lags a burst by at most MIN_GAP_MS and always lands.

/** Moves closer together than this belong to one history entry. */
export const BURST_MS = 700;
const MIN_GAP_MS = 400;
const WINDOW_MS = 30_000;
/** Calls allowed per WINDOW_MS: under Safari's 100 and Chrome's 200 per 10 s. */
export const BUDGET = 80;
const RETRY_MS = 1000;

/** The part of `window` used here (unit tests pass a fake). */
export interface HistoryTarget {
  readonly history: Pick<History, 'pushState' | 'replaceState' | 'state'>;
  readonly location: { readonly hash: string };
}

export class HistoryWriter {
  private pending: { url: string; push: boolean } | null = null;
  private lastMove = -Infinity;
  /** When each recent call was made (oldest first). */
  private readonly calls: number[] = [];
  private timer: ReturnType<typeof setTimeout> | null = null;

  constructor(private readonly target: HistoryTarget = window) {}

  /** The deck moved to another slide: `url` becomes the current entry (a new one after a quiet moment). */
  navigate(url: string): void {
    const now = Date.now();
    const push = now - this.lastMove > BURST_MS || this.pending?.push === true;
    this.lastMove = now;
    this.pending = { url, push };
    this.flush();
  }

  /** `url` replaces the current entry (scene state, a corrected hash). */
  replace(url: string): void {
    this.pending = { url, push: this.pending?.push === true };
    this.flush();
  }

  /** The browser moved (back, forward, a typed hash): drop what was not written yet. */
  cancel(): void {
    this.pending = null;
    this.clearTimer();
  }

  /** Writes now, whatever the spacing (the page is going away), if the budget allows. */
  flushNow(): void {
    this.flush(true);
  }

  private flush(urgent = false): void {
    this.clearTimer();
    const p = this.pending;
    if (!p) return;
    if (p.url === this.target.location.hash) {
      this.pending = null;
      return;
    }
    const now = Date.now();
    while (this.calls.length && now - this.calls[0] >= WINDOW_MS) this.calls.shift();
    const gapWait = urgent ? 0 : (this.calls.at(-1) ?? -Infinity) + MIN_GAP_MS - now;
    const budgetWait = this.calls.length >= BUDGET ? this.calls[0] + WINDOW_MS - now : 0;
    const wait = Math.max(gapWait, budgetWait);
    if (wait > 0) return this.later(wait);
    this.calls.push(now);
    try {
      if (p.push) this.target.history.pushState(null, '', p.url);
      else this.target.history.replaceState(this.target.history.state, '', p.url);
      this.pending = null;
    } catch {
      // Refused (Safari's limit, or a sandbox): keep it and try again in a moment.
      this.later(RETRY_MS);
    }
  }

  private later(ms: number): void {
    this.timer = setTimeout(() => this.flush(), ms);
  }

  private clearTimer(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
  }

  destroy(): void {
    this.cancel();
  }
}
