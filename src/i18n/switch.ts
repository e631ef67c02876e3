// The language switch (E, and its toolbar button): stores this window's choice and reloads the
// page in it, so every controller is built once, in one language. What the window showed comes
// back: the slide and the scene's state are in the address (written now, not when the history
// writer's rate limit allows), the step is handed over in sessionStorage (the address has none),
// the ink is in IndexedDB and the lecture in the shared session. Each window switches only itself.
import type { Actions } from '../deck/actions';
import type { Deck } from '../deck/deck';
import { formatHash, parseQuery } from '../url/hash';
import { lang, langKey, withoutLang, type Lang } from './lang';
import { tr } from './text';

/** The step the window showed, for the page that follows the reload (this tab only). */
const RESUME_KEY = 'orientation:lang-resume';

/** Globe: a language, whichever (no letters, so no font). */
const ICON =
  '<circle cx="10" cy="10" r="7.5"/><path d="M2.5 10h15M10 2.5c2.2 2.3 3.2 4.8 3.2 7.5s-1 5.2-3.2 7.5c-2.2-2.3-3.2-4.8-3.2-7.5s1-5.2 3.2-7.5z"/>';

export class LanguageSwitch {
  private readonly off: () => void;

  constructor(
    private readonly deck: Deck,
    actions: Actions,
    /** The current slide's scene query (`a=1&b=2`), or null where the window keeps no address (the presenter). */
    private readonly query: (() => string) | null,
  ) {
    this.resume();
    const other: Lang = lang() === 'en' ? 'ko' : 'en';
    this.off = actions.add({
      name: 'language',
      keys: ['e', 'E'],
      keyLabel: 'E',
      // The other language's own name: what a press turns the deck into.
      label: other === 'en' ? 'English' : '한국어',
      help: tr('영어로 보기 (이 기기에 저장하고 새로 고침)', 'View in Korean (kept on this device; the page reloads)'),
      icon: ICON,
      run: () => this.switchTo(other),
    });
  }

  /** Stores `next` for this window and reloads at the same slide, step and scene state. */
  switchTo(next: Lang): void {
    const search = new URLSearchParams(location.search);
    try {
      localStorage.setItem(langKey(search), next);
      sessionStorage.setItem(RESUME_KEY, JSON.stringify(this.deck.state));
    } catch {
      return; // storage refused: a reload would come back in the same language
    }
    const url = new URL(withoutLang(location.href));
    if (this.query) url.hash = formatHash(this.deck.state.index, parseQuery(this.query()));
    history.replaceState(history.state, '', url.href);
    location.reload();
  }

  /** After a switch: the step the window showed, on the same slide. */
  private resume(): void {
    let saved: unknown;
    try {
      saved = JSON.parse(sessionStorage.getItem(RESUME_KEY) ?? 'null');
      sessionStorage.removeItem(RESUME_KEY);
    } catch {
      return;
    }
    const s = saved as { index?: unknown; step?: unknown } | null;
    if (s && s.index === this.deck.state.index && typeof s.step === 'number' && s.step > 0)
      this.deck.show({ index: s.index, step: s.step }, 'user');
  }

  destroy(): void {
    this.off();
  }
}
