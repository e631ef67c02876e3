// Helper A's scenes in English (issue 28, part 3): under `?lang=en` the scene panels of angle-2d,
// circle-lerp-slerp, euler-gimbal, axis-angle, complex-plane, hypersphere and homogeneous show
// no Hangul (controls, readout, labels, plot, hidden description and key hints alike), the
// figure is named by the catalog's English title, and nothing is logged.
import { expect } from 'vitest';
import { deckUrl, describeBrowser, slideReady, test } from './harness';

const HANGUL = /[\u1100-\u11ff\u3130-\u318f\uac00-\ud7a3]/;
/** One slide of each scene (slide number, scene, its English title). */
const SLIDES: [number, string, string][] = [
  [14, 'angle-2d', '2D angles: concatenation and interpolation'],
  [29, 'circle-lerp-slerp', 'Matrix lerp and slerp'],
  [37, 'euler-gimbal', 'Euler angles and gimbal lock'],
  [41, 'axis-angle', 'Axis–angle: Rodrigues’ rotation'],
  [49, 'complex-plane', 'Unit complex numbers in the complex plane'],
  [80, 'hypersphere', 'The unit sphere in 4D: unit quaternions in stereographic projection'],
  [90, 'homogeneous', 'Homogeneous coordinates: points and vectors'],
];

describeBrowser('scenes in English', () => {
  test('?lang=en: my scenes speak English everywhere in their panel', async ({ decks }) => {
    const { page } = await decks.page();
    await page.goto(deckUrl('#/1', '?lang=en'), { waitUntil: 'load' });
    for (const [n, id, title] of SLIDES) {
      await page.evaluate((k) => (location.hash = `#/${k}`), n);
      await slideReady(page, n);
      const host = page.locator(`section[data-slide="${n}"] [data-scene="${id}"]`);
      // Every text node and the accessible names, the hidden ones included (what a screen reader hears).
      const found = await host.evaluate((el) => {
        const out: string[] = [];
        const walk = document.createTreeWalker(el, NodeFilter.SHOW_TEXT);
        for (let t = walk.nextNode(); t; t = walk.nextNode()) if (t.textContent?.trim()) out.push(t.textContent);
        el.querySelectorAll('[aria-label], [aria-roledescription], [title]').forEach((e) =>
          out.push(e.getAttribute('aria-label') ?? '', e.getAttribute('aria-roledescription') ?? '', e.getAttribute('title') ?? ''),
        );
        return out;
      });
      expect(
        found.filter((t) => HANGUL.test(t)),
        id,
      ).toEqual([]);
      expect(await host.locator('.scene-viewport').getAttribute('aria-label')).toBe(title);
      expect(await host.locator('.scene-viewport').getAttribute('aria-roledescription')).toBe('interactive figure');
      expect(await host.locator('.scene-description').textContent(), id).toMatch(/\d/);
      expect(await host.getByRole('button', { name: 'Reset' }).count()).toBe(1);
    }
  });
});
