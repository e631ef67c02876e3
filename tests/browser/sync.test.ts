// Presenter and audience windows over BroadcastChannel: they converge when both move at once, a
// burst of moves does not flip the projector through slides, the presenter's memory stays bounded
// whatever pictures arrive, and the picture stream stops when the presenter closes; the preview
// shows the scene's whole panel, and a panel sent on the channel can do no harm.
import { expect } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { baseUrl, currentSlide, Decks, deckUrl, describeBrowser, sceneSettled, sceneSlides, test, waitSceneReady } from './harness';

const presenterSlide = (p: Page) =>
  p.evaluate(() => Number(/^(\d+) \//.exec(document.querySelector('.presenter-counter')?.textContent ?? '')?.[1] ?? 0));

async function openPresenter(decks: Decks, context: BrowserContext, hash: string): Promise<Page> {
  const p = await context.newPage();
  decks.watch(p, 'presenter');
  await p.goto(deckUrl(hash, '?presenter'));
  await p.locator('.presenter').waitFor();
  return p;
}

/** A page of the deck's origin that only listens to (and talks on) the deck's channel. */
/** The audience on its first scene slide, a presenter following it, and a spy on the channel. */
async function presenterOnScene(decks: Decks) {
  const { page: audience, context } = await decks.open('#/1');
  const [scene] = await sceneSlides(audience);
  await audience.evaluate((k) => (location.hash = `#/${k}`), scene.slide);
  const presenter = await openPresenter(decks, context, '#/1');
  await expect.poll(() => presenterSlide(presenter), { timeout: 10_000 }).toBe(scene.slide);
  return { audience, context, presenter, spy: await openSpy(context), scene };
}

async function openSpy(context: BrowserContext): Promise<Page> {
  const spy = await context.newPage();
  await spy.goto(`${baseUrl()}favicon.svg`);
  await spy.evaluate((path) => {
    const w = window as unknown as { __channel: BroadcastChannel; __snapshots: number; __awareness: number };
    w.__snapshots = 0;
    w.__awareness = 0;
    w.__channel = new BroadcastChannel(`orientation:${path}`);
    w.__channel.onmessage = (e) => {
      if (e.data?.type === 'snapshot') w.__snapshots++;
      if (e.data?.y === 'awareness') w.__awareness++;
    };
  }, new URL(baseUrl()).pathname);
  return spy;
}

/** Presses `key` in `page` at wall-clock time `t0` (both windows share the machine's clock). */
const pressAt = (page: Page, key: string, t0: number) =>
  page.evaluate(
    ([k, t]) => {
      while (Date.now() < t);
      window.dispatchEvent(new KeyboardEvent('keydown', { key: k, bubbles: true }));
    },
    [key, t0] as const,
  );

describeBrowser('presenter ↔ audience sync', () => {
  test('both windows end on the same slide when both move at once (20 trials)', async ({ decks }) => {
    const { page: audience, context } = await decks.open('#/40');
    const presenter = await openPresenter(decks, context, '#/40');
    await expect.poll(() => presenterSlide(presenter), { timeout: 10_000 }).toBe(40);
    const apart: string[] = [];
    for (let trial = 0; trial < 20; trial++) {
      const t0 = Date.now() + 150;
      // The audience steps forward (→ twice: past any step reveal) while the presenter goes back.
      await Promise.all([pressAt(audience, 'End', t0), pressAt(presenter, trial % 2 ? 'Home' : 'PageUp', t0)]);
      // They must agree, and stay agreed: a split that lasts (or windows that keep flipping each
      // other) fails; how fast they agree depends on the machine's load (slide 112 is heavy), so
      // the wait is generous.
      const both = async () => [await currentSlide(audience), await presenterSlide(presenter)];
      await expect
        .poll(async () => new Set(await both()).size, { timeout: 3000 })
        .toBe(1)
        .catch(() => undefined); // a split that lasts is reported below, with the slides
      const [a, p] = await both();
      // Agreed for good: time is what this checks (windows that keep flipping each other would show here).
      await audience.waitForTimeout(300);
      const [a2, p2] = await both();
      if (a !== p || a2 !== a || p2 !== p) apart.push(`trial ${trial}: audience ${a} → ${a2}, presenter ${p} → ${p2}`);
      // Back to a common start for the next trial.
      await audience.evaluate(() => (location.hash = '#/40'));
      await expect.poll(() => presenterSlide(presenter), { timeout: 10_000 }).toBe(40);
    }
    console.log(`[sync] simultaneous moves: ${apart.length} of 20 trials ended apart`);
    expect(apart).toEqual([]);
  });

  test('a burst of 60 moves shows as a jump, not 60 slides flipping by', async ({ decks }) => {
    const { page: audience, context } = await decks.open('#/2');
    const presenter = await openPresenter(decks, context, '#/2');
    await expect.poll(() => presenterSlide(presenter), { timeout: 10_000 }).toBe(2);
    await audience.evaluate(() => {
      const w = window as unknown as { __shown: string[] };
      w.__shown = [];
      new MutationObserver(() => {
        const n = document.querySelector('section[aria-current="page"]')?.getAttribute('data-slide');
        if (n && w.__shown.at(-1) !== n) w.__shown.push(n);
      }).observe(document.getElementById('deck')!, { subtree: true, attributeFilter: ['aria-current'] });
    });
    const target = await presenter.evaluate(() => {
      for (let i = 0; i < 60; i++) window.dispatchEvent(new KeyboardEvent('keydown', { key: 'PageDown', bubbles: true }));
      return Number(/^(\d+) \//.exec(document.querySelector('.presenter-counter')!.textContent!)![1]);
    });
    const t0 = Date.now();
    await audience.waitForFunction(
      (n) => document.querySelector('section[aria-current="page"]')?.getAttribute('data-slide') === String(n),
      target,
    );
    const settle = Date.now() - t0;
    // Nothing more comes: what the burst showed is all it shows (time is what this checks).
    await audience.waitForTimeout(500);
    const shown = await audience.evaluate(() => (window as unknown as { __shown: string[] }).__shown);
    console.log(`[sync] burst of 60 moves: the audience showed ${shown.length} slides, settled in ${settle} ms`);
    expect(shown.at(-1)).toBe(String(target));
    expect(shown.length).toBeLessThanOrEqual(3);
  });

  test('keeps the presenter’s memory bounded: 200 pictures of 1 MB, slides that do not exist', async ({ decks }) => {
    const { audience, context, presenter, spy, scene } = await presenterOnScene(decks);
    const cdp = await context.newCDPSession(presenter);
    const heap = async () => {
      await cdp.send('HeapProfiler.collectGarbage');
      return (await cdp.send('Runtime.getHeapUsage')).usedSize / 2 ** 20;
    };
    const before = await heap();
    const count = await audience.evaluate(() => document.querySelectorAll('section[data-slide]').length);
    // 200 pictures: big ones on real slides, ones for slides that do not exist, and a few of a plausible size.
    await spy.evaluate((n) => {
      const w = window as unknown as { __channel: BroadcastChannel };
      const big = `data:image/jpeg;base64,${'A'.repeat(1 << 20)}`;
      const fair = `data:image/jpeg;base64,${'B'.repeat(200_000)}`;
      for (let i = 0; i < 200; i++) {
        const index = i % 4 === 0 ? 1000 + i : i % 4 === 1 ? -1 - i : i % n;
        w.__channel.postMessage({ type: 'snapshot', index, src: i % 4 === 3 ? fair : big, from: `spy${i}` });
      }
    }, count);
    // Then a picture for the current slide of a plausible size: the channel delivers in order, so
    // once it is shown the 200 before it have been handled.
    await spy.evaluate((index) => {
      const w = window as unknown as { __channel: BroadcastChannel };
      w.__channel.postMessage({ type: 'snapshot', index, src: 'data:image/jpeg;base64,/9j/4AAQ', from: 'spy' });
    }, scene.slide - 1);
    await presenter
      .locator('.presenter-current .scene-placeholder img[src="data:image/jpeg;base64,/9j/4AAQ"]')
      .waitFor({ state: 'attached' });
    const after = await heap();
    console.log(`[sync] presenter heap: ${before.toFixed(1)} MB → ${after.toFixed(1)} MB after 200 pictures`);
    expect(after - before).toBeLessThan(16);
  });

  test('streams scene pictures only while a presenter is open', async ({ decks }) => {
    const { page: audience, context } = await decks.open('#/1');
    const spy = await openSpy(context);
    const [a, b] = await sceneSlides(audience);
    const snapshots = () => spy.evaluate(() => (window as unknown as { __snapshots: number }).__snapshots);
    const presenter = await openPresenter(decks, context, '#/1');
    await audience.evaluate((k) => (location.hash = `#/${k}`), a.slide);
    await waitSceneReady(audience);
    await expect.poll(snapshots, { timeout: 20_000 }).toBeGreaterThan(0);
    const awareness = () => spy.evaluate(() => (window as unknown as { __awareness: number }).__awareness);
    const heard = await awareness();
    await presenter.close();
    // The presenter said goodbye on the channel (its awareness entry removed; the audience hears it as the spy does).
    await expect.poll(awareness).toBeGreaterThan(heard);
    const sent = await snapshots();
    await audience.evaluate((k) => (location.hash = `#/${k}`), b.slide);
    await waitSceneReady(audience);
    await sceneSettled(audience);
    // A picture is sent 600 ms after a scene is still (FEED_DELAY_MS): past that, none came. Time is what this checks.
    await audience.waitForTimeout(1500);
    console.log(`[sync] pictures sent after the presenter closed: ${(await snapshots()) - sent}`);
    expect(await snapshots()).toBe(sent);
  });
});

/** Each visible label's text and centre in its viewport (fractions), and the readout's text, of the panel at `sel`. For page.evaluate. */
function panelLook(sel: string) {
  const root = document.querySelector(sel)!;
  const v = root.querySelector('.scene-viewport')!.getBoundingClientRect();
  const labels = Array.from(root.querySelectorAll<HTMLElement>('.scene-label'))
    .filter((l) => l.checkVisibility() && l.textContent)
    .map((l) => {
      const r = l.getBoundingClientRect();
      return { text: l.textContent, x: (r.left + r.width / 2 - v.left) / v.width, y: (r.top + r.height / 2 - v.top) / v.height };
    });
  return { labels, readout: (root.querySelector('.scene-readout')?.textContent ?? '').replace(/\s+/g, ' ').trim() };
}

describeBrowser('the presenter’s preview', () => {
  test('shows the scene’s whole panel as the room sees it: picture, labels where they are, readout', async ({ decks }) => {
    const { page: audience, context } = await decks.open('#/1');
    const n = (await sceneSlides(audience)).find((s) => s.id === 'angle-2d')!.slide;
    await audience.evaluate((k) => (location.hash = `#/${k}`), n);
    await waitSceneReady(audience);
    const presenter = await openPresenter(decks, context, `#/${n}`);
    await expect.poll(() => presenterSlide(presenter), { timeout: 10_000 }).toBe(n);
    await presenter.locator('.presenter-current .print-copy img.print-snapshot').waitFor({ state: 'attached', timeout: 20_000 });
    await sceneSettled(audience);
    const room = await audience.evaluate(panelLook, 'section[aria-current="page"] .scene-host');
    const preview = await presenter.evaluate(panelLook, '.presenter-current .scene-host');
    console.log(`[preview] ${preview.labels.length} labels (the room: ${room.labels.length}); readout "${preview.readout.slice(0, 50)}…"`);
    expect(room.labels.length).toBeGreaterThan(2);
    expect(preview.labels.map((l) => l.text)).toEqual(room.labels.map((l) => l.text));
    preview.labels.forEach((l, i) => {
      expect(Math.abs(l.x - room.labels[i].x), l.text ?? '').toBeLessThan(0.02);
      expect(Math.abs(l.y - room.labels[i].y), l.text ?? '').toBeLessThan(0.02);
    });
    expect(room.readout.length).toBeGreaterThan(10);
    expect(preview.readout).toBe(room.readout);
  });

  test('a panel sent on the channel runs no script and fetches nothing; one it cannot use leaves the picture', async ({ decks }) => {
    const { presenter, spy, scene } = await presenterOnScene(decks);
    const pic = 'data:image/jpeg;base64,/9j/4AAQ';
    const evil =
      `<div class="print-copy" onclick="window.__pwned=1"><div class="scene-viewport"><img class="print-snapshot" src="${pic}">` +
      '<img src="x" onerror="window.__pwned=2"><script>window.__pwned=3</script><a href="javascript:window.__pwned=4">a</a>' +
      '<div style="background:url(https://example.com/x.png)">bg</div><svg><use href="https://example.com/s.svg#a"/></svg>' +
      '<iframe src="https://example.com/"></iframe></div><div class="scene-readout">읽기</div></div>';
    const send = (html: string) =>
      spy.evaluate(
        ({ index, src, panel }) => {
          const w = window as unknown as { __channel: BroadcastChannel };
          w.__channel.postMessage({ type: 'snapshot', index, src, panel, from: 'spy' });
        },
        { index: scene.slide - 1, src: pic, panel: html },
      );
    await send(evil);
    await presenter.locator('.presenter-current .print-copy .scene-readout', { hasText: '읽기' }).waitFor();
    // The preview is inert: a click reaches nothing, but dispatched by hand it runs no handler or link either.
    await presenter.evaluate(() =>
      document.querySelector('.presenter-current .print-copy a')!.dispatchEvent(new MouseEvent('click', { bubbles: true })),
    );
    const left = await presenter.evaluate(() => {
      const copy = document.querySelector('.presenter-current .print-copy')!;
      return {
        pwned: (window as unknown as { __pwned?: number }).__pwned ?? 0,
        scripts: copy.querySelectorAll('script, iframe').length,
        handlers: Array.from(copy.querySelectorAll('*')).filter((e) => Array.from(e.attributes).some((a) => a.name.startsWith('on')))
          .length,
        urls: Array.from(copy.querySelectorAll('[href], [src]')).map((e) => e.getAttribute('href') ?? e.getAttribute('src')),
        styled: Array.from(copy.querySelectorAll<HTMLElement>('[style]')).filter((e) => e.style.cssText.includes('url(')).length,
      };
    });
    expect(left).toEqual({ pwned: 0, scripts: 0, handlers: 0, urls: [pic], styled: 0 });
    // Not a panel copy at all: the picture alone is shown.
    await send('<p>안녕</p><div class="print-copy"></div>');
    await presenter.locator(`.presenter-current .scene-placeholder img[src="${pic}"]`).waitFor({ state: 'attached' });
    expect(await presenter.locator('.presenter-current .print-copy').count()).toBe(0);
  });
});
