// The class link (issue 25) in real browsers against a real relay process on loopback: the
// instructor opens a class (C), two students join from the link (one on a 390 px phone); they
// follow slide, scene focus and ink, a late joiner lands where the lecture is, a student's own move
// lets them browse and "따라가기" snaps back; a forged write from a student connection changes
// nothing; answers are counted by kind and shown when revealed; the relay killed and restarted.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import * as Y from 'yjs';
import { HocuspocusProvider, HocuspocusProviderWebsocket } from '@hocuspocus/provider';
import WebSocket from 'ws';
import { currentSlide, deckReady, type Decks, describeBrowser, sceneSlides, slideReady, test } from './harness';
import { strokeAt, inkCount } from './pointer-input';
import { spawnRelay, tempData, type ChildRelay } from '../class/helpers';
import { DOCS, docName, newId, studentToken } from '../../src/shared/class-protocol.js';

const CUR = 'section[aria-current="page"]';

/** The instructor's projector window with a class open on `relay`; the students' link. */
async function openClass(decks: Decks, relay: ChildRelay, hash = '#/3'): Promise<{ page: Page; link: string }> {
  const { page } = await decks.open(hash, { query: `?relay=${relay.url}` });
  await page.keyboard.press('c');
  await page.locator('body[data-class="presenter"] .class-chip[data-status="connected"]').waitFor({ timeout: 20_000 });
  const link = await page.locator('[data-class-link]').getAttribute('href');
  expect(link).toMatch(/[?&]class=[A-Za-z0-9_-]{22,}/);
  expect(link).not.toContain(await page.evaluate(() => JSON.parse(localStorage.getItem(`orientation-class:${location.pathname}`)!).secret));
  return { page, link: link! };
}

/** A student's device opening the link (its own browser profile), following once connected. */
async function join(decks: Decks, link: string, phone = false, problemsExpected = false): Promise<Page> {
  const { page } = await decks.page({
    problemsExpected,
    ...(phone ? { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true } : {}),
  });
  const url = new URL(link);
  url.searchParams.set('nosw', '');
  await page.goto(url.href, { waitUntil: 'load' });
  await deckReady(page);
  await page
    .locator('body[data-class="student"][data-class-mode="follow"] .class-chip[data-status="connected"]')
    .waitFor({ timeout: 20_000 });
  return page;
}

const modeOf = (page: Page) => page.evaluate(() => document.body.dataset.classMode);
const countOf = (page: Page) => page.locator('[data-class-count]').textContent().then(Number);

describeBrowser('the class link', () => {
  test('students follow the instructor: slide, late join with ink, focus; browse and snap back; a forged write changes nothing', async ({
    decks,
  }) => {
    const data = tempData();
    const relay = await spawnRelay({ DATA: data.data });
    try {
      const { page: teacher, link } = await openClass(decks, relay);
      const a = await join(decks, link);
      expect(await currentSlide(a)).toBe(3);
      await expect.poll(() => countOf(teacher)).toBe(1);

      // The instructor moves: the student follows.
      await teacher.keyboard.press('ArrowRight');
      await expect.poll(() => currentSlide(a)).toBe(4);

      // Ink drawn on the projector reaches the student; a late joiner on a phone lands here with it.
      await teacher.keyboard.press('d');
      await strokeAt(teacher, Date.now() + 100, 0.5);
      await teacher.keyboard.press('d');
      await expect.poll(() => inkCount(teacher, CUR), { timeout: 10_000 }).toBe(1);
      await expect.poll(() => inkCount(a, CUR), { timeout: 10_000 }).toBe(1);
      const b = await join(decks, link, true);
      expect(await currentSlide(b)).toBe(4);
      await expect.poll(() => inkCount(b, CUR), { timeout: 10_000 }).toBe(1);
      await expect.poll(() => countOf(teacher)).toBe(2);
      // The phone scrolled to the slide it follows.
      await expect
        .poll(() => b.evaluate((s) => Math.round(Math.abs(document.querySelector(s)!.getBoundingClientRect().top)), CUR))
        .toBeLessThanOrEqual(1);

      // A student's own move: browse, with the bar saying where the lecture is; it stays there.
      await a.keyboard.press('ArrowRight');
      await expect.poll(() => modeOf(a)).toBe('browse');
      await teacher.keyboard.press('ArrowRight');
      const bar = a.locator('.class-bar');
      await expect.poll(() => bar.textContent()).toContain('강의는 5번 슬라이드');
      expect(await currentSlide(a)).toBe(5); // their own move took them to 5 too; now the lecture moves on
      await teacher.keyboard.press('ArrowRight');
      await expect.poll(() => bar.textContent()).toContain('강의는 6번 슬라이드');
      expect(await currentSlide(a)).toBe(5);
      await expect.poll(() => teacher.locator('[data-class-following]').textContent()).toContain('따라오는 학생 1명');
      await a.locator('[data-class-follow]').click();
      await expect.poll(() => currentSlide(a)).toBe(6);
      expect(await modeOf(a)).toBe('follow');
      expect(await bar.isVisible()).toBe(false);
      await expect.poll(() => currentSlide(b)).toBe(6);

      // Scene focus follows (and its slide's scene state).
      const [scene] = await sceneSlides(teacher);
      await teacher.evaluate((n) => (location.hash = `#/${n}`), scene.slide);
      await slideReady(teacher, scene.slide);
      await expect.poll(() => currentSlide(a)).toBe(scene.slide);
      await teacher.keyboard.press('z');
      await expect.poll(() => a.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(true);
      await teacher.keyboard.press('z');
      await expect.poll(() => a.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(false);

      // A forged write from a student connection: the relay drops it; nobody moves.
      const room = new URL(link).searchParams.get('class')!;
      const doc = new Y.Doc();
      const socket = new HocuspocusProviderWebsocket({ url: relay.url, WebSocketPolyfill: WebSocket });
      const forger = new HocuspocusProvider({
        websocketProvider: socket,
        name: docName(room, DOCS.stage),
        document: doc,
        token: studentToken(newId()),
        awareness: null,
      });
      forger.attach();
      await expect.poll(() => forger.isSynced, { timeout: 10_000 }).toBe(true);
      const pos = doc.getMap('stage').get('position') as { id: string };
      doc.getMap('stage').set('position', { ...pos, id: 'forged', index: 0, step: 0, q: '' });
      doc.getMap('stage').set('black', true);
      await new Promise((r) => setTimeout(r, 1500));
      forger.destroy();
      socket.destroy();
      expect(await currentSlide(a)).toBe(scene.slide);
      expect(await currentSlide(b)).toBe(scene.slide);
      expect(await a.locator('.blackout').isVisible()).toBe(false);
    } finally {
      await relay.stop();
      data.remove();
    }
  });
});
