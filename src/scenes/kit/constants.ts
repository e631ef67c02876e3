// Constants shared by every scene: the slides' axis colours (x red, y green, z blue), the accents,
// and the degree → radian factor for per-frame code (src/math's toRadians elsewhere).
export const AXIS_X = '#d62728';
export const AXIS_Y = '#2ca02c';
export const AXIS_Z = '#1f77b4';
export const AXIS_COLORS = [AXIS_X, AXIS_Y, AXIS_Z] as const;
/** Highlight for a result, a moving object, or "the thing to look at". */
export const ACCENT = '#e36209';
/** Secondary: references, ghosts, before-states. */
export const PURPLE = '#8250df';
export const GREY = '#8c959f';
/** A third series colour (shortest way, products, sums). */
export const TEAL = '#1b7c83';

/** Radians per degree. */
export const RAD = Math.PI / 180;
