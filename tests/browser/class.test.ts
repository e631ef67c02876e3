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
import type { Locator } from 'playwright-core';
import { currentSlide, deckReady, type Decks, describeBrowser, exerciseSlide, sceneSlides, slideReady, test } from './harness';
import { makeProblem } from '../../src/exercises/problems';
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
async function join(decks: Decks, link: string, phone = false, problemsExpected = false, lang = ''): Promise<Page> {
  return (await joinWatched(decks, link, phone, problemsExpected, lang)).page;
}

async function joinWatched(
  decks: Decks,
  link: string,
  phone = false,
  problemsExpected = false,
  /** The device's own language (`?lang=en` on its first visit): the link carries none. */
  lang = '',
): Promise<{ page: Page; problems: string[] }> {
  const { page, problems } = await decks.page({
    problemsExpected,
    ...(phone ? { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true } : {}),
  });
  const url = new URL(link);
  url.searchParams.set('nosw', '');
  if (lang) url.searchParams.set('lang', lang);
  await page.goto(url.href, { waitUntil: 'load' });
  await deckReady(page);
  await page
    .locator('body[data-class="student"][data-class-mode="follow"] .class-chip[data-status="connected"]')
    .waitFor({ state: 'attached', timeout: 20_000 }); // a following phone shows no chip while all is well
  return { page, problems };
}

/** The laser dot's centre on `page`, or null while it is hidden. */
const laserAt = (page: Page) =>
  page.evaluate(() => {
    const el = document.querySelector<HTMLElement>('[data-laser]');
    if (!el || el.hidden) return null;
    const r = el.getBoundingClientRect();
    return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
  });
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
      await expect.poll(() => currentSlide(a)).toBe(3); // connected first, then the room's state arrives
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
      // (An exchange student's phone, in English: the lecture's slide, in the phone's own language.)
      const b = await join(decks, link, true, false, 'en');
      await expect.poll(() => currentSlide(b)).toBe(4);
      expect(await b.evaluate(() => document.documentElement.lang)).toBe('en');
      expect(await b.locator(`${CUR} h1, ${CUR} h2`).first().textContent()).not.toMatch(/[\uac00-\ud7a3]/);
      expect(await teacher.evaluate(() => document.documentElement.lang)).toBe('ko');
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
      // The phone's own scrolling to the slides it followed was not a move of its reader's.
      expect(await modeOf(b)).toBe('follow');

      // Scene focus follows (and its slide's scene state).
      const [scene] = await sceneSlides(teacher);
      await teacher.evaluate((n) => (location.hash = `#/${n}`), scene.slide);
      await slideReady(teacher, scene.slide);
      await expect.poll(() => currentSlide(a)).toBe(scene.slide);
      await teacher.keyboard.press('z');
      await expect.poll(() => a.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(true);
      await teacher.keyboard.press('z');
      await expect.poll(() => a.evaluate(() => document.body.classList.contains('mode-focus'))).toBe(false);

      // The scene's state follows (what the projector's URL carries after #/N?).
      const paths = (await sceneSlides(teacher)).find((x) => x.id === 'sphere-paths')!.slide;
      await teacher.evaluate((n) => (location.hash = `#/${n}?t=0.25`), paths);
      await slideReady(teacher, paths);
      await expect.poll(() => a.evaluate(() => location.hash)).toBe(`#/${paths}?t=0.25`);
      await teacher.evaluate((n) => (location.hash = `#/${n}`), scene.slide);
      await expect.poll(() => currentSlide(a)).toBe(scene.slide);

      // The black screen and the laser follow; the laser reaches students at most 30 times a second.
      await teacher.keyboard.press('b');
      await expect.poll(() => a.locator('.blackout').isVisible()).toBe(true);
      await teacher.keyboard.press('b');
      await expect.poll(() => a.locator('.blackout').isVisible()).toBe(false);
      await teacher.keyboard.press('l');
      const box = (await teacher.locator(CUR).boundingBox())!;
      // Each update a student's screen takes moves its dot: count the dot's changes.
      await a.evaluate(() => {
        const w = window as unknown as { laserMoves: number };
        w.laserMoves = 0;
        new MutationObserver(() => w.laserMoves++).observe(document.querySelector('[data-laser]')!, { attributes: true });
      });
      const t0 = Date.now();
      for (let i = 0; i <= 30; i++) await teacher.mouse.move(box.x + box.width * (0.2 + i * 0.02), box.y + box.height * 0.5);
      const seconds = (Date.now() - t0) / 1000;
      await expect.poll(() => laserAt(a)).not.toBeNull();
      const at = (await laserAt(a))!;
      const aBox = (await a.locator(CUR).boundingBox())!;
      expect((at.x - aBox.x) / aBox.width).toBeCloseTo(0.8, 1);
      const moves = await a.evaluate(() => (window as unknown as { laserMoves: number }).laserMoves);
      console.log(`[class] 31 laser moves in ${seconds.toFixed(2)} s on the projector: ${moves} style changes on a student's screen`);
      expect(moves).toBeLessThanOrEqual(Math.ceil(seconds * 30) + 4);
      await teacher.keyboard.press('l');
      await expect.poll(() => laserAt(a)).toBeNull();

      // Q, while a class is open, is the students' link.
      await teacher.keyboard.press('q');
      const code = teacher.locator('[data-qr][data-qr-class] svg');
      await code.waitFor();
      expect(await code.getAttribute('data-text')).toBe(`${link}#/${scene.slide}`);
      await teacher.keyboard.press('Escape');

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

  test('the class answers together: one answer per student, binned by the checker, hidden until revealed', async ({ decks }) => {
    const data = tempData();
    const relay = await spawnRelay({ DATA: data.data });
    try {
      const probe = await decks.open('#/1');
      const slide = await exerciseSlide(probe.page, 'quat-from-axis-angle');
      await probe.context.close();
      const { page: teacher, link } = await openClass(decks, relay, `#/${slide}`);
      const { presenter } = await decks.openPresenter(teacher);
      await presenter.locator('[data-class-link]').waitFor();
      expect(await presenter.locator('[data-class-link]').textContent()).toContain('class=');
      const a = await join(decks, link);
      const b = await join(decks, link, true);
      await expect.poll(() => countOf(presenter)).toBe(2);
      const cardIn = (p: Page): Locator => p.locator(`section[data-slide="${slide}"] [data-exercise="quat-from-axis-angle"]`);
      const send = cardIn(a).locator('[data-class-answer]');
      expect(await send.isVisible()).toBe(false);

      await presenter.keyboard.press('a');
      await send.waitFor();
      const q = makeProblem('quat-from-axis-angle', 0).groups[0].expected.map((v) => v.toFixed(4));
      const answer = async (p: Page, values: readonly string[]) => {
        const inputs = cardIn(p).locator('fieldset[data-group="q1"] input');
        for (let i = 0; i < values.length; i++) await inputs.nth(i).fill(values[i]);
        // Enter checks at once: the card's feedback lines are in before the button is pressed.
        await inputs.nth(values.length - 1).press('Enter');
        await cardIn(p).locator('[data-class-answer]').click();
        await expect.poll(() => cardIn(p).locator('.ex-class-note').textContent()).toContain('보냈습니다');
      };
      const bins = (p: Page) =>
        p.evaluate(() =>
          Object.fromEntries(
            [...document.querySelectorAll<HTMLElement>('[data-poll] [data-poll-bin]')].map((e) => [
              e.dataset.pollBin,
              Number(e.dataset.count),
            ]),
          ),
        );
      await answer(a, q);
      await expect.poll(() => bins(presenter)).toEqual({ right: 1 });
      // −q: the same rotation, said so in its own bin; and A changes their mind to (x, y, z, w) order.
      await answer(
        b,
        q.map((v) => (v.startsWith('-') ? v.slice(1) : v === '0.0000' ? v : `-${v}`)),
      );
      await expect.poll(() => bins(presenter)).toEqual({ right: 1, negated: 1 });
      await answer(a, [q[1], q[2], q[3], q[0]]);
      await expect.poll(() => bins(presenter)).toEqual({ right: 0, negated: 1, 'scalar-last': 1 });
      expect(await presenter.locator('[data-poll-bin="negated"] .class-poll-label').textContent()).toContain('같은 회전');

      // Hidden on the projector and the students' screens until the presenter reveals it.
      expect(await teacher.locator('[data-poll]').isVisible()).toBe(false);
      expect(await a.locator('[data-poll]').isVisible()).toBe(false);
      await presenter.keyboard.press('r');
      for (const p of [teacher, a, b]) await expect.poll(() => bins(p)).toEqual({ right: 0, negated: 1, 'scalar-last': 1 });
      await expect.poll(() => teacher.locator('[data-poll]').isVisible()).toBe(true);
      // The poll ends: the students' button goes.
      await presenter.keyboard.press('a');
      await expect.poll(() => send.isVisible()).toBe(false);
      await expect.poll(() => teacher.locator('[data-poll]').isVisible()).toBe(false);
    } finally {
      await relay.stop();
      data.remove();
    }
  });

  test('an unknown room is refused; the relay killed and restarted: everyone works alone and says so, then resumes where the presenter is', async ({
    decks,
  }) => {
    const data = tempData();
    let relay = await spawnRelay({ DATA: data.data });
    try {
      // A link to a room the relay does not know: refused, said so, and the deck works alone.
      const { page: lost } = await decks.open('#/3', { query: `?class=${newId()}&relay=${relay.url}`, problemsExpected: true });
      await lost.locator('[data-notice="class-refused"]').waitFor({ timeout: 15_000 });
      expect(await lost.locator('[data-notice="class-refused"]').textContent()).toContain('이 수업을 찾을 수 없습니다');
      await lost.keyboard.press('ArrowRight');
      expect(await currentSlide(lost)).toBe(4);
      await lost.close();

      const { page: teacher, problems: tp } = await decks.open('#/3', { query: `?relay=${relay.url}`, problemsExpected: true });
      await teacher.keyboard.press('c');
      await teacher.locator('.class-chip[data-status="connected"]').waitFor({ timeout: 20_000 });
      const link = (await teacher.locator('[data-class-link]').getAttribute('href'))!;
      const { page: s, problems: sp } = await joinWatched(decks, link, false, true);
      await teacher.keyboard.press('ArrowRight');
      await expect.poll(() => currentSlide(s)).toBe(4);
      await new Promise((r) => setTimeout(r, 1500)); // the relay stores a room a second after its last change
      await relay.stop('SIGKILL');

      await s.locator('[data-notice="class-offline"]').waitFor({ timeout: 15_000 });
      expect(await s.locator('[data-notice="class-offline"]').textContent()).toContain('수업 서버에 연결할 수 없습니다 — 혼자 보기');
      await s.locator('.class-chip[data-status="offline"]').waitFor();
      // Both decks go on working alone.
      await teacher.keyboard.press('ArrowRight');
      await teacher.keyboard.press('ArrowRight');
      expect(await currentSlide(teacher)).toBe(6);
      expect(await currentSlide(s)).toBe(4);

      relay = await spawnRelay({ DATA: data.data, PORT: String(relay.port) });
      await s.locator('.class-chip[data-status="connected"]').waitFor({ timeout: 30_000 });
      await expect.poll(() => currentSlide(s), { timeout: 15_000 }).toBe(6);
      await teacher.keyboard.press('ArrowRight');
      await expect.poll(() => currentSlide(s)).toBe(7);
      // The presenter reloads: the same room, and the students follow on.
      await teacher.reload();
      await deckReady(teacher);
      await teacher.locator('.class-chip[data-status="connected"]').waitFor({ timeout: 20_000 });
      expect(await teacher.locator('[data-class-link]').getAttribute('href')).toBe(link);
      await teacher.evaluate(() => (location.hash = '#/9'));
      await expect.poll(() => currentSlide(s)).toBe(9);
      // What the pages said: only the browser's own words for a refused websocket, no error of the deck's.
      for (const p of [...tp, ...sp]) expect(p).toMatch(/WebSocket connection to 'ws:\/\/127\.0\.0\.1:\d+\/' failed/);
    } finally {
      await relay.stop();
      data.remove();
    }
  });
});
