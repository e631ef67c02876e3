// axe on every scene focused (Z: the scene fills the slide, its text larger), in the light and the
// dark theme: nothing serious or critical. Each scene on the first slide showing it (slides.test.ts
// runs axe on each scene's panel unfocused; a pass costs seconds here, as axe reads the whole deck
// however little it checks). Light: the WCAG 2.2 A/AA rules and best practices; dark: only colours
// change, so the colour rule (as print.test.ts and a11y.test.ts do). One page, both themes a slide.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { axeSerious, allContent, deckQuiet, describeBrowser, goTo, test } from './harness';

const CUR = 'section[aria-current="page"]';
const SCENE = `${CUR} .slide-scene`;

type Scheme = 'light' | 'dark';

/** The first slide of each scene. For page.evaluate. */
function firstSlides(): { slide: number; name: string }[] {
  const seen = new Set<string>();
  const out: { slide: number; name: string }[] = [];
  for (const host of Array.from(document.querySelectorAll<HTMLElement>('section[data-slide] [data-scene]'))) {
    const name = host.dataset.scene!;
    if (seen.has(name)) continue;
    seen.add(name);
    out.push({ slide: Number(host.closest('section')!.getAttribute('data-slide')), name });
  }
  return out;
}

function findings(page: Page, scheme: Scheme): Promise<string[]> {
  return axeSerious(page, { include: SCENE, rules: scheme === 'dark' ? ['color-contrast'] : undefined });
}

describeBrowser('axe with each scene focused', () => {
  test('nothing serious in any focused scene, light and dark', async ({ decks }) => {
    // The list from a page holding every slide; the walk in a fresh one, which holds only the
    // chapters it has been to (axe reads the whole document, however little it checks).
    const lister = await decks.open('#/1');
    await allContent(lister.page);
    const views = await lister.page.evaluate(firstSlides);
    await lister.context.close();
    expect(views.length).toBeGreaterThan(12);
    const { page } = await decks.open('#/1', { colorScheme: 'light' });
    const found: string[] = [];
    let scheme: Scheme = 'light';
    for (const { slide, name } of views) {
      await goTo(page, slide);
      await page.keyboard.press('z');
      await page.waitForFunction(() => document.body.classList.contains('mode-focus'));
      const order: Scheme[] = scheme === 'light' ? ['light', 'dark'] : ['dark', 'light'];
      for (const s of order) {
        if (s !== scheme) {
          await page.emulateMedia({ colorScheme: (scheme = s) });
          await page.waitForFunction((t) => document.documentElement.dataset.theme === t, s);
        }
        await deckQuiet(page);
        for (const f of await findings(page, s)) found.push(`#/${slide} ${name} (${s}): ${f}`);
      }
      await page.keyboard.press('z');
      await page.waitForFunction(() => !document.body.classList.contains('mode-focus'));
    }
    expect(found).toEqual([]);
  });
});
