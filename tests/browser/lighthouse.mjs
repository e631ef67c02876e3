// Lighthouse (mobile, its default simulated throttling: slow 4G, 4× CPU) against Debian's Chromium,
// launched by chrome-launcher with the project's flags and a fresh profile. Used by bench.mjs;
// `node tests/browser/lighthouse.mjs <url>` prints one report's figures.
import lighthouse from 'lighthouse';
import * as chromeLauncher from 'chrome-launcher';
import { CHROMIUM_FLAGS, CHROMIUM_PATH } from './chromium.mjs';

/** One Lighthouse performance run of `url`: the score and the metrics of issue 14's table. */
export async function lighthouseRun(url) {
  const chrome = await chromeLauncher.launch({ chromePath: CHROMIUM_PATH, chromeFlags: CHROMIUM_FLAGS });
  try {
    const { lhr } = await lighthouse(url, { port: chrome.port, output: 'json', logLevel: 'error', onlyCategories: ['performance'] });
    const a = (id) => lhr.audits[id]?.numericValue ?? NaN;
    return {
      version: lhr.lighthouseVersion,
      score: Math.round((lhr.categories.performance.score ?? NaN) * 100),
      fcp: a('first-contentful-paint'),
      lcp: a('largest-contentful-paint'),
      tbt: a('total-blocking-time'),
      cls: a('cumulative-layout-shift'),
      si: a('speed-index'),
      tti: a('interactive'),
      domSize: a('dom-size'),
      warnings: lhr.runWarnings ?? [],
      lcpElement: lhr.audits['largest-contentful-paint-element']?.details?.items?.[0]?.items?.[0]?.node?.snippet ?? '',
    };
  } finally {
    await chrome.kill();
  }
}

/** The median run of `runs` (by score, then LCP), so one noisy run on a shared machine does not decide. */
export async function lighthouseMedian(url, runs = 3) {
  const all = [];
  for (let i = 0; i < runs; i++) all.push(await lighthouseRun(url));
  all.sort((x, y) => x.score - y.score || y.lcp - x.lcp);
  return { ...all[Math.floor(all.length / 2)], scores: all.map((r) => r.score) };
}

if (import.meta.url === `file://${process.argv[1]}`) {
  console.log(await lighthouseRun(process.argv[2]));
}
