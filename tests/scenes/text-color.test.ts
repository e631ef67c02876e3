import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { ACCENT, AXIS_Y, TEXT_COLOR_PROPERTIES, textColor } from '../../src/scenes/kit/constants';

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

  it('every shade reads at 4.5:1 or more on the scene background, in the light and the dark theme', () => {
    const css = readFileSync('src/styles/base.css', 'utf8');
    for (const theme of [block(css, /:root/), block(css, /:root\[data-theme='dark'\]/)]) {
      expect(theme['--scene-bg']).toMatch(/^#/);
      for (const name of TEXT_COLOR_PROPERTIES) {
        expect(theme[name], name).toMatch(/^#/);
        expect(contrast(theme[name], theme['--scene-bg']), `${name} ${theme[name]} on ${theme['--scene-bg']}`).toBeGreaterThanOrEqual(4.5);
      }
    }
  });
});
