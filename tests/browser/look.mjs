// Dev helper: screenshots of deck slides as a person sees them (viewport only), with console
// problems printed. Usage: node tests/browser/look.mjs <base-url> <out-dir> <slide> [slide…]
//   env: W, H (viewport, default 1280×720), PHONE=1 (390×844 touch), DARK=1, WAIT (ms)
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { CHROMIUM_FLAGS, CHROMIUM_PATH } from './chromium.mjs';
const require = createRequire(import.meta.url);
const { chromium } = require('playwright-core');

const [base, out, ...slides] = process.argv.slice(2);
fs.mkdirSync(out, { recursive: true });
const phone = process.env.PHONE === '1';
const browser = await chromium.launch({
  executablePath: CHROMIUM_PATH,
  args: CHROMIUM_FLAGS, // playwright gives each launch a fresh user-data-dir
});
const ctx = await browser.newContext(
  phone
    ? {
        viewport: { width: 390, height: 844 },
        isMobile: true,
        hasTouch: true,
        deviceScaleFactor: 2,
        colorScheme: process.env.DARK ? 'dark' : 'light',
      }
    : {
        viewport: { width: Number(process.env.W ?? 1280), height: Number(process.env.H ?? 720) },
        colorScheme: process.env.DARK ? 'dark' : 'light',
      },
);
const page = await ctx.newPage();
page.on('console', (m) => {
  if ((m.type() === 'error' || m.type() === 'warning') && !/GL Driver Message/.test(m.text()))
    console.log(`console ${m.type()}: ${m.text()}`);
});
page.on('pageerror', (e) => console.log(`pageerror: ${e.message}`));
page.on('requestfailed', (r) => console.log(`failed request: ${r.url()}`));
for (const n of slides) {
  await page.goto('about:blank'); // a fresh document per shot, so `#/N?query` takes effect
  await page.goto(`${base}#/${n}`, { waitUntil: 'load' });
  await page.waitForTimeout(Number(process.env.WAIT ?? 1200));
  const file = path.join(out, `${phone ? 'phone' : 'desk'}-${n}.png`);
  await page.screenshot({ path: file });
  console.log(file);
}
await browser.close();
