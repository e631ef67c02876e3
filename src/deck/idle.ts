// Waiting for an idle browser, the one way the deck does it: requestIdleCallback where there is
// one, else (Safari before 18) a short timer of the caller's choosing.

/** Calls `fn` once the browser is idle (at the latest after `timeout` ms, if given); returns the cancel function. */
export function onIdle(fn: () => void, { timeout, fallbackMs = 50 }: { timeout?: number; fallbackMs?: number } = {}): () => void {
  if (typeof requestIdleCallback === 'function') {
    const id = requestIdleCallback(fn, timeout === undefined ? undefined : { timeout });
    return () => cancelIdleCallback(id);
  }
  const id = setTimeout(fn, fallbackMs);
  return () => clearTimeout(id);
}

/** Resolves once the browser is idle (see onIdle). */
export function whenIdle(options?: { timeout?: number; fallbackMs?: number }): Promise<void> {
  return new Promise((resolve) => onIdle(resolve, options));
}
