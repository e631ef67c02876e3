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
/** References and before-states in grey (3.4:1 on white, 5.6:1 on the dark background). */
export const GREY = '#848d97';
/** A third series colour (shortest way, products, sums). */
export const TEAL = '#1b7c83';
/** A vector made of others (b, r̂ × b, v₁ × v₂) and the axis it gives. */
export const GOLD = '#bf8700';
/** Two more series colours (sphere-paths' six methods). */
export const OCHRE = '#9a6700';
export const PINK = '#bf3989';

/**
 * The colours the scenes draw lines, arrows and paths in, by name. Each reads at 3:1 or more on the
 * scene's background in both themes (WCAG 1.4.11; tests/browser/scene-walk.test.ts measures
 * them as drawn); with prefers-contrast: more the kit draws them in their text shades (kit/contrast.ts).
 */
export const PALETTE: Readonly<Record<string, string>> = {
  x: AXIS_X,
  y: AXIS_Y,
  z: AXIS_Z,
  accent: ACCENT,
  purple: PURPLE,
  grey: GREY,
  teal: TEAL,
  gold: GOLD,
  ochre: OCHRE,
  pink: PINK,
};

/**
 * Each colour as text (labels, readouts): the theme's shade of it that reads at 4.5:1 or more on
 * the scene's background, and on the light tints drawn under labels (base.css sets --tx-* for both
 * themes, and stronger ones for prefers-contrast: more); the shapes keep the colour itself.
 */
const TEXT_VARS: Readonly<Record<string, string>> = Object.fromEntries(Object.entries(PALETTE).map(([name, c]) => [c, `--tx-${name}`]));
/** The custom properties that hold the text shades (a static copy of a panel freezes them). */
export const TEXT_COLOR_PROPERTIES = Object.values(TEXT_VARS);

/** Colour `c` for text: its readable shade in the current theme (a colour of no shade is itself). */
export function textColor(c: string): string {
  const v = TEXT_VARS[c.toLowerCase()];
  return v ? `var(${v})` : c;
}

/** Radians per degree. */
export const RAD = Math.PI / 180;
