// Scenes at the edges students go to on purpose, as they see them at 1280×720: the readout's
// results are never cut off at its edge.
import { expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { deckUrl, describeBrowser, openDeck, useBrowser, waitSceneReady } from './harness';

/** Opens `hash` (slide and query) in a fresh document and waits for its scene's first frame. */
async function openScene(page: Page, hash: string): Promise<void> {
  await page.goto('about:blank');
  await page.goto(deckUrl(hash), { waitUntil: 'load' });
  await page.waitForFunction(() => document.body.classList.contains('deck-ready'));
  await waitSceneReady(page);
  await page.waitForTimeout(300); // the readout's throttled first render
}

describeBrowser('scene edges', () => {
  const browser = useBrowser();

  /** States whose readout once ran past its box: large or negative p (axis-angle), homogeneous's w = 0 row. */
  const READOUTS = [
    '#/38',
    '#/38?p=-1.55,-1.95,-1.35&axis=0.3,-0.8,-0.5&theta=-137',
    '#/38?p=-2,-2,-2&axis=1,1,1&theta=-135',
    '#/38?axis=0,0,0',
    '#/83',
    '#/83?translate=-4,-2,-4&angle=-170',
  ];

  it('the readout fits its box: nothing to scroll to, the results in view', async () => {
    const { page, context, problems } = await openDeck(browser(), '#/1');
    const over: string[] = [];
    for (const hash of READOUTS) {
      await openScene(page, hash);
      // The readout scrolls, and each KaTeX display in it scrolls sideways (deck.css): neither may have
      // anything to scroll to. (A display's few px of vertical overflow are its brackets' overshoot.)
      const cut = await page.evaluate(() => {
        const readout = document.querySelector('section[aria-current="page"] .scene-readout');
        if (!readout) return [{ el: 'no readout', w: Infinity, h: Infinity }];
        const excess = (el: Element, vertical: boolean) => ({
          el: el.className,
          w: el.scrollWidth - el.clientWidth,
          h: vertical ? el.scrollHeight - el.clientHeight : 0,
        });
        return [excess(readout, true), ...[...readout.querySelectorAll('.katex-display')].map((el) => excess(el, false))].filter(
          (b) => b.w > 1 || b.h > 1,
        );
      });
      for (const c of cut) over.push(`${hash}: ${c.el} content ${c.w}px wider, ${c.h}px taller than its box`);
    }
    expect(over).toEqual([]);
    expect(problems).toEqual([]);
    await context.close();
  });
});
