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

/**
 * Each colour as text (labels, readouts): the theme's shade of it that reads at 4.5:1 or more on
 * the scene's background (base.css sets --tx-* for both themes); the shapes keep the colour itself.
 */
const TEXT_VARS: Readonly<Record<string, string>> = {
  [AXIS_X]: '--tx-x',
  [AXIS_Y]: '--tx-y',
  [AXIS_Z]: '--tx-z',
  [ACCENT]: '--tx-accent',
  [PURPLE]: '--tx-purple',
  [GREY]: '--tx-grey',
  [TEAL]: '--tx-teal',
};
/** The custom properties that hold the text shades (a static copy of a panel freezes them). */
export const TEXT_COLOR_PROPERTIES = Object.values(TEXT_VARS);

/** Colour `c` for text: its readable shade in the current theme (a colour of no shade is itself). */
export function textColor(c: string): string {
  const v = TEXT_VARS[c.toLowerCase()];
  return v ? `var(${v})` : c;
}

/** Radians per degree. */
export const RAD = Math.PI / 180;
