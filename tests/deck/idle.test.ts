// The deck's one way of waiting for an idle browser (src/deck/idle.ts): requestIdleCallback where
// there is one, else a timer; both cancellable.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { onIdle, whenIdle } from '../../src/deck/idle';

describe('onIdle', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => {
    vi.useRealTimers();
    vi.unstubAllGlobals();
  });

  it('without requestIdleCallback (Safari before 18), runs after the fallback delay, and not once cancelled', () => {
    vi.stubGlobal('requestIdleCallback', undefined);
    const ran: string[] = [];
    onIdle(() => ran.push('a'), { fallbackMs: 30 });
    const cancel = onIdle(() => ran.push('b'), { fallbackMs: 30 });
    cancel();
    vi.advanceTimersByTime(29);
    expect(ran).toEqual([]);
    vi.advanceTimersByTime(1);
    expect(ran).toEqual(['a']);
    vi.advanceTimersByTime(1000);
    expect(ran).toEqual(['a']);
  });

  it('with requestIdleCallback, hands it the timeout and cancels through cancelIdleCallback', () => {
    const queued = new Map<number, { fn: () => void; timeout?: number }>();
    let next = 1;
    vi.stubGlobal('requestIdleCallback', (fn: () => void, o?: { timeout?: number }) => {
      queued.set(next, { fn, timeout: o?.timeout });
      return next++;
    });
    vi.stubGlobal('cancelIdleCallback', (id: number) => queued.delete(id));
    const ran: string[] = [];
    onIdle(() => ran.push('a'), { timeout: 500 });
    onIdle(() => ran.push('b'))();
    expect([...queued.values()].map((q) => q.timeout)).toEqual([500]);
    for (const q of queued.values()) q.fn();
    expect(ran).toEqual(['a']);
    vi.advanceTimersByTime(1000); // no timer of its own besides
    expect(ran).toEqual(['a']);
  });

  it('whenIdle resolves once idle', async () => {
    vi.stubGlobal('requestIdleCallback', undefined);
    let done = false;
    void whenIdle({ fallbackMs: 200 }).then(() => (done = true));
    await vi.advanceTimersByTimeAsync(199);
    expect(done).toBe(false);
    await vi.advanceTimersByTimeAsync(1);
    expect(done).toBe(true);
  });
});
