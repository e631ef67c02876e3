// One shared document among the windows of a deck (issue 22): strokes finished at the same moment
// in two windows all stay, in both and after a reload; undo pressed in both at once takes back one
// stroke each; four windows draw at once; a window closed mid-stroke leaves nothing; a late window
// moves nobody; scene state and the black screen are shared; old ink moves to its slide by id and a
// damaged entry hides nothing; hostile messages are refused without holding the window.
import { expect } from 'vitest';
import * as Y from 'yjs';
import type { BrowserContext, Page } from 'playwright-core';
import { baseUrl, currentSlide, deckReady, Decks, deckUrl, describeBrowser, sceneSlides, test } from './harness';
import { inkCount, strokeAt } from './pointer-input';

const CUR = 'section[aria-current="page"]';
const liveCount = (page: Page) => page.evaluate((s) => document.querySelectorAll(`${s} [data-ink] path[data-live]`).length, CUR);

/** Another deck window in `context` at `hash`, watched for problems. */
async function another(decks: Decks, context: BrowserContext, hash: string, query = ''): Promise<Page> {
  const page = await context.newPage();
  decks.watch(page, `window ${hash}`);
  await page.goto(deckUrl(hash, query), { waitUntil: 'load' });
  await deckReady(page);
  return page;
}

describeBrowser('one shared document between windows', () => {
  test('30 pairs of strokes ended within 5 ms in two windows: all kept in both and after a reload; undo in both at once undoes one each', async ({
    decks,
  }) => {
    const { page: a, context } = await decks.open('#/4');
    const b = await another(decks, context, '#/4');
    for (const p of [a, b]) await p.keyboard.press('d');
    // 30 pairs that really ended within 5 ms of each other: on a loaded machine a page may start
    // late; such a pair is drawn too (and must be kept), but does not count.
    let pairs = 0;
    let attempts = 0;
    let worst = 0;
    while (pairs < 30 && attempts < 60) {
      const t0 = Date.now() + 250;
      const y = 0.05 + (attempts % 36) * 0.025;
      const [ta, tb] = await Promise.all([strokeAt(a, t0, y), strokeAt(b, t0, y + 0.01)]);
      attempts++;
      if (Math.abs(ta - tb) <= 5) pairs++;
      else worst = Math.max(worst, Math.abs(ta - tb));
    }
    console.log(`[shared] ${pairs} pairs ended within 5 ms (${attempts} drawn; the late ones up to ${worst} ms apart)`);
    expect(pairs).toBe(30);
    const total = 2 * attempts;
    for (const p of [a, b]) await expect.poll(() => inkCount(p, CUR), { timeout: 10_000 }).toBe(total);
    // Undo pressed in both windows at the same moment: one stroke each, each window its own.
    const t0 = Date.now() + 150;
    await Promise.all(
      [a, b].map((p) =>
        p.evaluate((t) => {
          while (Date.now() < t);
          window.dispatchEvent(new KeyboardEvent('keydown', { key: 'z', ctrlKey: true, bubbles: true }));
        }, t0),
      ),
    );
    for (const p of [a, b]) await expect.poll(() => inkCount(p, CUR)).toBe(total - 2);
    await b.close();
    // IndexedDB writes are asynchronous, one per edit and window: on a loaded machine they can lag
    // seconds behind, and a reload aborts those not done. Reload once the store has stopped growing.
    const stored = () =>
      a.evaluate(
        (name) =>
          new Promise<number>((resolve) => {
            const open = indexedDB.open(name);
            open.onsuccess = () => {
              const count = open.result.transaction('updates').objectStore('updates').count();
              count.onsuccess = () => {
                resolve(count.result);
                open.result.close();
              };
            };
          }),
        `orientation-ink:${new URL(baseUrl()).pathname}`,
      );
    let last = -1;
    await expect
      .poll(async () => (last === (last = await stored()) ? 'still' : 'growing'), { timeout: 30_000, interval: 500 })
      .toBe('still');
    await a.reload();
    await deckReady(a);
    await expect.poll(() => inkCount(a, CUR), { timeout: 10_000 }).toBe(total - 2);
  });

  test('four windows draw at once and all keep every stroke; a window closed mid-stroke leaves no ghost', async ({ decks }) => {
    const { page: first, context } = await decks.open('#/4');
    const pages = [first, ...(await Promise.all([1, 2, 3].map(() => another(decks, context, '#/4'))))];
    for (const p of pages) await p.keyboard.press('d');
    for (let round = 0; round < 3; round++) {
      const t0 = Date.now() + 150;
      await Promise.all(pages.map((p, k) => strokeAt(p, t0, 0.1 + round * 0.2 + k * 0.04)));
    }
    for (const p of pages) await expect.poll(() => inkCount(p, CUR), { timeout: 10_000 }).toBe(12);
    // A stroke in progress shows in the others, and goes with its window.
    const last = pages.pop()!;
    await strokeAt(last, Date.now(), 0.9, false);
    await expect.poll(() => liveCount(first)).toBe(1);
    await last.close();
    await expect.poll(() => liveCount(first), { timeout: 3000 }).toBe(0);
    for (const p of pages) expect(await inkCount(p, CUR)).toBe(12);
  });

  test('a late window opened at #/1 takes the lecture’s slide and moves nobody', async ({ decks }) => {
    const { page: a, context } = await decks.open('#/40');
    const late = await another(decks, context, '#/1');
    await expect.poll(() => currentSlide(late), { timeout: 5000 }).toBe(40);
    // Long enough for a late window's own start (had it pushed one) to have reached the first.
    await a.waitForTimeout(1500);
    expect(await currentSlide(a)).toBe(40);
    // From then on both follow each other.
    await late.keyboard.press('ArrowRight');
    await expect.poll(() => currentSlide(a)).toBe(41);
  });

  test('scene state and the black screen are shared between two audience windows', async ({ decks }) => {
    const { page: a, context } = await decks.open('#/1');
    const n = (await sceneSlides(a)).find((s) => s.id === 'angle-2d')!.slide;
    await a.evaluate((k) => (location.hash = `#/${k}`), n);
    await expect.poll(() => currentSlide(a)).toBe(n);
    const b = await another(decks, context, '#/1');
    await expect.poll(() => currentSlide(b)).toBe(n);
    // A scene's state edited in one window (here in its URL) reaches the other's URL and scene.
    await a.evaluate((k) => (location.hash = `#/${k}?theta=123`), n);
    await expect.poll(() => b.evaluate(() => location.hash), { timeout: 5000 }).toBe(`#/${n}?theta=123`);
    await a.keyboard.press('b');
    await expect.poll(() => b.locator('.blackout').isVisible()).toBe(true);
    await b.keyboard.press('b');
    await expect.poll(() => a.locator('.blackout').isVisible()).toBe(false);
  });

  test('old ink moves to its slide by id; a damaged entry hides no other slide and stays; another version’s is kept and exported', async ({
    decks,
  }) => {
    const { page } = await decks.open('#/5');
    const stroke = { id: 'old-1', tool: 'pen', color: 'bad', size: 6, pts: [100, 100, 0.5, 400, 300, 0.5] };
    await page.evaluate((s) => {
      // The old store's version name: FNV-1a of the slide titles and step counts.
      const sections = [...document.querySelectorAll<HTMLElement>('section[data-slide]')];
      const text = `${sections.length}\n${sections.map((x) => `${x.dataset.title ?? ''}|${Number(x.dataset.steps) || 0}`).join('\n')}`;
      let h = 0x811c9dc5;
      for (let i = 0; i < text.length; i++) h = Math.imul(h ^ text.charCodeAt(i), 0x01000193);
      const v = (h >>> 0).toString(36);
      localStorage.setItem(`orientation:ink:${v}:5`, '{"rev":1,"by":"w","strokes":[{"id":');
      localStorage.setItem(`orientation:ink:${v}:6`, JSON.stringify({ rev: 1, by: 'w', strokes: [s], history: [] }));
      localStorage.setItem('orientation:ink:zzzzzz:7', JSON.stringify({ rev: 2, by: 'w', strokes: [{ ...s, id: 'old-2' }], history: [] }));
    }, stroke);
    await page.reload();
    await deckReady(page);
    await expect.poll(() => page.locator('[data-notice="ink-damaged"]').isVisible(), { timeout: 10_000 }).toBe(true);
    // The board, loaded by the moved ink, says what it keeps for slides this deck does not have.
    await expect.poll(() => page.locator('[data-notice="ink-kept"]').isVisible()).toBe(true);
    expect(await inkCount(page, CUR)).toBe(0);
    await page.evaluate(() => (location.hash = '#/6'));
    await expect.poll(() => inkCount(page, CUR)).toBe(1);
    // The damaged entry is still there to be rescued by hand; a second load moves nothing twice.
    expect(await page.evaluate(() => Object.keys(localStorage).filter((k) => k.startsWith('orientation:ink:')).length)).toBe(3);
    await page.reload();
    await deckReady(page);
    await expect.poll(() => inkCount(page, CUR)).toBe(1);
    await page.keyboard.press('d');
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('.ink-palette [data-act="exportFile"]')]);
    const data = JSON.parse(await (await download.createReadStream()).toArray().then((c) => Buffer.concat(c).toString('utf8')));
    expect(Object.keys(data.slides)).toContain('legacy-zzzzzz-7');
    expect(Object.keys(data.slides)).toHaveLength(2);
    expect(await page.locator('.ink-status').innerText()).toContain('지금 덱에 없는 슬라이드 1장 포함');
  });

  test('hostile messages are refused without holding the window: forged numbers, 50k strokes, 800k points', async ({ decks }) => {
    const { page: a, context } = await decks.open('#/4');
    const b = await another(decks, context, '#/4');
    await a.keyboard.press('d');
    await strokeAt(a, Date.now(), 0.5);
    await expect.poll(() => inkCount(b, CUR)).toBe(1);
    const spy = await context.newPage();
    await spy.goto(`${baseUrl()}favicon.svg`);
    const id = await a.evaluate(() => document.querySelector<HTMLElement>('section[aria-current="page"]')!.dataset.id!);
    // Made here with Yjs itself, as a hostile page on the same origin could.
    const forged = new Y.Doc();
    forged
      .getMap('stage')
      .set('position', { v: 'x'.repeat(5000), id: '<img src=x onerror=alert(1)>', index: 2 ** 53 - 1, step: -1, q: '' });
    const many = new Y.Doc();
    many
      .getArray(`slide:${id}`)
      .push(Array.from({ length: 50_000 }, (_, i) => ({ id: `e${i}`, tool: 'pen', color: 'bad', size: 6, p: new Uint8Array(6) })));
    const long = new Y.Doc();
    long.getArray(`slide:${id}`).push([{ id: 'long', tool: 'pen', color: 'bad', size: 6, p: new Uint8Array(800_000 * 6) }]);
    const updates = { forged: Y.encodeStateAsUpdate(forged), many: Y.encodeStateAsUpdate(many), long: Y.encodeStateAsUpdate(long) };
    console.log(
      `[shared] hostile updates: ${Object.entries(updates)
        .map(([k, u]) => `${k} ${(u.byteLength / 1024).toFixed(0)} KB`)
        .join(', ')}`,
    );
    // The hostile page gets its messages ready first (decoding them is its own work, not the deck's).
    await spy.evaluate(
      ([path, u]) => {
        const bytes = (b64: string) => Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
        const w = window as unknown as { __send: () => void };
        const ch = new BroadcastChannel(`orientation:${path}`);
        const msgs = [
          { y: 'update', from: 'evil', doc: 'stage', data: bytes(u.forged) },
          { y: 'update', from: 'evil', doc: 'ink', data: bytes(u.many) },
          { y: 'update', from: 'evil', doc: 'ink', data: bytes(u.long) },
          { y: 'state', from: 'evil', to: 'anyone', doc: 'ink', data: bytes(u.many) },
          { type: 'tool', topic: 'focus', body: { op: 'state', on: true, slide: 2 ** 53 - 1 }, from: 'evil' },
          { y: 'update', from: 'evil', doc: 'ink', data: 'not bytes' },
        ];
        w.__send = () => msgs.forEach((m) => ch.postMessage(m));
      },
      [
        new URL(baseUrl()).pathname,
        Object.fromEntries(Object.entries(updates).map(([k, u]) => [k, Buffer.from(u).toString('base64')])) as Record<
          keyof typeof updates,
          string
        >,
      ] as const,
    );
    // The receiving window watches its own main thread: any task of 50 ms or more is a long task.
    await a.evaluate(() => {
      const w = window as unknown as { __long: number[] };
      w.__long = [];
      new PerformanceObserver((l) => l.getEntries().forEach((e) => w.__long.push(e.duration))).observe({ type: 'longtask' });
    });
    await a.waitForTimeout(300); // quiet before
    expect(await a.evaluate(() => (window as unknown as { __long: number[] }).__long)).toEqual([]);
    await spy.evaluate(() => (window as unknown as { __send: () => void }).__send());
    await a.waitForTimeout(500); // time for the messages to arrive and be refused (or, wrongly, drawn)
    expect(await inkCount(a, CUR)).toBe(1);
    expect(await inkCount(b, CUR)).toBe(1);
    expect(await currentSlide(a)).toBe(4);
    // Refused by the deck within a frame each; the browser's own work on 9 MB of messages (copying,
    // collecting) is reported as long tasks for the record — on a loaded machine it can pass 50 ms.
    const refusals = await a.evaluate(() =>
      (globalThis as unknown as { __orientation: { refusals: () => { refused: number; slowest: number } } }).__orientation.refusals(),
    );
    const held = await a.evaluate(() => (window as unknown as { __long: number[] }).__long);
    console.log(
      `[shared] refused ${refusals.refused} messages, the slowest in ${refusals.slowest.toFixed(2)} ms; long tasks in the receiving window: ${held.length ? held.map((d) => d.toFixed(0)).join(', ') : 'none'}`,
    );
    // Three refused: 50k strokes and 800k points (too large), bytes that are not bytes (a state
    // addressed to another window is not this one's; the forged position decodes, and is not followed).
    expect(refusals.refused).toBe(3);
    expect(refusals.slowest).toBeLessThan(16.7);
    // And the windows still share everything.
    await b.keyboard.press('ArrowRight');
    await expect.poll(() => currentSlide(a)).toBe(5);
  });
});

/**
 * A full disk, as IndexedDB reports it: a transaction that adds a record is aborted with
 * QuotaExceededError. (Chromium's quota override does not reach a test profile's storage, so the
 * browser's answer is played here, for every write after `__diskFull` is set: the abort comes once
 * the add has gone through and its promise's own follow-ups have run, as a commit that fails would.)
 */
function fullDisk(): void {
  const add = IDBObjectStore.prototype.add;
  IDBObjectStore.prototype.add = function (this: IDBObjectStore, ...args: Parameters<IDBObjectStore['add']>) {
    const tr = this.transaction;
    const request = add.apply(this, args);
    if ((globalThis as { __diskFull?: boolean }).__diskFull)
      queueMicrotask(() =>
        request.addEventListener(
          'success',
          () => {
            Object.defineProperty(tr, 'error', { get: () => new DOMException('The quota has been exceeded.', 'QuotaExceededError') });
            try {
              tr.abort();
            } catch {
              /* already finished */
            }
          },
          { once: true },
        ),
      );
    return request;
  };
}

describeBrowser('storage full', () => {
  test('a browser that refuses to store ink says so in a notice that shows in draw mode and in the presenter window', async ({ decks }) => {
    const { page, context } = await decks.open('#/4', { init: fullDisk });
    await context.addInitScript(fullDisk);
    const { presenter } = await decks.openPresenter(page);
    for (const p of [page, presenter]) await p.evaluate(() => ((globalThis as { __diskFull?: boolean }).__diskFull = true));
    await page.bringToFront();
    await page.keyboard.press('d');
    for (let i = 0; i < 3; i++) await strokeAt(page, Date.now(), 0.3 + i * 0.1);
    // The strokes are there for this session, and every window says they are not stored.
    await expect.poll(() => inkCount(page, CUR)).toBe(3);
    for (const p of [page, presenter]) {
      const notice = p.locator('[data-notice="ink-storage-full"]');
      await notice.waitFor({ timeout: 10_000 });
      expect(await notice.innerText()).toContain('저장 공간이 부족해');
      // Not under anything (the palette, the slide, the presenter's panes): the point at its centre is the notice itself.
      const onTop = await notice.evaluate((el) => {
        const r = el.getBoundingClientRect();
        return el.contains(document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2));
      });
      expect(onTop).toBe(true);
    }
  });
});
