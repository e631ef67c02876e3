// Nine scenes in English (issue 28): under ?lang=en, what quaternion-box, quaternion-compose,
// rotate-about-point, rotation-2d, rotation-converter, slerp-movers, sphere-paths, spline-paths and
// two-vectors draw in their viewport (labels) and readout (captions, notes, tables, the converter's
// fields and links) lays out no Hangul, and nothing there runs past the panel. The control panel
// (the catalog's labels) and the screen readers' description (kit/words.ts) are checked elsewhere.
import { expect } from 'vitest';
import { deckReady, deckUrl, describeBrowser, gotoScene, test } from './harness';

const HANGUL = /[\u1100-\u11ff\u3130-\u318f\uac00-\ud7a3]/;
const SCENES = [
  'quaternion-box',
  'quaternion-compose',
  'rotate-about-point',
  'rotation-2d',
  'rotation-converter',
  'slerp-movers',
  'sphere-paths',
  'spline-paths',
  'two-vectors',
];

describeBrowser('nine scenes in English', () => {
  test('their labels and readouts are English and stay inside the panel', async ({ decks }) => {
    const { page } = await decks.page({ viewport: { width: 1280, height: 720 } });
    await page.goto(deckUrl('#/1', '?lang=en'), { waitUntil: 'load' });
    await deckReady(page);
    for (const id of SCENES) {
      await gotoScene(page, id);
      const found = await page.evaluate((re) => {
        const hangul = new RegExp(re);
        const cur = document.querySelector('section[aria-current="page"]')!;
        const out: string[] = [];
        const areas = Array.from(cur.querySelectorAll<HTMLElement>('.scene-readout, .scene-labels'));
        for (const area of areas) {
          const walk = document.createTreeWalker(area, NodeFilter.SHOW_TEXT);
          for (let n = walk.nextNode(); n; n = walk.nextNode()) {
            const el = n.parentElement!;
            if (el.closest('.visually-hidden, .katex-mathml')) continue;
            if (!el.checkVisibility({ visibilityProperty: true, opacityProperty: false })) continue;
            if (hangul.test(n.textContent ?? '')) out.push(`hangul: ${n.textContent!.trim().slice(0, 60)}`);
          }
        }
        const readout = cur.querySelector<HTMLElement>('.scene-readout');
        if (readout && readout.scrollWidth > readout.clientWidth + 1)
          out.push(`readout overflows: ${readout.scrollWidth} > ${readout.clientWidth}`);
        return out;
      }, HANGUL.source);
      expect(found, id).toEqual([]);
    }
  });
});
