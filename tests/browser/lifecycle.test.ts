// The deck's lifecycle: startDeck's handle destroys every controller. After destroy no listener
// answers (keys, hash, resize, theme, print) and the page is the build's static HTML again.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { baseUrl, describeBrowser, sceneSlides, test, waitSceneReady } from './harness';

/** The page's body as the build wrote it (before any script ran), normalised like the live one. */
async function staticBody(page: Page): Promise<string> {
  return page.evaluate(async (url) => {
    const html = await (await fetch(url)).text();
    const doc = new DOMParser().parseFromString(html, 'text/html');
    return doc.body.innerHTML.replace(/>\s+</g, '><').trim();
  }, baseUrl());
}

// An empty style attribute (a property set and removed again) changes nothing: it counts as none.
const liveBody = (page: Page) =>
  page.evaluate(() =>
    document.body.innerHTML
      .replace(/>\s+</g, '><')
      .replace(/ style=""/g, '')
      .trim(),
  );

/** '' when `a` and `b` are equal, else both around their first difference (a page is too long to diff whole). */
function difference(a: string, b: string): string {
  let i = 0;
  while (i < a.length && a[i] === b[i]) i++;
  return i === a.length && i === b.length ? '' : `live: …${a.slice(i - 80, i + 120)}…\nbuilt: …${b.slice(i - 80, i + 120)}…`;
}

describeBrowser('deck lifecycle', () => {
  test('destroy() removes every listener and undoes every DOM change', async ({ decks }) => {
    const { page, context } = await decks.open('#/1', { colorScheme: 'light' });
    // Bring every controller into play: a scene (runtime, canvas), an exercise card, the overview,
    // the help dialog, the number badge, fitted slides.
    const [scene] = await sceneSlides(page);
    await page.evaluate((k) => (location.hash = `#/${k}`), scene.slide);
    await waitSceneReady(page);
    expect(await page.locator('canvas').count()).toBe(1);
    const exercise = await page.evaluate(() => document.querySelector('section.has-exercise')!.getAttribute('data-slide'));
    await page.evaluate((k) => (location.hash = `#/${k}`), exercise);
    await page.locator('section[aria-current="page"] [data-exercise] input').first().waitFor();
    await page.keyboard.press('o');
    await page.keyboard.press('Escape');
    await page.keyboard.press('?');
    await page.keyboard.press('Escape');
    await page.keyboard.type('4');
    const hashBefore = await page.evaluate(() => location.hash);

    await page.evaluate(() => (globalThis as unknown as { __orientation: { destroy(): void } }).__orientation.destroy());

    expect(difference(await liveBody(page), await staticBody(page))).toBe('');
    expect(await page.evaluate(() => document.body.className)).toBe('');
    expect(await page.evaluate(() => document.getElementById('deck')!.getAttribute('style') ?? '')).toBe('');

    // Nothing answers any more: keys, the hash, a resize, the system theme, print.
    for (const key of ['ArrowRight', 'End', 'o', 't', 'b', '?', 's', '2', 'Enter']) await page.keyboard.press(key);
    await page.evaluate(() => (location.hash = '#/3'));
    await page.setViewportSize({ width: 900, height: 600 });
    await page.emulateMedia({ colorScheme: 'dark' });
    await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
    // Every event above has been dispatched, and anything it set off has had a frame to show itself.
    await page.evaluate(() => new Promise((r) => setTimeout(() => requestAnimationFrame(() => requestAnimationFrame(r)), 0)));
    expect(difference(await liveBody(page), await staticBody(page))).toBe('');
    expect(await page.evaluate(() => document.body.className)).toBe('');
    expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe('light');
    expect(await page.evaluate(() => location.hash)).toBe('#/3');
    expect(hashBefore).not.toBe('#/3');
    expect(context.pages()).toHaveLength(1); // S opened no presenter window
  });
});
