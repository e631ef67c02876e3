// The language of this window (issue 28), decided once at boot and never changed while the page
// runs: switching stores the choice and reloads, so every controller is built in one language.
// The rule — `?lang=en|ko` (then stored and taken out of the address), else this device's stored
// choice (the presenter window keeps its own), else Korean — is also index.html's inline guard
// script, which must stay in step with `decideLang` (tests/i18n/lang.test.ts runs both).

export type Lang = 'ko' | 'en';

/** The stored choice of an audience window, and of a presenter window (its own, so it keeps it). */
export const LANG_KEY = 'orientation:lang';
export const PRESENTER_LANG_KEY = 'orientation:lang:presenter';

const isLang = (v: string | null | undefined): v is Lang => v === 'ko' || v === 'en';

/** The storage key of the window whose query is `search`. */
export function langKey(search: URLSearchParams): string {
  return search.has('presenter') ? PRESENTER_LANG_KEY : LANG_KEY;
}

/** The language of a window: its `lang` query, else `stored` (this window's key), else Korean. */
export function decideLang(search: URLSearchParams, stored: string | null): Lang {
  const asked = search.get('lang');
  if (isLang(asked)) return asked;
  return isLang(stored) ? stored : 'ko';
}

/** `href` without its `lang` query (links, QR codes and reloads carry none: each device keeps its own). */
export function withoutLang(href: string): string {
  const u = new URL(href);
  if (!u.searchParams.has('lang')) return href;
  u.searchParams.delete('lang');
  // `?presenter` is a bare flag: keep it bare.
  u.search = u.searchParams.toString().replace(/=(?=&|$)/g, '');
  return u.href;
}

function readStored(key: string): string | null {
  try {
    return localStorage.getItem(key);
  } catch {
    return null; // storage refused (private mode): the choice lasts this page only
  }
}

function store(key: string, value: Lang): void {
  try {
    localStorage.setItem(key, value);
  } catch {
    // as above
  }
}

let current: Lang | null = null;

/**
 * This window's language, decided on the first call: a `?lang` is stored and taken out of the
 * address (history.replaceState), and `<html lang>` is set.
 */
export function lang(): Lang {
  if (current) return current;
  if (typeof location === 'undefined') return 'ko'; // no page (a unit test in Node): the source language
  const search = new URLSearchParams(location.search);
  const key = langKey(search);
  current = decideLang(search, readStored(key));
  if (search.has('lang')) {
    if (isLang(search.get('lang'))) store(key, current);
    history.replaceState(history.state, '', withoutLang(location.href));
  }
  document.documentElement.lang = current;
  document.documentElement.dataset.lang = current;
  return current;
}

/** Tests only: sets the language `lang()` answers (null: decided again on the next call), so unit tests can read the English text. */
export function setLangForTests(l: Lang | null): void {
  current = l;
}
