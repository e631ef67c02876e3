import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { BUDGET, BURST_MS, HistoryWriter, type HistoryTarget } from '../../src/deck/history';

/** A session history: entries, the current one, and every call made. */
function fakeWindow(limit = Infinity) {
  const entries = ['#/1'];
  let at = 0;
  const calls: number[] = [];
  const target: HistoryTarget & { entries: string[]; calls: number[] } = {
    entries,
    calls,
    location: {
      get hash() {
        return entries[at];
      },
    },
    history: {
      state: null,
      pushState: (_s: unknown, _t: string, url?: string | URL | null) => {
        if (calls.length >= limit) throw new DOMException('too many', 'SecurityError');
        calls.push(Date.now());
        entries.splice(++at, Infinity, String(url));
      },
      replaceState: (_s: unknown, _t: string, url?: string | URL | null) => {
        if (calls.length >= limit) throw new DOMException('too many', 'SecurityError');
        calls.push(Date.now());
        entries[at] = String(url);
      },
    },
  };
  return target;
}

describe('HistoryWriter', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());

  it('pushes a move at once; a burst of 500 moves becomes one entry naming the last slide', () => {
    const w = fakeWindow();
    const h = new HistoryWriter(w);
    h.navigate('#/2');
    expect(w.entries).toEqual(['#/1', '#/2']);
    for (let i = 0; i < 500; i++) {
      h.navigate(`#/${3 + (i % 40)}`);
      vi.advanceTimersByTime(5);
    }
    vi.advanceTimersByTime(1000);
    expect(w.entries).toEqual(['#/1', `#/${3 + (499 % 40)}`]);
    expect(w.calls.length).toBeLessThanOrEqual(10);
  });

  it('gives moves a quiet moment apart an entry each', () => {
    const w = fakeWindow();
    const h = new HistoryWriter(w);
    for (const n of [2, 3, 4]) {
      h.navigate(`#/${n}`);
      vi.advanceTimersByTime(BURST_MS + 1);
    }
    expect(w.entries).toEqual(['#/1', '#/2', '#/3', '#/4']);
  });

  it('stays within its budget over a long burst and still lands the last URL', () => {
    const w = fakeWindow();
    const h = new HistoryWriter(w);
    for (let i = 0; i < 6000; i++) {
      h.navigate(`#/${(i % 90) + 2}`);
      vi.advanceTimersByTime(10); // a minute of moves, 100 per second
    }
    vi.advanceTimersByTime(1000);
    for (let i = 0; i < w.calls.length; i++)
      expect(w.calls.filter((t) => t > w.calls[i] - 30_000 && t <= w.calls[i]).length).toBeLessThanOrEqual(BUDGET);
    expect(w.location.hash).toBe(`#/${(5999 % 90) + 2}`);
  });

  it('retries a call the browser refused, and never throws', () => {
    const w = fakeWindow(0); // refuses everything
    const h = new HistoryWriter(w);
    expect(() => h.navigate('#/7')).not.toThrow();
    expect(w.location.hash).toBe('#/1');
    (w.history as { pushState: unknown }).pushState = (_s: unknown, _t: string, url: string) => w.entries.push(url);
    vi.advanceTimersByTime(1500);
    expect(w.entries.at(-1)).toBe('#/7');
  });

  it('drops a pending write when the browser moves (back/forward), and skips writing the URL already shown', () => {
    const w = fakeWindow();
    const h = new HistoryWriter(w);
    h.navigate('#/2');
    h.navigate('#/3'); // pending (spacing)
    h.cancel();
    vi.advanceTimersByTime(2000);
    expect(w.entries).toEqual(['#/1', '#/2']);
    h.replace('#/2');
    expect(w.calls).toHaveLength(1);
  });
});
