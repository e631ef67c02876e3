import { chromium } from 'playwright-core';
import { serve } from './server.mjs';
import { CHROMIUM_FLAGS, CHROMIUM_PATH } from './chromium.mjs';
const [dist, ...shots] = process.argv.slice(2);
const server = await serve(dist, '/course/orientation/');
const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_FLAGS });
for (const spec of shots) {
  const [hash, w, h, out] = spec.split(',');
  const page = await browser.newPage({ viewport: { width: +w, height: +h } });
  await page.goto(`${server.url}?nosw${hash}`);
  await page.waitForFunction(() => document.body.classList.contains('mode-ready'));
  await page.waitForTimeout(2500);
  await page.screenshot({ path: out });
  await page.close();
}
await browser.close();
await server.close();
