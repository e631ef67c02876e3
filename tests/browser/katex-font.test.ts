// Korean inside a formula is drawn in the deck's bundled Korean font (KaTeX's own fonts have no
// Hangul; without this the glyph comes from the system, which on many machines has none).
import { expect } from 'vitest';
import { describeBrowser, fontsDrawn, gotoScene, test } from './harness';

describeBrowser('Korean inside KaTeX', () => {
  test('two-vectors’ \\text{축} is drawn with the bundled Noto Sans KR', async ({ decks }) => {
    const { page } = await decks.open('#/1');
    await gotoScene(page, 'two-vectors', '?formula=robust'); // its readout names the axis 축
    const hangul = page.locator('section[aria-current="page"] .scene-readout .katex .hangul_fallback', { hasText: '축' }).first();
    await hangul.waitFor();
    await page.evaluate(() => document.fonts.ready);
    const drawn = await fontsDrawn(page, 'section[aria-current="page"] .scene-readout .katex .hangul_fallback');
    expect(drawn.length).toBeGreaterThan(0);
    for (const fonts of drawn) {
      // One font, a web font (bundled), of the Noto Sans KR family (its files name their weights: "Noto Sans KR Thin", …).
      expect(fonts.length).toBe(1);
      expect(fonts[0].isCustomFont).toBe(true);
      expect(fonts[0].familyName).toMatch(/^Noto Sans KR/);
    }
  });
});
