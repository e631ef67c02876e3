// The one throttle of the scene kit: KaTeX readouts are re-typeset at most every `ms` while a
// drag or a play button changes the state every frame (typesetting each frame would cost more than
// drawing it), and always once more at the end, so the last state is what stays on screen.

/** The readout interval while the state changes every frame, ms. */
export const READOUT_INTERVAL_MS = 90;

/** Trailing calls waiting to run, across every throttle (the runtime reports whether scenes have settled). */
let waiting = 0;

/** True while some throttled call is still to run. */
export function throttlesPending(): boolean {
  return waiting > 0;
}

/** `fn` at most once per `ms`: at once when quiet long enough, else once more at the end (trailing). `cancel()` drops a pending call. */
export function throttle(fn: () => void, ms = READOUT_INTERVAL_MS): { (): void; cancel(): void } {
  let last = -Infinity;
  let timer = 0;
  const run = () => {
    if (timer) waiting--;
    timer = 0;
    last = performance.now();
    fn();
  };
  const call = () => {
    const wait = last + ms - performance.now();
    if (wait <= 0 && !timer) run();
    else if (!timer) {
      timer = window.setTimeout(run, Math.max(0, wait));
      waiting++;
    }
  };
  call.cancel = () => {
    if (timer) {
      window.clearTimeout(timer);
      waiting--;
    }
    timer = 0;
  };
  return call;
}
