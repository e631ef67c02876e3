// The slide lint: duplicate titles, "사원 수", "->" outside code, the blocklist; each finding with
// file:line; code, math and comments exempt; and the deck itself passes (as the build requires).
import { describe, expect, it } from 'vitest';
import fs from 'node:fs';
import path from 'node:path';
import { formatFindings, lintDeck, lintProse, lintSlideTags, lintTitles, proseLines, slideTags } from '../../src/build/lint';
import { DeckSource } from '../../src/build/deck';
import { BLOCKLIST, parseBlocklist } from '../../src/build/lint-words';
import { readSlideSources } from '../../src/build/slides';

const src = (text: string, file = 'slides/99-test.md') => ({ file, text });

describe('slide lint', () => {
  it('reports a title used twice, at the second one, naming the first', () => {
    const a = src('<!-- chapter: A -->\n\n# Intro\n\nNote:\nx\n\n---\n\n## 보간\n\nNote:\ny\n', 'slides/01-a.md');
    const b = src('<!-- chapter: B -->\n\n## 보간\n\nNote:\nz\n', 'slides/02-b.md');
    expect(lintTitles([a, b])).toEqual([
      { file: 'slides/02-b.md', line: 3, message: 'duplicate slide title "보간" (first at slides/01-a.md:10)' },
    ]);
    // Titles differing only in case or spacing are duplicates too; distinct titles are not.
    expect(lintTitles([src('## 2D  Matrix\n'), src('## 2d matrix\n', 'x.md')])).toHaveLength(1);
    expect(lintTitles([src('## 보간 (1/2)\n## 보간 (2/2)\n')])).toEqual([]);
    // A "#" inside a code fence is not a title.
    expect(lintTitles([src('## T\n```cpp\n# T\n```\n')])).toEqual([]);
  });

  it('reports "사원 수" and "->" in prose with their line, not in code, math or comments', () => {
    const text = [
      '<!-- chapter: X -->', // 1: "-->" of a comment is no arrow
      '## 사원 수 회전', // 2
      '- 로테이션 1 -> 로테이션 2', // 3
      '- `a->b` 와 $a \\to b$ 는 괜찮음', // 4
      '```cpp', // 5
      'p->next; // 사원 수', // 6
      '```', // 7
      '$$', // 8
      'x -> y', // 9
      '$$', // 10
      'Note:', // 11
      '회전 -> 결합', // 12
    ].join('\n');
    expect(formatFindings(lintProse(src(text)))).toBe(
      [
        'slides/99-test.md:2: "사원 수": write "사원수"',
        'slides/99-test.md:3: write → instead of "->" outside code',
        'slides/99-test.md:12: write → instead of "->" outside code',
      ].join('\n'),
    );
  });

  it('reports each blocklisted spacing and particle mistake, and passes the fixed wording', () => {
    const cases: [string, RegExp][] = [
      ['## 아직 까지 다루지 않은 부분', /아직까지/],
      ['- 회전을 고려 하지 않았음', /고려하/],
      ['- 점을 회전 시키려면', /회전시키/],
      ['- 변환된 축에 해당 됨', /해당됨/],
      ['## Axis angle를 이용한 벡터 회전', /Axis angle을/],
      ['- 이를 quaternion라고 하며', /사원수라고/],
      ['- 3x3 행렬이 아닌 4x4을 사용', /4x4를/],
      ['- 복소수 slerp과 동일', /slerp와/],
    ];
    for (const [line, right] of cases) {
      const found = lintProse(src(line));
      expect(found, line).toHaveLength(1);
      expect(found[0].message).toMatch(right);
      expect(found[0].line).toBe(1);
    }
    const fixed = [
      '## 아직까지 다루지 않은 부분',
      '- 회전을 고려하지 않았음',
      '- 회전시키려면',
      '- 해당됨',
      '## Axis angle을 이용한 벡터 회전',
    ];
    for (const line of fixed) expect(lintProse(src(line)), line).toEqual([]);
  });

  it('the second edit’s rules (issue 24): 사이시옷, spacing, one term, English in Korean, attached particles — each line one finding, its fix none', () => {
    const cases: [string, string, RegExp][] = [
      ['- 결과 값은 30°에서', '- 결괏값은 30°에서', /결괏값/],
      ['- 원 위의 한 점의 좌표값', '- 원 위의 한 점의 좌푯값', /좌푯값/],
      ['- 왼쪽 아래 꼭지점을 중심으로', '- 왼쪽 아래 꼭짓점을 중심으로', /꼭짓점/],
      ['## Slerp 연습: 초기값', '## Slerp 연습: 초깃값', /초깃값/],
      ['- 어떤 점을 회전 축으로 돌리면', '- 어떤 점을 회전축으로 돌리면', /회전축/],
      ['- 순서를 바꾸면 같아 짐', '- 순서를 바꾸면 같아짐', /같아짐/],
      ['- transformMatrix로 부터', '- transformMatrix로부터', /로부터/],
      ['- 생략..', '- 생략...', /\.\.\./],
      ['- $q^{-1}$ 는 역 사원수', '- $q^{-1}$ 는 역사원수', /역사원수/],
      ['- 세 개의 새로운 operation(연산자)을 정의', '- 세 개의 새로운 연산을 정의', /연산/],
      ['- 각도는 같고, 회전벡터가 반대', '- 각도는 같고, 회전축이 반대', /회전축/],
      ['참고: 2D rotation is commutative', '참고: 2D 회전은 교환 법칙이 성립함', /교환 법칙/],
      ['- Gives SLERP formula: $x$', '- SLERP 공식이 됨: $x$', /SLERP 공식/],
      ['  - no rotation', '  - 회전 없음', /회전 없음/],
      ['- 두 quaternion에 대한 내적', '- 두 사원수의 내적', /사원수/],
      ['Note:\nθ 슬라이더를 움직여 t 를 0 에서 1 로', 'Note:\nθ 슬라이더를 움직여 t를 0에서 1로', /붙여 씀/],
      ['- slerp은 복잡', '- slerp는 복잡', /lerp는/],
    ];
    for (const [wrong, right, message] of cases) {
      const found = lintProse(src(wrong));
      expect(found, wrong).toHaveLength(1);
      expect(found[0].message, wrong).toMatch(message);
      expect(lintProse(src(right)), right).toEqual([]);
    }
    // Math and code keep their own spacing: "$\theta$ 를" and "`q1` 을" are not flagged.
    expect(lintProse(src('- $\\theta$ 를 돌리고 `q1` 을 곱함'))).toEqual([]);
  });

  it('the proofreading pass after the second edit: 끼리, endings after symbols, 그다음, readout — each line one finding, its fix none', () => {
    const cases: [string, string, RegExp][] = [
      ['- rotation 끼리의 결합이 쉬워야 함', '- rotation끼리의 결합이 쉬워야 함', /rotation끼리/],
      ['질문: "아직 90° 일까요?"', '질문: "아직 90°일까요?"', /90°일까요/],
      ['`real` 이 float 일 때', '`real` 이 float일 때', /float일 때/],
      ['slerp 만이라면?', 'slerp만이라면?', /slerp만이라면/],
      ['한 변 3 짜리 박스', '한 변 3짜리 박스', /3짜리/],
      ['- 내적이 <0 이라면 −q', '- 내적이 < 0이라면 −q', /붙여 씀/],
      ['RᵀR = I 만으로는 반사 행렬도', 'RᵀR = I만으로는 반사 행렬도', /붙여 씀/],
      ['그 다음 줄로 이어지지도 않습니다', '그다음 줄로 이어지지도 않습니다', /그다음/],
      ['- 장면의 readout에서 같은 값을 확인', '- 장면의 수치 표시에서 같은 값을 확인', /수치 표시/],
      ['(TOL = 10⁻³ 이면 약 0.11°) 라 눈에는', '(TOL = 10⁻³ 이면 약 0.11°)라 눈에는', /붙여 씀/],
      ['- 부호를 정리하고, clamp 한 뒤', '- 부호를 정리하고, clamp한 뒤', /clamp한/],
      ['질문: "행렬을 lerp 하면?"', '질문: "행렬을 lerp하면?"', /lerp하면/],
    ];
    for (const [wrong, right, message] of cases) {
      const found = lintProse(src(wrong));
      expect(found, wrong).toHaveLength(1);
      expect(found[0].message, wrong).toMatch(message);
      expect(lintProse(src(right)), right).toEqual([]);
    }
  });

  it('keeps display math and fenced code out of the prose it checks', () => {
    const lines = proseLines('a\n$$\nx -> y\n$$\n```\nz\n```\n$$ inline -> $$ b');
    expect(lines.map((l) => l.n)).toEqual([1, 8]);
    expect(lines[1].text).not.toContain('->');
  });

  it('every blocklist entry is fixable: its replacement is not itself blocked', () => {
    for (const w of BLOCKLIST) {
      const hit = BLOCKLIST.filter((o) => (typeof o.wrong === 'string' ? w.right.includes(o.wrong) : o.wrong.test(w.right)));
      expect(
        hit.map((o) => String(o.wrong)),
        `replacement "${w.right}"`,
      ).toEqual([]);
    }
  });

  it('the deck passes (the build fails otherwise)', () => {
    expect(formatFindings(lintDeck(readSlideSources('slides')))).toBe('');
  });

  it('reads slide tags in code and reports one naming no slide, with its line', () => {
    const tag = (ids: string) => `@${'slide'} ${ids}`; // spelled so that this file holds no tag itself
    const code = src(
      `// Rotation (${tag('quat-two-vectors')}): …\n/** ${tag('unit-quaternion, quat-negation')} */\nit("x (${tag('nope')})")`,
      'src/x.ts',
    );
    expect(slideTags(code.text)).toEqual([
      { n: 1, id: 'quat-two-vectors' },
      { n: 2, id: 'unit-quaternion' },
      { n: 2, id: 'quat-negation' },
      { n: 3, id: 'nope' },
    ]);
    const ids = new Set(['quat-two-vectors', 'unit-quaternion', 'quat-negation']);
    expect(formatFindings(lintSlideTags([code], ids))).toBe(`src/x.ts:3: ${tag('nope')}: no slide has this id`);
  });

  it('every slide tag in src/ and tests/ names a slide of the deck', () => {
    const deck = new DeckSource('.');
    const ids = new Set(deck.slides().map((s) => s.id));
    const tests = fs
      .readdirSync('tests', { recursive: true, encoding: 'utf8' })
      .filter((f) => /\.(ts|mjs)$/.test(f))
      .map((f) => src(fs.readFileSync(path.join('tests', f), 'utf8'), `tests/${f}`));
    const files = [...deck.codeFiles(), ...tests];
    expect(files.flatMap((f) => slideTags(f.text)).length).toBeGreaterThan(0);
    expect(formatFindings(lintSlideTags(files, ids))).toBe('');
  });

  it('reads the blocklist file: a rule a line, comments skipped, "i" for any case; a malformed line stops the build', () => {
    const rules = parseBlocklist('# comment\n\n고려 하(?=[지다])\t고려하\nslerp과\tslerp와\ti\n');
    expect(rules.map((r) => r.right)).toEqual(['고려하', 'slerp와']);
    expect((rules[0].wrong as RegExp).test('고려 하지')).toBe(true);
    expect((rules[1].wrong as RegExp).test('SLERP과')).toBe(true);
    expect(() => parseBlocklist('고려 하 고려하')).toThrow(/not pattern<TAB>right/);
    expect(() => parseBlocklist('a\tb\tg')).toThrow(/rule 1/);
    expect(BLOCKLIST.length).toBeGreaterThan(60);
  });
});
