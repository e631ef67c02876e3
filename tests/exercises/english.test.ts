// The exercise cards under `?lang=en`: every problem, legend, step, checker and parser message
// is English (no Hangul left), and a few lines read exactly as written. lang() decides once per
// module instance, so the modules are loaded afresh here with a page whose address asks for English.
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import type { ExerciseId } from '../../src/exercises/catalog';

const HANGUL = /[\uac00-\ud7a3\u1100-\u11ff\u3130-\u318f]/;

type Mods = {
  catalog: typeof import('../../src/exercises/catalog');
  problems: typeof import('../../src/exercises/problems');
  classify: typeof import('../../src/exercises/classify');
  poll: typeof import('../../src/exercises/poll');
  expr: typeof import('../../src/exercises/expr');
  check: typeof import('../../src/exercises/check');
};
let m: Mods;

beforeAll(async () => {
  vi.stubGlobal('location', { search: '?lang=en', href: 'https://deck.test/?lang=en' });
  vi.stubGlobal('history', { state: null, replaceState: () => {} });
  vi.stubGlobal('localStorage', { getItem: () => null, setItem: () => {} });
  vi.stubGlobal('document', { documentElement: { lang: '', dataset: {} } });
  vi.resetModules();
  m = {
    catalog: await import('../../src/exercises/catalog'),
    problems: await import('../../src/exercises/problems'),
    classify: await import('../../src/exercises/classify'),
    poll: await import('../../src/exercises/poll'),
    expr: await import('../../src/exercises/expr'),
    check: await import('../../src/exercises/check'),
  };
});

afterAll(() => {
  vi.unstubAllGlobals();
  vi.resetModules();
});

const ids = (): ExerciseId[] => Object.keys(m.catalog.EXERCISES) as ExerciseId[];

describe('the exercise cards in English', () => {
  it('is the language the page asked for', async () => {
    const { lang } = await import('../../src/i18n/lang');
    expect(lang()).toBe('en');
  });

  it('words every problem, legend, step and slip message in English, on many variants', () => {
    for (const id of ids()) {
      expect(m.catalog.EXERCISES[id].en).not.toMatch(HANGUL);
      for (let seed = 0; seed < 40; seed++) {
        const p = m.problems.makeProblem(id, seed);
        const texts = [p.title, p.prompt, p.note ?? '', ...p.steps.map((s) => s.text)];
        for (const g of p.groups) {
          texts.push(g.legend, ...(g.mistakes ?? []).map((x) => x.message ?? ''), ...Object.values(g.messages ?? {}));
        }
        for (const t of texts) expect(t, `${id}#${seed}: ${t}`).not.toMatch(HANGUL);
      }
    }
  });

  it('keeps the formulas shared: the same TeX as in Korean', () => {
    const p = m.problems.makeProblem('quat-rotate-vector', 0);
    expect(p.prompt).toContain("$p' = q\\,p\\,q^{-1}$");
    expect(p.prompt).toMatch(/^The vector \$p = \(1, 1, 1\)\$ is rotated by \$60\^\\circ\$ about the rotation axis \$r = \(1, 0, -1\)\$\./);
    expect(m.problems.makeProblem('quat-compose', 0).title).toBe('Composing two rotations: world axes and local axes');
  });

  it('tells every kind of slip in English', () => {
    const { classify, KIND_LABELS } = m.classify;
    for (const label of Object.values(KIND_LABELS)) expect(label).not.toMatch(HANGUL);
    for (const id of ids()) {
      for (const seed of [0, 1, 2, 3]) {
        for (const g of m.problems.makeProblem(id, seed).groups) {
          const e = g.expected;
          const tries: number[][] = [[...e], e.map((x) => -x), e.map((x) => x + 0.01), e.map((x, i) => (i === 0 ? -x : x)), e.map(() => 7)];
          if (e.length === 4)
            tries.push(
              [e[0], -e[1], -e[2], -e[3]],
              [e[1], e[2], e[3], e[0]],
              [-e[0], e[1], e[2], e[3]],
              e.map((x) => 2 * x),
            );
          if (g.kind === 'angle') tries.push([(e[0] * Math.PI) / 180], [e[0] + 360]);
          for (const t of [...tries, ...(g.mistakes ?? []).map((x) => [...x.values])]) {
            const r = classify(
              g,
              t.map((x) => x.toFixed(4)),
            );
            expect(r.message, `${id}/${g.id} ${r.kind}`).not.toMatch(HANGUL);
            for (const f of r.fields) expect(f.message).not.toMatch(HANGUL);
          }
          // Partly typed, and parse errors.
          expect(classify(g, [e[0].toFixed(4)]).message).not.toMatch(HANGUL);
          expect(classify(g, ['cos(']).message).not.toMatch(HANGUL);
        }
      }
    }
  });

  it('says the usual lines as written', () => {
    const g = m.problems.makeProblem('quat-basics', 0).groups.find((x) => x.id === 'conjugate')!;
    const [w, x, y, z] = g.expected;
    expect(m.classify.classify(g, [w, x, y, z].map(String)).message).toBe('Correct');
    expect(m.classify.classify(g, [x, y, z, w].map(String)).message).toBe(
      'Written in (x, y, z, w) order: here the order is (w, x, y, z), so the scalar w goes in the first field',
    );
    expect(m.check.MSG_WRONG).toBe('Check your calculation again');
  });

  it('names the poll bins in English, short enough for a histogram bar', () => {
    for (const b of [...m.poll.POLL_BINS, m.poll.NEGATED_MISTAKE]) {
      expect(b.label).not.toMatch(HANGUL);
      expect([...b.label].length, b.label).toBeLessThanOrEqual(18);
    }
    expect(m.poll.POLL_BINS[0].label).toBe('Correct');
  });

  it('reports parse errors in English', () => {
    const bad = [
      '',
      '1,5',
      '1..2',
      '(1',
      '1)',
      '2 3',
      'sqrt(-1)',
      '1/0',
      'acos(2)',
      'tan(90)',
      'foo',
      'x',
      '1+',
      '°',
      '√',
      '()',
      'cos π/6',
      '1/2√3',
      '@',

      'cos',
      '1e99',
      '('.repeat(80) + '1',
      '9'.repeat(5000),
    ];
    for (const s of bad) {
      const r = m.expr.evaluate(s);
      expect(r.ok, s).toBe(false);
      if (!r.ok) expect(r.message, s).not.toMatch(HANGUL);
    }
  });
});
