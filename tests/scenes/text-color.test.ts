import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { ACCENT, AXIS_Y, PALETTE, TEXT_COLOR_PROPERTIES, textColor } from '../../src/scenes/kit/constants';

/** WCAG's contrast ratio of two #rrggbb colours. */
function contrast(a: string, b: string): number {
  const lum = (hex: string) => {
    const [r, g, bl] = [1, 3, 5]
      .map((i) => parseInt(hex.slice(i, i + 2), 16) / 255)
      .map((c) => (c <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4));
    return 0.2126 * r + 0.7152 * g + 0.0722 * bl;
  };
  const [hi, lo] = [lum(a), lum(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
}

/** The custom properties a block of base.css sets (its first rule whose selector matches). */
function block(css: string, selector: RegExp): Record<string, string> {
  const body = new RegExp(`${selector.source}\\s*\\{([^}]*)\\}`).exec(css)?.[1] ?? '';
  return Object.fromEntries(Array.from(body.matchAll(/(--[\w-]+):\s*(#[0-9a-f]{6})/gi), (m) => [m[1], m[2].toLowerCase()]));
}

describe('scene colours as text', () => {
  it('a scene colour as text is its theme shade; any other colour is itself', () => {
    expect(textColor(ACCENT)).toBe('var(--tx-accent)');
    expect(textColor(AXIS_Y.toUpperCase())).toBe('var(--tx-y)');
    expect(textColor('#123456')).toBe('#123456');
    expect(textColor('')).toBe('');
  });

  // Light: 6:1, so that a label keeps 4.5:1 over the light tints drawn under it (measured as drawn
  // by tests/browser/scene-walk.test.ts). Dark: 4.5:1. More contrast asked for: 7:1 in both.
  it('every shade reads on the scene background: 6:1 light, 4.5:1 dark, 7:1 with prefers-contrast: more', () => {
    const css = readFileSync('src/styles/base.css', 'utf8');
    const more = css.slice(css.indexOf('@media (prefers-contrast: more)'));
    const light = block(css, /:root/);
    const dark = { ...light, ...block(css, /:root\[data-theme='dark'\]/) };
    const themes = [
      { name: 'light', theme: light, min: 6 },
      { name: 'dark', theme: dark, min: 4.5 },
      { name: 'light, more contrast', theme: { ...light, ...block(more, /:root/) }, min: 7 },
      { name: 'dark, more contrast', theme: { ...dark, ...block(more, /:root\[data-theme='dark'\]/) }, min: 7 },
    ];
    for (const { name, theme, min } of themes) {
      expect(theme['--scene-bg'], name).toMatch(/^#/);
      for (const prop of TEXT_COLOR_PROPERTIES) {
        expect(theme[prop], `${name} ${prop}`).toMatch(/^#/);
        expect(
          contrast(theme[prop], theme['--scene-bg']),
          `${name}: ${prop} ${theme[prop]} on ${theme['--scene-bg']}`,
        ).toBeGreaterThanOrEqual(min);
      }
    }
    // More contrast: the text black on white, white on black.
    expect(themes[2].theme['--fg']).toBe('#000000');
    expect(themes[3].theme['--fg']).toBe('#ffffff');
  });

  it('every palette colour has a text shade, and reads at 3:1 as a line on both backgrounds', () => {
    const css = readFileSync('src/styles/base.css', 'utf8');
    const light = block(css, /:root/);
    const dark = { ...light, ...block(css, /:root\[data-theme='dark'\]/) };
    expect(TEXT_COLOR_PROPERTIES).toHaveLength(Object.keys(PALETTE).length);
    for (const [name, hex] of Object.entries(PALETTE)) {
      expect(textColor(hex), name).toBe(`var(--tx-${name})`);
      for (const bg of [light['--scene-bg'], dark['--scene-bg']])
        expect(contrast(hex, bg), `${name} ${hex} on ${bg}`).toBeGreaterThanOrEqual(3);
    }
  });
});
