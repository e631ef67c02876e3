// The scenes under prefers-contrast: more: every line, arrow and surface drawn in a palette colour
// (constants.ts PALETTE) is drawn in that colour's text shade instead, the theme's --tx-* that
// base.css makes 7:1 or more when more contrast is asked for. A stage recolours its scene just
// before each draw (a scene may set a palette colour at any time: a ring's axis, a selection), and
// reads the shades again on a theme change. Without the preference it does nothing at all.
import { Color, type Material, type Object3D } from 'three';
import { PALETTE } from './constants';

/** Whether the reader asked for more contrast (read once, when a stage is made: a change applies from the next scene). */
export function moreContrast(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(prefers-contrast: more)').matches;
}

const PALETTE_HEX = Object.entries(PALETTE).map(([name, hex]) => ({ name, hex: new Color(hex).getHex() }));

export class ContrastInks {
  readonly on = moreContrast();
  /** A palette colour, or a shade one was drawn in before (another theme's), as 0xrrggbb → the shade to draw it in now. */
  private readonly shades = new Map<number, Color>();
  /** Each palette colour's shade now, by name. */
  private readonly current = new Map<string, Color>();

  private readonly recolour = (m: Material) => {
    const c = (m as Material & { color?: Color }).color;
    if (!c) return;
    const to = this.shades.get(c.getHex());
    if (to && !c.equals(to)) c.copy(to);
  };

  private readonly visit = (o: Object3D) => {
    const m = (o as Object3D & { material?: Material | Material[] }).material;
    if (Array.isArray(m)) m.forEach(this.recolour);
    else if (m) this.recolour(m);
  };

  /** Reads the shades from `element`'s custom properties (the scene's viewport). */
  constructor(private readonly element: HTMLElement) {
    this.refresh();
  }

  /** The theme changed: the shades again (materials in the old ones follow at the next draw). */
  refresh(): void {
    if (!this.on) return;
    const cs = getComputedStyle(this.element);
    for (const { name, hex } of PALETTE_HEX) {
      const value = cs.getPropertyValue(`--tx-${name}`).trim();
      if (!value) continue;
      const shade = new Color(value);
      const before = this.current.get(name);
      this.shades.set(hex, shade);
      if (before) this.shades.set(before.getHex(), shade);
      this.current.set(name, shade);
    }
  }

  /** Recolours what is under `root` (before a draw; nothing is allocated). */
  apply(root: Object3D): void {
    if (this.on) root.traverse(this.visit);
  }
}
