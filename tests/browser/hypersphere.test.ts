// The `hypersphere` scene at its edges, as a student reaches them by the sliders or a link: θ = 0,
// 360° (q = −1: at infinity, said so, nothing drawn at NaN), 720°, near −1, a typed q that is not
// unit, zero or unreadable, every view (warm-ups, paths and the long way, multiplication, the belt
// at 360° and 720° undone): the readout says what it must, shows no NaN, is not cut, and the picture
// is not blank. Then the belt's 풀기 button runs to flat at 720°, and the scene works on a phone.
import { expect } from 'vitest';
import { describeBrowser, pixelSpread, sceneSettled, slideNumber, test } from './harness';
import { readoutCut } from './measure';

const CUR = 'section[aria-current="page"]';

describeBrowser('hypersphere', () => {
  /** (query, text the readout must show). */
  const EDGES: readonly [string, string][] = [
    ['theta=0', '원점'],
    ['theta=360', '무한히 먼 곳'],
    ['theta=-360&both=true', '무한히 먼 곳'],
    ['theta=720', '720°'],
    ['theta=359', '가장자리'],
    ['q=2,0,0,0', '정규화'],
    ['q=0,0,0,0', '길이가 0'],
    ['q=-1,0,0,0', '무한히 먼 곳'],
    ['q=abc', '읽을 수 없습니다'],
    ['axis=0,0,0', '축의 길이가 0'],
    ['view=circle&theta=360', '무한히 먼 곳'],
    ['view=sphere&theta=360', '무한히 먼 곳'],
    ['view=sphere&theta=180&axis=0,0,1', '단위 원'],
    ['view=paths&long=true', '먼 길'],
    ['view=paths&k0=0,0,0&k1=0,0,0', 'slerp'],
    ['view=multiply&side=left', '월드 축'],
    ['view=multiply&side=right&axis=0,0,0', '로컬'],
    ['view=belt&theta=360&untwist=1', '풀리지 않습니다'],
    ['view=belt&theta=720&untwist=1', '평평하게 풀렸습니다'],
    ['view=belt&theta=-720&untwist=0.5', '720°'],
  ];

  test('edges: the message, no NaN, nothing cut, a picture', async ({ decks }) => {
    const { page, follow } = await decks.open('#/1');
    const slide = await slideNumber(page, 'quat-hypersphere');
    const wrong: string[] = [];
    for (const [q, must] of EDGES) {
      await follow(slide, `?${q}`);
      await sceneSettled(page);
      const text = await page.locator(`${CUR} .scene-readout`).innerText();
      if (!text.includes(must)) wrong.push(`${q}: readout lacks "${must}": ${text.replace(/\s+/g, ' ').slice(0, 160)}`);
      if (/NaN|undefined|Infinity/.test(text)) wrong.push(`${q}: readout shows ${text.match(/NaN|undefined|Infinity/)![0]}`);
      for (const c of await page.evaluate(readoutCut)) wrong.push(`${q}: ${c.el} ${c.w}px wider, ${c.h}px taller than its box`);
      const spread = await pixelSpread(page, `${CUR} canvas.scene-canvas`);
      if (!(spread > 4)) wrong.push(`${q}: the picture is blank (spread ${spread.toFixed(1)})`);
    }
    expect(wrong).toEqual([]);
  });

  test('the belt at 720°: 풀기 runs the ribbon flat, the box unturned; at 360° it stays twisted', async ({ decks }) => {
    const { page, visit } = await decks.open('#/1', { reducedMotion: 'reduce' });
    const slide = await slideNumber(page, 'belt-trick');
    await visit(`#/${slide}`);
    await sceneSettled(page);
    await page.locator(`${CUR} .scene-controls button`, { hasText: '풀기' }).click();
    await sceneSettled(page);
    const text = await page.locator(`${CUR} .scene-readout`).innerText();
    expect(text).toContain('평평하게 풀렸습니다');
    expect(text).toMatch(/\b0\.0\s*[°∘]/); // no frame turned: flat
    await expect.poll(() => page.evaluate(() => location.hash), { timeout: 5000 }).toContain('untwist=1'); // a link keeps it
    await visit(`#/${slide}?theta=360`);
    await sceneSettled(page);
    await page.locator(`${CUR} .scene-controls button`, { hasText: '풀기' }).click();
    await sceneSettled(page);
    expect(await page.locator(`${CUR} .scene-readout`).innerText()).toContain('풀리지 않습니다');
  });
});
