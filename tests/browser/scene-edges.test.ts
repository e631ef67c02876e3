// Scenes at the edges students go to on purpose, as they see them at 1280×720: the readout's
// results are never cut off at its edge — on every scene slide as the slide sets it, and in the
// states that once ran past the box.
import { expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { deckUrl, describeBrowser, openDeck, sceneSlides, useBrowser, waitSceneReady } from './harness';

/** Opens `hash` (slide and query) in a fresh document and waits for its scene's first frame. */
async function openScene(page: Page, hash: string): Promise<void> {
  await page.goto('about:blank');
  await page.goto(deckUrl(hash), { waitUntil: 'load' });
  await page.waitForFunction(() => document.body.classList.contains('mode-ready'));
  await waitSceneReady(page);
  await page.waitForTimeout(300); // the readout's throttled first render
}

describeBrowser('scene edges', () => {
  const browser = useBrowser();

  /** States whose readout once ran past its box (scene id, query): large or negative p, a zero axis, w = 0, n = 12. */
  const EDGES: readonly [string, string][] = [
    ['axis-angle', 'p=-1.55,-1.95,-1.35&axis=0.3,-0.8,-0.5&theta=-137'],
    ['axis-angle', 'p=-2,-2,-2&axis=1,1,1&theta=-135'],
    ['axis-angle', 'axis=0,0,0'],
    ['homogeneous', 'translate=-4,-2,-4&angle=-170'],
    ['homogeneous', 'translate=-10,10,-10&angle=180'],
    ['rotation-2d', 'theta=-179&x=-1.5&y=-1.5'],
    ['two-vectors', 'v1=1,0,0&v2=-1,0,0&formula=stable'],
    ['quaternion-box', 'axis=-1,-1,-1&angle=-360&negate=true'],
    ['circle-lerp-slerp', 'mode=steps&n=12&a0=-180&a1=180'],
    ['circle-lerp-slerp', 'mode=slerp&n=12&a0=-180&a1=0'],
  ];
  it('the readout fits its box on every scene slide and at the edges: nothing to scroll to, the results in view', async () => {
    const { page, context, problems } = await openDeck(browser(), '#/1');
    const slides = await sceneSlides(page);
    const first = (id: string) => slides.find((s) => s.id === id)?.slide;
    const hashes = [
      ...slides.map((s) => `#/${s.slide}`),
      ...EDGES.filter(([id]) => first(id) !== undefined).map(([id, q]) => `#/${first(id)}?${q}`),
    ];
    expect(hashes.length).toBeGreaterThan(EDGES.length);
    const over: string[] = [];
    for (const hash of hashes) {
      await openScene(page, hash);
      // The readout scrolls, and each KaTeX display in it scrolls sideways (deck.css): neither may have
      // anything to scroll to. (A display's few px of vertical overflow are its brackets' overshoot.)
      const cut = await page.evaluate(() => {
        const readout = document.querySelector('section[aria-current="page"] .scene-readout');
        if (!readout) return [{ el: 'no readout', w: Infinity, h: Infinity }];
        // A readout that scrolls on purpose says so: its scroll bar is always shown (overflow-y: scroll).
        const affordance = getComputedStyle(readout).overflowY === 'scroll';
        const excess = (el: Element, vertical: boolean) => ({
          el: el.className,
          w: el.scrollWidth - el.clientWidth,
          h: vertical ? el.scrollHeight - el.clientHeight : 0,
        });
        return [excess(readout, !affordance), ...[...readout.querySelectorAll('.katex-display')].map((el) => excess(el, false))].filter(
          (b) => b.w > 1 || b.h > 1,
        );
      });
      for (const c of cut)
        over.push(
          `${hash} (${slides.find((x) => hash.startsWith(`#/${x.slide}`) && /^#\/\d+(\?|$)/.test(hash))?.id}): ${c.el} content ${c.w}px wider, ${c.h}px taller than its box`,
        );
    }
    expect(over).toEqual([]);
    expect(problems).toEqual([]);
    await context.close();
  });

  /** States that draw far from the origin: the largest p, the largest translations (catalog ranges). */
  const FAR: readonly [string, string][] = [
    ['axis-angle', 'p=2,2,2&axis=1,0,0&theta=90'],
    ['axis-angle', 'p=-2,-2,-2&axis=0,0,1&theta=-135'],
    ['homogeneous', 'translate=4,4,4&angle=90'],
    ['homogeneous', 'translate=-4,-2,-4&angle=-170'],
  ];

  it('the camera frames what is drawn when p or the translation is large: every label inside the view', async () => {
    const { page, context, problems } = await openDeck(browser(), '#/1');
    const slides = await sceneSlides(page);
    const out: string[] = [];
    for (const [id, q] of FAR) {
      const slide = slides.find((s) => s.id === id)!.slide;
      await openScene(page, `#/${slide}?${q}`);
      await page.waitForTimeout(300); // the framing applies at the next frame
      const outside = await page.evaluate(() => {
        const vp = document.querySelector('section[aria-current="page"] .scene-viewport')!.getBoundingClientRect();
        return Array.from(document.querySelectorAll<HTMLElement>('section[aria-current="page"] .scene-label'))
          .filter((el) => !el.hidden && el.offsetParent !== null && el.textContent)
          .filter((el) => {
            const r = el.getBoundingClientRect();
            return r.left < vp.left - 1 || r.right > vp.right + 1 || r.top < vp.top - 1 || r.bottom > vp.bottom + 1;
          })
          .map((el) => el.textContent);
      });
      for (const t of outside) out.push(`${id}?${q}: label "${t}" outside the view`);
    }
    expect(out).toEqual([]);
    expect(problems).toEqual([]);
    await context.close();
  });
});
