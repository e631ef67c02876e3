// The window's language rule (src/i18n/lang.ts) and index.html's inline guard, which must agree.
import fs from 'node:fs';
import vm from 'node:vm';
import { describe, expect, it } from 'vitest';
import { decideLang, LANG_KEY, langKey, PRESENTER_LANG_KEY, withoutLang } from '../../src/i18n/lang';

const q = (s: string) => new URLSearchParams(s);

describe('the language of a window', () => {
  it('is the query first, then the stored choice, then Korean', () => {
    expect(decideLang(q('?lang=en'), 'ko')).toBe('en');
    expect(decideLang(q('?lang=ko'), 'en')).toBe('ko');
    expect(decideLang(q(''), 'en')).toBe('en');
    expect(decideLang(q(''), null)).toBe('ko');
  });

  it('ignores a query or a stored value that is no language', () => {
    expect(decideLang(q('?lang=fr'), 'en')).toBe('en');
    expect(decideLang(q('?lang='), null)).toBe('ko');
    expect(decideLang(q(''), 'EN')).toBe('ko');
  });

  it('is stored under the presenter window’s own key there', () => {
    expect(langKey(q('?presenter'))).toBe(PRESENTER_LANG_KEY);
    expect(langKey(q('?presenter&relay=ws%3A%2F%2Fh'))).toBe(PRESENTER_LANG_KEY);
    expect(langKey(q('?relay=x'))).toBe(LANG_KEY);
    expect(PRESENTER_LANG_KEY).not.toBe(LANG_KEY);
  });
});

describe('a link the deck makes', () => {
  it('carries no lang, and keeps everything else as it was', () => {
    expect(withoutLang('https://h/c/?lang=en#/12?t=0.5')).toBe('https://h/c/#/12?t=0.5');
    expect(withoutLang('https://h/c/?presenter&lang=en#/3')).toBe('https://h/c/?presenter#/3');
    expect(withoutLang('https://h/c/?room=ab&lang=ko&relay=wss%3A%2F%2Fr')).toBe('https://h/c/?room=ab&relay=wss%3A%2F%2Fr');
    expect(withoutLang('https://h/c/?room=ab#/2')).toBe('https://h/c/?room=ab#/2');
  });
});

describe('index.html’s guard', () => {
  const html = fs.readFileSync(new URL('../../index.html', import.meta.url), 'utf8');
  const guard = [...html.matchAll(/<script>([\s\S]*?)<\/script>/g)].map((m) => m[1]).find((s) => s.includes('orientation:lang'));

  /** What the guard sets `data-lang` to for a window at `search` with `stored` in storage. */
  const run = (search: string, stored: Record<string, string>): string | undefined => {
    const dataset: Record<string, string> = {};
    vm.runInNewContext(guard!, {
      location: { search },
      URLSearchParams,
      localStorage: { getItem: (k: string) => stored[k] ?? null },
      document: { documentElement: { dataset } },
    });
    return dataset.lang;
  };

  it('decides as lang.ts does', () => {
    expect(guard).toBeDefined();
    const cases: [string, Record<string, string>][] = [
      ['?lang=en', {}],
      ['?lang=ko', { [LANG_KEY]: 'en' }],
      ['', { [LANG_KEY]: 'en' }],
      ['', {}],
      ['?lang=xx', { [LANG_KEY]: 'en' }],
      ['?presenter', { [LANG_KEY]: 'en' }],
      ['?presenter', { [PRESENTER_LANG_KEY]: 'en', [LANG_KEY]: 'ko' }],
    ];
    for (const [search, stored] of cases) {
      const key = langKey(q(search));
      expect(run(search, stored), `${search} ${JSON.stringify(stored)}`).toBe(decideLang(q(search), stored[key] ?? null));
    }
    expect(run('?presenter', { [LANG_KEY]: 'en' })).toBe('ko');
  });
});
