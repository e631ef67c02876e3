// What the deck does when the browser reports the network back: try again what failed offline.
// Once is not enough: a request begun offline can still be failing just after the `online` event,
// and a load that joins it (a module already being fetched) fails with it; so the retry runs at
// the event and twice more a moment later. Each retry is a no-op when nothing is left to load.

/** How long after the `online` event the retry runs again, ms. */
export const RETRY_AFTER_ONLINE_MS = [1000, 3000] as const;

/** Calls `retry` on every `online` event and again RETRY_AFTER_ONLINE_MS later; returns the remover. */
export function onNetworkBack(retry: () => void): () => void {
  let timers: number[] = [];
  const clear = () => timers.splice(0).forEach((t) => window.clearTimeout(t));
  const back = () => {
    clear();
    retry();
    timers = RETRY_AFTER_ONLINE_MS.map((ms) => window.setTimeout(retry, ms));
  };
  window.addEventListener('online', back);
  return () => {
    window.removeEventListener('online', back);
    clear();
  };
}
