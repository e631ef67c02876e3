// Scenes at the edges students go to on purpose, as they see them at 1280×720: the readout's
// results are never cut off at its edge in the states that once ran past the box (every scene
// slide as its slide sets it is checked by the slide walk, slides.test.ts), and the camera frames
// what is drawn far from the origin.
import { expect } from 'vitest';
import { describeBrowser, sceneSettled, sceneSlides, test } from './harness';
import { readoutCut } from './measure';

describeBrowser('scene edges', () => {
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

  test('the readout fits its box at the edges: nothing to scroll to, the results in view', async ({ decks }) => {
    const { page, follow } = await decks.open('#/1');
    const slides = await sceneSlides(page);
    const over: string[] = [];
    for (const [id, q] of EDGES) {
      const slide = slides.find((s) => s.id === id)!.slide;
      await follow(slide, `?${q}`);
      await sceneSettled(page); // the readout's throttled first render
      for (const c of await page.evaluate(readoutCut))
        over.push(`${id}?${q}: ${c.el} content ${c.w}px wider, ${c.h}px taller than its box`);
    }
    expect(over).toEqual([]);
  });

  /** States that draw far from the origin: the largest p, the largest translations (catalog ranges). */
  const FAR: readonly [string, string][] = [
    ['axis-angle', 'p=2,2,2&axis=1,0,0&theta=90'],
    ['axis-angle', 'p=-2,-2,-2&axis=0,0,1&theta=-135'],
    ['homogeneous', 'translate=4,4,4&angle=90'],
    ['homogeneous', 'translate=-4,-2,-4&angle=-170'],
  ];

  test('the camera frames what is drawn when p or the translation is large: every label inside the view', async ({ decks }) => {
    const { page, follow } = await decks.open('#/1');
    const slides = await sceneSlides(page);
    const out: string[] = [];
    for (const [id, q] of FAR) {
      const slide = slides.find((s) => s.id === id)!.slide;
      await follow(slide, `?${q}`);
      await sceneSettled(page); // the framing applies at the next frame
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
  });
});
