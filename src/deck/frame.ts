// The slide's logical frame (1280×720) under a pointer: the instructor's tools (ink, laser) keep
// positions in it, so they land on the same spot in every window, at every size and in print.
import { SLIDE_HEIGHT, SLIDE_WIDTH } from './scale';

/**
 * The point of `box`'s 1280×720 frame at client (x, y): null when it is outside the box, or with
 * `clamp` the nearest point on its edge (a stroke that leaves the slide runs along the edge).
 */
export function framePoint(box: Element, clientX: number, clientY: number, clamp = false): { x: number; y: number } | null {
  const r = box.getBoundingClientRect();
  if (!r.width || !r.height) return null;
  const x = ((clientX - r.left) / r.width) * SLIDE_WIDTH;
  const y = ((clientY - r.top) / r.height) * SLIDE_HEIGHT;
  if (clamp) return { x: Math.max(0, Math.min(SLIDE_WIDTH, x)), y: Math.max(0, Math.min(SLIDE_HEIGHT, y)) };
  return x >= 0 && x <= SLIDE_WIDTH && y >= 0 && y <= SLIDE_HEIGHT ? { x, y } : null;
}

/** The client position of frame point (x, y) in `box`, and the box's scale (client px per logical px). */
export function clientPoint(box: Element, x: number, y: number): { x: number; y: number; scale: number } {
  const r = box.getBoundingClientRect();
  return { x: r.left + (x / SLIDE_WIDTH) * r.width, y: r.top + (y / SLIDE_HEIGHT) * r.height, scale: r.width / SLIDE_WIDTH };
}
