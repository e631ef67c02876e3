// A play button's animation: a value runs from 0 to 1 over a few seconds and stops by itself;
// with prefers-reduced-motion it jumps straight to the end.
import type { SceneHost } from '../types';

/**
 * A play animation of `duration` seconds: `frame(p)` with p going 0 → 1, then `end()`; it stops by
 * itself. With reduced motion it jumps straight to p = 1. Returns a function that stops it early.
 */
export function playFor(host: SceneHost, duration: number, frame: (p: number) => void, end: () => void): () => void {
  if (host.reducedMotion) {
    frame(1);
    end();
    return () => {};
  }
  let elapsed = 0;
  let running = true;
  frame(0);
  const stop = host.animate((dt) => {
    if (!running) return false;
    elapsed += dt;
    const p = Math.min(1, elapsed / duration);
    frame(p);
    if (p >= 1) {
      running = false;
      end();
      return false;
    }
    return true;
  });
  return () => {
    if (!running) return;
    running = false;
    stop();
    end();
  };
}
