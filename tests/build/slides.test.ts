import { describe, expect, it } from 'vitest';
import { parseChapter, parseDeck, renderDeck, splitSlides } from '../../src/build/slides';
import { readSlideSources } from '../../src/build/slides';
import { fileURLToPath } from 'node:url';

const chapter = (body: string, file = 'slides/99-test.md') => parseChapter({ file, text: `<!-- chapter: 테스트 -->\n${body}` });

describe('splitSlides', () => {
  it('splits at lines holding only ---, not inside code fences', () => {
    const parts = splitSlides('# a\nNote: n\n---\n## b\n```\n---\n```\nNote: m\n---\n## c\nNote: o');
    expect(parts.map((p) => p[0].text)).toEqual(['# a', '## b', '## c']);
    expect(parts[1].map((l) => l.text)).toContain('---');
    expect(parts[2][0].n).toBe(10);
  });
});

describe('parseChapter', () => {
  it('reads title, level, chapter, notes and renders math', () => {
    const [s] = chapter('# 제목 $\\theta$ {#title}\n\n본문 $x_1$\n\nNote:\n노트 *강조*');
    expect(s.title).toBe('제목 θ');
    expect(s.id).toBe('title');
    expect(s.html).toMatch(/<h1>제목 <span class="katex">[\s\S]*<\/h1>/);
    expect(s.html).not.toContain('{#');
    expect(renderDeck([s])).toContain('data-slide="1" data-id="title"');
    expect(s.level).toBe(1);
    expect(s.chapter).toBe('테스트');
    expect(s.html).toContain('class="katex"');
    expect(s.html).toContain('<annotation encoding="application/x-tex">x_1</annotation>');
    expect(s.notesHtml).toContain('<em>강조</em>');
    expect(s.html).not.toContain('Note:');
  });

  it('leaves $ inside code spans and fences alone', () => {
    const [s] = chapter('## t {#t}\n\n`a $ b`\n\n```cpp\nint $x = 1;\n```\n\nNote: n');
    expect(s.html).toContain('<code>a $ b</code>');
    expect(s.html).toContain('$x');
    expect(s.html).toContain('class="hljs"');
  });

  it('highlights C++ at build time', () => {
    const [s] = chapter('## t {#t}\n\n```cpp\nfloat x = acos(d); // 주석\n```\n\nNote: n');
    expect(s.html).toMatch(/<span class="hljs-type">float<\/span>/);
    expect(s.html).toContain('<span class="hljs-comment">// 주석</span>');
  });

  it('places a scene with its params and lays it beside the text', () => {
    const [s] = chapter('## t {#t}\n\n::: scene slerp-movers {"t": 0.25}\n\nNote: n');
    expect(s.scene).toEqual({ id: 'slerp-movers', params: { t: 0.25 } });
    const html = renderDeck([s]);
    expect(html).toContain('class="slide has-scene"');
    expect(html).toContain('data-scene="slerp-movers"');
    expect(html).toContain('data-params="{&quot;t&quot;:0.25}"');
  });

  it('marks top-level list items of a steps block', () => {
    const [s] = chapter('## t {#t}\n\n::: steps\n- a\n  - inner\n- b\n:::\n\n::: steps\n1. c\n:::\n\nNote: n');
    expect(s.steps).toBe(3);
    expect((s.html.match(/class="step"/g) ?? []).length).toBe(3);
    expect(s.html).toContain('<div class="steps"><ul>\n<li class="step" data-step="1">a');
    expect(s.html).toContain('<ol>\n<li class="step" data-step="3">c</li>'); // numbered on through the slide
    expect(s.html).toContain('<li>inner</li>');
  });

  it('renders erratum boxes and exercise cards', () => {
    const [s] = chapter('## t {#t}\n\n::: erratum\n인쇄된 식 $x$\n:::\n\n::: exercise quat-basics\n\nNote: n');
    expect(s.html).toContain('<aside class="erratum" role="note" aria-label="정정"><p class="erratum-tag">정정</p>');
    expect(s.html).toContain('<div class="exercise" data-exercise="quat-basics"></div>');
    expect(s.html).not.toMatch(/<p>\s*<div/);
    expect(s.exercises).toEqual(['quat-basics']);
  });
});

describe('nesting and captions', () => {
  it('fills blocks nested in blocks', () => {
    const [s] = chapter('## t {#t}\n\n:::: steps\n- a\n\n  ::: erratum\n  틀림 $x$\n  :::\n- b\n::::\n\nNote: n');
    expect(s.html).not.toContain('<!--block:');
    expect(s.html).toContain('class="erratum"');
    expect(s.steps).toBe(2);
  });
  it('shows a figure caption, which names a drawing that has no name of its own', () => {
    const [s] = chapter('## t {#t}\n\n::: figure 빨간 축은 -45°\n<svg viewBox="0 0 1 1"></svg>\n:::\n\nNote: n');
    expect(s.html).toContain('<figcaption id="figure-99-test-4">빨간 축은 -45°</figcaption>');
    expect(s.html).toContain('<svg aria-labelledby="figure-99-test-4" role="img" viewBox="0 0 1 1">');
  });

  it('a figure’s drawing is an image: its own aria-label or <title> is kept, over several lines too', () => {
    const [s] = chapter(
      '## t {#t}\n\n::: figure 캡션\n<svg viewBox="0 0 1 1" aria-label="긴 설명">\n<rect width="1" height="1"/>\n</svg>\n:::\n\n' +
        '::: figure\n<svg viewBox="0 0 1 1" role="presentation">\n<title>제목</title>\n</svg>\n:::\n\nNote: n',
    );
    expect(s.html).toContain('<svg role="img" viewBox="0 0 1 1" aria-label="긴 설명">');
    expect(s.html).toContain('<figcaption>캡션</figcaption>');
    expect(s.html).toContain('<svg viewBox="0 0 1 1" role="img">\n<title>제목</title>');
    expect(s.html).not.toContain('aria-labelledby');
  });

  it('every figure of the deck’s slides has a named drawing', () => {
    const figures = readSlideSources(fileURLToPath(new URL('../../slides', import.meta.url)))
      .flatMap((f) => parseChapter(f))
      .flatMap((sl) => sl.html.match(/<figure class="figure">[\s\S]*?<\/figure>/g) ?? []);
    expect(figures.length).toBeGreaterThanOrEqual(5);
    for (const f of figures) {
      const svg = /<svg\b[^>]*>/.exec(f)![0];
      expect(svg).toContain('role="img"');
      expect(svg).toMatch(/aria-label="[^"]+"|aria-labelledby="([^"]+)"/);
      const by = /aria-labelledby="([^"]+)"/.exec(svg)?.[1];
      if (by) expect(f).toContain(`<figcaption id="${by}">`);
    }
  });
});

describe('build errors name the file and line', () => {
  const fails = (body: string, re: RegExp) => expect(() => chapter(body)).toThrow(re);
  it('unknown scene', () => fails('## t {#t}\n\n::: scene nope {}\n\nNote: n', /slides\/99-test\.md:4: scene "nope": unknown scene/));
  it('bad scene params', () => fails('## t {#t}\n\n::: scene slerp-movers {"t": 2}\n\nNote: n', /:4: .*"t" must be in \[0, 1\]/));
  it('unknown scene param', () => fails('## t {#t}\n::: scene slerp-movers {"speed": 2}\nNote: n', /:3: .*unknown parameter "speed"/));
  it('invalid JSON', () => fails('## t {#t}\n\n::: scene slerp-movers {t: 1}\n\nNote: n', /:4: .*not valid JSON/));
  it('two scenes on one slide', () =>
    fails('## t {#t}\n::: scene angle-2d\n::: scene slerp-movers\nNote: n', /:4: a slide holds at most one scene/));
  it('unknown exercise', () => fails('## t {#t}\n::: exercise nope\nNote: n', /:3: unknown exercise "nope"/));
  it('unknown directive', () => fails('## t {#t}\n::: video x\nNote: n', /:3: unknown directive/));
  it('unclosed container', () => fails('## t {#t}\n::: steps\n- a\nNote: n', /:3: "::: steps" is never closed/));
  it('a box nested with as many colons as its outer', () =>
    fails('## t {#t}\n::: steps\n- a\n::: erratum\nx\n:::\n:::\nNote: n', /:5: a box inside "::: steps" opens with fewer colons/));
  it('a ":::" that closes no box', () => fails('## t {#t}\n\ntext\n:::\nNote: n', /:5: ":::" closes no box/));
  it('missing notes', () => fails('## t {#t}\n\ntext', /:2: slide has no speaker notes/));
  it('a figure’s drawing with no name and no caption', () =>
    fails(
      '## t {#t}\n\n::: figure\n<svg viewBox="0 0 1 1">\n<rect/>\n</svg>\n:::\n\nNote: n',
      /slides\/99-test\.md:5: a figure’s <svg> needs a name/,
    ));
  it('a figure’s one-line drawing with no name and no caption', () =>
    fails('## t {#t}\n\n::: figure\n\n<svg viewBox="0 0 1 1"></svg>\n:::\n\nNote: n', /:6: a figure’s <svg> needs a name/));
  it('missing title', () => fails('text\n\nNote: n', /:2: slide has no "#" or "##" title/));
  it('missing slide id', () => fails('## t\n\nNote: n', /:2: the title needs a slide id/));
  it('malformed slide id', () => fails('## t {#Quat_Two}\n\nNote: n', /:2: slide id "Quat_Two": use lower-case words/));
  it('a slide id used twice', () =>
    expect(() =>
      parseDeck([
        { file: 'slides/01-a.md', text: '<!-- chapter: A -->\n## a {#same}\nNote: n' },
        { file: 'slides/02-b.md', text: '<!-- chapter: B -->\n\n## b {#same}\nNote: n' },
      ]),
    ).toThrow(/slides\/02-b\.md:3: slide id "same" is used twice \(first at slides\/01-a\.md:2\)/));
  it('bad KaTeX', () => fails('## t {#t}\n\nline\n\n$\\frac{1}$\n\nNote: n', /:6: KaTeX:/));
  it('unclosed math', () => fails('## t {#t}\n\n$x + y\n\nNote: n', /:4: unclosed \$ math|spans a blank line/));
  it('script tags', () => fails('## t {#t}\n<script>alert(1)</script>\nNote: n', /:3: scripts and inline event handlers/));
  it('event handlers', () => fails('## t {#t}\n<img src=x onerror="alert(1)">\nNote: n', /:3: scripts/));
  it('missing chapter line', () =>
    expect(() => parseChapter({ file: 'slides/x.md', text: '## t {#t}\nNote: n' })).toThrow(/slides\/x\.md:1: the first line/));
});

describe('the lecture in slides/', () => {
  it('builds without error, every slide titled and with notes', () => {
    const dir = fileURLToPath(new URL('../../slides', import.meta.url));
    const slides = parseDeck(readSlideSources(dir));
    expect(slides.length).toBeGreaterThan(0);
    for (const s of slides) {
      expect(s.title.length, `${s.file}:${s.line}`).toBeGreaterThan(0);
      expect(s.notesHtml.length, `${s.file}:${s.line}`).toBeGreaterThan(0);
    }
  });
});
