// The English source format (slides/README.md, "English"): a chapter's translation units, the
// catalog the extractor writes and merges, the translation check's findings with their file and
// line, and the English rendering.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { checkTranslations, renderSlides, translationUnits } from '../../src/build/i18n';
import { catalogFile, readCatalog, similarity, writeCatalog, type Catalog } from '../../src/build/po';
import { formatFindings } from '../../src/build/lint';
import { parseChapter, readSlideSources, slidesPlugin, type SlideSource, type TranslationUnit } from '../../src/build/slides';
import { DeckSource } from '../../src/build/deck';
import { extractCatalogs } from '../../src/build/i18n-extract';

const FILE = 'slides/99-fixture.md';
const PO = 'slides/en/99-fixture.po';

/** A chapter with one of each kind of text, and texts that are not units. */
const LINES = [
  '<!-- chapter: 테스트 장 -->', //                          1
  '',
  '# 회전 $R(\\theta)$ 소개 {#fx-intro}', //                  3
  '',
  '회전 행렬은 $R(\\theta)$ 로 씁니다.', //                    5
  '',
  '- 첫째 항목 $x$', //                                       7
  '- second item, English only',
  '',
  '| 표현 | 값 |', //                                         10
  '| --- | --- |',
  '| 각도 | 1 |', //                                          12
  '',
  '$$R = \\begin{bmatrix} 1 \\end{bmatrix}$$',
  '',
  '$q_0 \\cdot q_1$', //                                      16: a formula alone is shared
  '',
  '::: erratum',
  '원본: $a$. 맞는 식은 $b$ 입니다.', //                         19
  ':::',
  '',
  '::: figure 두 축의 그림', //                                 22
  '<svg viewBox="0 0 10 10" role="img" aria-label="두 축">', // 23
  '<text x="1" y="1">실선 +</text><text x="2" y="2">x₀</text>', // 24
  '</svg>',
  ':::',
  '',
  '::: scene rotation-2d {"theta": 30}',
  '',
  'Note:',
  '노트 문단입니다.', //                                        31
  '',
  '- 노트 항목 `code`', //                                      33
  '',
  '---',
  '',
  '## Second slide {#fx-second}', //                          37: no Hangul, shared
  '',
  '회전 행렬은 $R(\\theta)$ 로 씁니다.', //                     39: the same Korean on another slide
  '',
  'Note:',
  'notes in English only',
];
const fixture = (lines = LINES): SlideSource => ({ file: FILE, text: lines.join('\n') });
const units = translationUnits(fixture());
const rows = (us: readonly TranslationUnit[]) => us.map((u) => `${u.line} ${u.ctxt} ${u.kind}: ${u.msgid}`);

/** The fixture's catalog with `english` (Korean → English) filled in. */
function translated(english: Record<string, string>, us = units): Catalog {
  const cat = readCatalog(PO, writeCatalog(FILE, us, null));
  return { ...cat, entries: cat.entries.map((e) => ({ ...e, msgstr: english[e.msgid] ?? e.msgstr })) };
}

const ENGLISH: Record<string, string> = {
  '테스트 장': 'Test chapter',
  '회전 $R(\\theta)$ 소개': 'Introducing the rotation $R(\\theta)$',
  '회전 행렬은 $R(\\theta)$ 로 씁니다.': 'We write the rotation matrix as $R(\\theta)$.',
  '첫째 항목 $x$': 'first item $x$',
  표현: 'form',
  값: 'value',
  각도: 'angle',
  '원본: $a$. 맞는 식은 $b$ 입니다.': 'Printed: $a$. The right formula is $b$.',
  '두 축의 그림': 'Two axes, the {ko:축}',
  '두 축': 'two axes',
  '실선 +': 'solid {ko:실선} +',
  '노트 문단입니다.': 'A note paragraph.',
  '노트 항목 `code`': 'a note item `code`',
};

describe('translationUnits', () => {
  it('finds every text with Hangul, in slide order, with its line, slide id and kind', () => {
    expect(rows(units)).toEqual([
      '1 chapter chapter: 테스트 장',
      '3 fx-intro title: 회전 $R(\\theta)$ 소개',
      '5 fx-intro text: 회전 행렬은 $R(\\theta)$ 로 씁니다.',
      '7 fx-intro text: 첫째 항목 $x$',
      '10 fx-intro text: 표현',
      '10 fx-intro text: 값',
      '12 fx-intro text: 각도',
      '19 fx-intro text: 원본: $a$. 맞는 식은 $b$ 입니다.',
      '22 fx-intro caption: 두 축의 그림',
      '23 fx-intro svg: 두 축',
      '24 fx-intro svg: 실선 +',
      '31 fx-intro note: 노트 문단입니다.',
      '33 fx-intro note: 노트 항목 `code`',
      '39 fx-second text: 회전 행렬은 $R(\\theta)$ 로 씁니다.',
    ]);
    expect(units.every((u) => u.file === FILE)).toBe(true);
  });

  it('leaves out formulas, code, directives and English-only text: they are shared', () => {
    const ids = units.map((u) => u.msgid).join('\n');
    for (const shared of ['$$', 'q_0 \\cdot q_1', 'second item', 'Second slide', 'rotation-2d', 'x₀', 'English only'])
      expect(ids).not.toContain(shared);
  });

  it('gives a multi-line paragraph as one unit, its lines joined as markdown-it joins them', () => {
    const [, , u] = translationUnits(fixture(['<!-- chapter: 장 -->', '## 제목 {#t}', '첫 줄', '둘째 줄 $y$', '', 'Note: 노트']));
    expect(u).toMatchObject({ line: 3, msgid: '첫 줄\n둘째 줄 $y$', kind: 'text' });
  });
});

describe('the catalog', () => {
  const written = writeCatalog(FILE, units, null);

  it('is a gettext PO file: header Language: en, one entry per slide and Korean, references current', () => {
    expect(written).toMatch(/^msgid ""\nmsgstr ""\n"Project-Id-Version: orientation slides\\n"\n"Language: en\\n"/m);
    expect(written).toContain(
      '#: slides/99-fixture.md:5\n#. text\nmsgctxt "fx-intro"\nmsgid "회전 행렬은 $R(\\\\theta)$ 로 씁니다."\nmsgstr ""\n',
    );
    // The same Korean on two slides is two entries (each slide's own English); within a slide, one.
    const cat = readCatalog(PO, written);
    expect(cat.entries.map((e) => `${e.ctxt}|${e.msgid}`)).toEqual(units.map((u) => `${u.ctxt}|${u.msgid}`));
    expect(cat.entries.every((e) => e.msgstr === '' && !e.fuzzy && !e.obsolete)).toBe(true);
    // Each entry knows its msgid's line in the file.
    const lines = written.split('\n');
    for (const e of cat.entries) expect(lines[e.line - 1]).toBe(`msgid ${JSON.stringify(e.msgid).replace(/\\\\/g, '\\\\')}`);
  });

  it('keeps every English when extracted again from unchanged Korean, and is the same file', () => {
    const old = translated(ENGLISH);
    const again = writeCatalog(FILE, units, old);
    const cat = readCatalog(PO, again);
    expect(cat.entries.filter((e) => e.msgstr).length).toBe(units.length);
    expect(cat.entries.find((e) => e.ctxt === 'fx-intro' && e.msgid.startsWith('회전 행렬은'))?.msgstr).toBe(
      'We write the rotation matrix as $R(\\theta)$.',
    );
    expect(writeCatalog(FILE, units, cat)).toBe(again);
  });

  it('marks an English fuzzy when its Korean changed, with the old Korean as #| msgid; keeps a removed English as #~', () => {
    const old = translated(ENGLISH);
    const edited = LINES.map((l, i) => (i === 4 ? '회전 행렬은 $R(\\theta)$ 로 적습니다.' : i === 32 ? '' : l));
    const newUnits = translationUnits(fixture(edited));
    const text = writeCatalog(FILE, newUnits, old);
    expect(text).toContain(
      '#: slides/99-fixture.md:5\n#. text\n#, fuzzy\n#| msgid "회전 행렬은 $R(\\\\theta)$ 로 씁니다."\nmsgctxt "fx-intro"\nmsgid "회전 행렬은 $R(\\\\theta)$ 로 적습니다."\nmsgstr "We write the rotation matrix as $R(\\\\theta)$."\n',
    );
    expect(text).toContain('#~ msgctxt "fx-intro"\n#~ msgid "노트 항목 `code`"\n#~ msgstr "a note item `code`"');
    const cat = readCatalog(PO, text);
    expect(cat.entries.filter((e) => e.fuzzy).map((e) => e.msgid)).toEqual(['회전 행렬은 $R(\\theta)$ 로 적습니다.']);
    // The other slide's identical Korean is untouched: still translated.
    expect(cat.entries.find((e) => e.ctxt === 'fx-second')).toMatchObject({
      fuzzy: false,
      msgstr: 'We write the rotation matrix as $R(\\theta)$.',
    });
    // The check names the fuzzy one at its Korean line; the Korean edited back has its English as it was.
    expect(formatFindings(checkTranslations(newUnits, [cat]))).toMatch(
      /^slides\/99-fixture\.md:5: the English of "회전 행렬은 \$R\(\\theta\)\$ 로 적습니다\." is fuzzy .* slides\/en\/99-fixture\.po:\d+$/,
    );
    const back = readCatalog(PO, writeCatalog(FILE, units, cat));
    expect(back.entries.filter((e) => e.fuzzy || e.obsolete || !e.msgstr)).toEqual([]);
    expect(back.entries.find((e) => e.msgid === '노트 항목 `code`')?.msgstr).toBe('a note item `code`');
  });

  it('measures how alike two Korean texts are', () => {
    expect(similarity('회전 행렬은 씁니다', '회전 행렬은 씁니다')).toBe(1);
    expect(similarity('회전 행렬은 $R$ 로 씁니다.', '회전 행렬은 $R$ 로 적습니다.')).toBeGreaterThan(0.6);
    expect(similarity('회전 행렬', '노트 항목')).toBe(0);
  });
});

describe('checkTranslations', () => {
  const check = (cat: Catalog, us = units) =>
    formatFindings(checkTranslations(us, [cat]))
      .split('\n')
      .filter(Boolean);
  const full = translated(ENGLISH);
  const lineOf = (cat: Catalog, msgid: string, field: 'line' | 'strLine' = 'line') => cat.entries.find((e) => e.msgid === msgid)![field];

  it('passes a complete catalog', () => {
    expect(check(full)).toEqual([]);
  });

  it('names a text with no entry at its Korean line, and an empty msgstr with the PO line too', () => {
    const missing = { ...full, entries: full.entries.filter((e) => e.msgid !== '값') };
    expect(check(missing)).toEqual([`${FILE}:10: no English for "값" — add it to ${PO}`]);
    const empty = { ...full, entries: full.entries.map((e) => (e.msgid === '각도' ? { ...e, msgstr: '' } : e)) };
    expect(check(empty)).toEqual([`${FILE}:12: no English for "각도" — add it to ${PO}:${lineOf(full, '각도')}`]);
  });

  it('names an entry whose Korean is gone at its PO line', () => {
    const edited = translationUnits(fixture(LINES.map((l, i) => (i === 11 ? '| 각 | 1 |' : l))));
    expect(check(full, edited)).toEqual([
      `${FILE}:12: no English for "각" — add it to ${PO}`,
      `${PO}:${lineOf(full, '각도')}: no Korean text "각도" any more — run npm run i18n:extract`,
    ]);
  });

  it('fails an English whose inline formulas are not the Korean’s', () => {
    const wrong = translated({ ...ENGLISH, '회전 행렬은 $R(\\theta)$ 로 씁니다.': 'We write it $R(\\phi)$, or $R$.' });
    const at = wrong.entries.find((e) => e.ctxt === 'fx-intro' && e.msgid.startsWith('회전 행렬은'))!.strLine;
    const second = wrong.entries.find((e) => e.ctxt === 'fx-second')!.strLine;
    const said = `the English of "회전 행렬은 $R(\\theta)$ 로 씁니다." must have the Korean's formulas: missing $R(\\theta)$; not in the Korean $R(\\phi)$ $R$`;
    expect(check(wrong)).toEqual([`${PO}:${at}: ${said}`, `${PO}:${second}: ${said}`]);
    // The same formulas in another order are right.
    expect(check(translated({ ...ENGLISH, '원본: $a$. 맞는 식은 $b$ 입니다.': '$b$ is right, not the printed $a$.' }))).toEqual([]);
  });

  it('fails Hangul in the English outside a {ko:…} mark, and allows it inside one', () => {
    const bad = translated({ ...ENGLISH, '노트 문단입니다.': 'A note 문단.' });
    expect(check(bad)).toEqual([
      `${PO}:${lineOf(bad, '노트 문단입니다.', 'strLine')}: Hangul in the English of "노트 문단입니다.": translate it, or mark a Korean term kept on purpose as {ko:…}`,
    ]);
    expect(check(translated({ ...ENGLISH, '노트 문단입니다.': 'A note ({ko:문단}).' }))).toEqual([]);
  });

  it('names a chapter with no catalog once', () => {
    expect(formatFindings(checkTranslations(units, []))).toBe(`${FILE}:1: no English catalog ${PO} — run npm run i18n:extract`);
  });
});

describe('renderSlides', () => {
  const [intro, second] = renderSlides([fixture()], 'en', [translated(ENGLISH)]);

  it('renders the English by the Korean path: the same HTML as the chapter written in English', () => {
    const english = LINES.map((l) => l)
      .join('\n')
      .replace('테스트 장', 'Test chapter')
      .replace('회전 $R(\\theta)$ 소개', 'Introducing the rotation $R(\\theta)$')
      .replace(/회전 행렬은 \$R\(\\theta\)\$ 로 씁니다\./g, 'We write the rotation matrix as $R(\\theta)$.')
      .replace('첫째 항목', 'first item')
      .replace('| 표현 | 값 |', '| form | value |')
      .replace('| 각도 |', '| angle |')
      .replace('원본: $a$. 맞는 식은 $b$ 입니다.', 'Printed: $a$. The right formula is $b$.')
      .replace('aria-label="두 축"', 'aria-label="two axes"')
      .replace('실선 +', 'solid <tspan lang="ko">실선</tspan> +')
      .replace('노트 문단입니다.', 'A note paragraph.')
      .replace('노트 항목', 'a note item');
    const direct = parseChapter(
      { file: FILE, text: english.replace('두 축의 그림', 'Two axes, the AXIS') },
      { lang: 'en', translate: () => undefined },
    );
    expect(intro.html).toBe(direct[0].html.replace('Two axes, the AXIS', 'Two axes, the <span lang="ko">축</span>'));
    expect(intro.notesHtml).toBe(direct[0].notesHtml);
    expect(second.html).toBe(direct[1].html);
    expect([intro.title, intro.chapter, second.title]).toEqual(['Introducing the rotation R(θ)', 'Test chapter', 'Second slide']);
  });

  it('writes what the English should show, exactly', () => {
    const src = {
      file: FILE,
      text: '<!-- chapter: 장 -->\n## 제목 {#t}\n\n짐벌 락은 **문제**\n\n::: added\n추가 설명\n:::\n\nNote:\n노트',
    };
    const english = {
      장: 'Chapter',
      제목: 'Title',
      '짐벌 락은 **문제**': 'The {ko:짐벌 락} is a **problem**',
      '추가 설명': 'More',
      노트: 'Note',
    };
    const [s] = renderSlides([src], 'en', [translated(english, translationUnits(src))]);
    expect(s.html).toBe(
      '<h2>Title</h2>\n<p>The <span lang="ko">짐벌 락</span> is a <strong>problem</strong></p>\n' +
        '<aside class="added" role="note" aria-label="Added"><p class="added-tag">Added</p><div class="box-body"><p>More</p>\n</div></aside>\n',
    );
    expect(s.notesHtml).toBe('<p>Note</p>\n');
    expect([s.title, s.chapter]).toEqual(['Title', 'Chapter']);
  });

  it('keeps the Korean of a text without English, and the Korean deck as it is', () => {
    const [s] = renderSlides([fixture()], 'en', [translated({ ...ENGLISH, 각도: '' })]);
    expect(s.html).toContain('<td>각도</td>');
    expect(s.html).toContain('<th>form</th>');
    expect(renderSlides([fixture()], 'ko').map((x) => x.html)).toEqual(parseChapter(fixture()).map((x) => x.html));
  });
});

describe('the slides plugin', () => {
  it("with english: 'check', fails the build on a text that lacks its English, with its file and line", () => {
    const root = fs.mkdtempSync(path.join(os.tmpdir(), 'i18n-'));
    fs.mkdirSync(path.join(root, 'slides', 'en'), { recursive: true });
    fs.mkdirSync(path.join(root, 'src'));
    fs.writeFileSync(path.join(root, 'slides', '99-fixture.md'), fixture().text);
    const catalog = writeCatalog(FILE, units, translated({ ...ENGLISH, 값: '' }));
    fs.writeFileSync(path.join(root, PO), catalog);
    const html = (english: 'check' | 'off') => {
      const hook = slidesPlugin(new DeckSource(root), { english }).transformIndexHtml as {
        handler: (h: string, c: { filename: string }) => string;
      };
      return hook.handler('<!--slides-->', { filename: 'index.html' });
    };
    try {
      expect(html('off')).toContain('data-id="fx-intro"');
      expect(() => html('check')).toThrow(
        `English: 1 finding(s)\n${FILE}:10: no English for "값" — add it to ${PO}:${entryLine(catalog, '값')}`,
      );
      fs.writeFileSync(path.join(root, PO), writeCatalog(FILE, units, translated(ENGLISH)));
      expect(html('check')).toContain('data-id="fx-intro"');
      expect(new DeckSource(root).englishSlides()[0].title).toBe('Introducing the rotation R(θ)');
    } finally {
      fs.rmSync(root, { recursive: true, force: true });
    }
  });
});

describe('npm run i18n:extract', () => {
  it('writes a catalog per chapter, then leaves it as it is', () => {
    const root = fs.mkdtempSync(path.join(os.tmpdir(), 'i18n-'));
    try {
      fs.mkdirSync(path.join(root, 'slides'));
      fs.writeFileSync(path.join(root, FILE), fixture().text);
      expect(extractCatalogs(root)).toEqual([
        { file: PO, entries: 14, translated: 0, fuzzy: 0, untranslated: 14, obsolete: 0, changed: true },
      ]);
      expect(fs.readFileSync(path.join(root, PO), 'utf8')).toBe(writeCatalog(FILE, units, null));
      expect(extractCatalogs(root)[0].changed).toBe(false);
    } finally {
      fs.rmSync(root, { recursive: true, force: true });
    }
  });

  it('has been run on the deck: each slides/en/*.po is what it writes for the Korean as it is now', () => {
    const root = fileURLToPath(new URL('../..', import.meta.url));
    for (const src of readSlideSources(path.join(root, 'slides'))) {
      const file = catalogFile(src.file);
      const text = fs.readFileSync(path.join(root, file), 'utf8');
      expect(
        writeCatalog(src.file, translationUnits(src), readCatalog(file, text)),
        `${file} is behind its Korean: run npm run i18n:extract`,
      ).toBe(text);
    }
  });
});

/** The line of `msgid`'s entry in a catalog's text. */
function entryLine(text: string, msgid: string): number {
  return readCatalog(PO, text).entries.find((e) => e.msgid === msgid)!.line;
}
