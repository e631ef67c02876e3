// The deck's version (DeckSource.version) and its file (version.json), and the deploy test's hook
// that inserts a slide (ORIENTATION_EXTRA_SLIDE).
import { afterAll, describe, expect, it } from 'vitest';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { DeckSource } from '../../src/build/deck';
import { EXTRA_SLIDE, EXTRA_SLIDE_ENV, insertSlide, parseDeck, readSlideSources, withExtraSlide } from '../../src/build/slides';
import { versionFileSource } from '../../src/build/version';

/** A copy of what a build is made from (slides, sources, pages), to change. */
function copyTree(): string {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'orientation-version-'));
  for (const f of ['slides', 'src', 'index.html', 'converter.html']) fs.cpSync(f, path.join(dir, f), { recursive: true });
  return dir;
}

/** Runs `fn` with the hook set to `value`. */
function withEnv<T>(value: string, fn: () => T): T {
  const before = process.env[EXTRA_SLIDE_ENV];
  process.env[EXTRA_SLIDE_ENV] = value;
  try {
    return fn();
  } finally {
    if (before === undefined) delete process.env[EXTRA_SLIDE_ENV];
    else process.env[EXTRA_SLIDE_ENV] = before;
  }
}

const tree = copyTree();
afterAll(() => fs.rmSync(tree, { recursive: true, force: true }));

describe('DeckSource.version', () => {
  const version = new DeckSource('.').version();

  it('is 12 hex digits, the same for the same tree (another reader, a copy elsewhere, read again)', () => {
    expect(version).toMatch(/^[0-9a-f]{12}$/);
    const copy = new DeckSource(tree);
    expect(copy.version()).toBe(version);
    copy.invalidate();
    expect(copy.version()).toBe(version);
  });

  it('changes when a slide changes, and back when the change is undone', () => {
    const file = path.join(tree, 'slides', '05-euler.md');
    const text = fs.readFileSync(file, 'utf8');
    try {
      fs.writeFileSync(file, text.replace(/\nNote:\n/, '\nNote:\n한 문장을 더 말합니다.\n'));
      expect(new DeckSource(tree).version()).not.toBe(version);
    } finally {
      fs.writeFileSync(file, text);
    }
    expect(new DeckSource(tree).version()).toBe(version);
  });

  it('changes with the inserted slide of the deploy test, and its file lists the slides in order', () => {
    const plain = JSON.parse(versionFileSource(new DeckSource('.'))) as { version: string; slides: string[] };
    expect(plain.version).toBe(version);
    const extra = withEnv('3', () => {
      const deck = new DeckSource('.');
      return { version: deck.version(), file: JSON.parse(versionFileSource(deck)) as typeof plain };
    });
    expect(extra.version).not.toBe(version);
    expect(extra.file.version).toBe(extra.version);
    expect(extra.file.slides).toEqual([...plain.slides.slice(0, 2), 'deploy-test-inserted', ...plain.slides.slice(2)]);
  });
});

describe('the deploy test’s inserted slide', () => {
  const sources = readSlideSources('slides');
  const ids = parseDeck(sources).map((s) => s.id);

  it('goes in as the slide asked for: inside a chapter, after a chapter’s last slide, at the very end', () => {
    const perFile = sources.map((s) => parseDeck([s]).length);
    for (const at of [3, perFile[0] + 1, perFile[0] + 2, ids.length + 1]) {
      const slides = parseDeck(insertSlide(sources, EXTRA_SLIDE, at));
      expect(slides.map((s) => s.id)).toEqual([...ids.slice(0, at - 1), 'deploy-test-inserted', ...ids.slice(at - 1)]);
      // Right after slide at − 1, in its chapter.
      expect(slides[at - 1].chapter).toBe(slides[at - 2].chapter);
      expect(slides[at - 1].title).toBe('배포 시험용 슬라이드');
    }
  });

  it('is off unless asked for, and a bad setting stops the build', () => {
    expect(withExtraSlide(sources, undefined)).toEqual(sources);
    expect(withExtraSlide(sources, '')).toEqual(sources);
    for (const bad of ['1', '0', 'x', '3.5', String(ids.length + 2)])
      expect(() => withExtraSlide(sources, bad)).toThrow(/ORIENTATION_EXTRA_SLIDE=.*: a slide number from 2 to/);
  });
});
