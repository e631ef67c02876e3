// Theme controller: `data-theme` on <html> is always 'light' or 'dark' (index.html sets it before
// the first paint). It follows prefers-color-scheme until the user toggles (T, or the toolbar);
// the choice is kept. Whoever draws with the theme's colours (the scene runtime) subscribes with
// `onChange`. The converter page uses it too, without an action table.
import type { Actions } from './actions';
import { tr } from '../i18n/text';

const KEY = 'orientation:theme';

export type Theme = 'light' | 'dark';

/** A subscription to theme changes: `subscribe(fn)` returns the function that unsubscribes. */
export type ThemeSubscribe = (listener: (theme: Theme) => void) => () => void;

function stored(): Theme | null {
  try {
    const v = localStorage.getItem(KEY);
    return v === 'light' || v === 'dark' ? v : null;
  } catch {
    return null;
  }
}

export class ThemeController {
  private readonly media = matchMedia('(prefers-color-scheme: dark)');
  private readonly listeners = new Set<(theme: Theme) => void>();
  private readonly offAction: () => void;
  private readonly onSystem = () => {
    if (!stored()) this.apply(this.media.matches ? 'dark' : 'light');
  };

  constructor(actions?: Actions) {
    this.apply(stored() ?? (this.media.matches ? 'dark' : 'light'));
    this.media.addEventListener('change', this.onSystem);
    this.offAction =
      actions?.add({
        name: 'theme',
        keys: ['t', 'T'],
        keyLabel: 'T',
        label: tr('테마 전환', 'Switch theme'),
        help: tr('밝은/어두운 테마 전환', 'Switch between light and dark theme'),
        icon: '<circle cx="10" cy="10" r="7"/><path d="M10 3a7 7 0 0 1 0 14z" fill="currentColor"/>',
        run: () => this.toggle(),
      }) ?? (() => {});
  }

  /** The theme in effect now. */
  get theme(): Theme {
    return document.documentElement.dataset.theme === 'dark' ? 'dark' : 'light';
  }

  /** Calls `listener` after each change of theme; returns the function that unsubscribes. */
  readonly onChange: ThemeSubscribe = (listener) => {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  };

  toggle(): void {
    const t: Theme = this.theme === 'dark' ? 'light' : 'dark';
    try {
      localStorage.setItem(KEY, t);
    } catch {
      /* storage unavailable: the choice lasts for this page */
    }
    this.apply(t);
  }

  private apply(t: Theme): void {
    if (document.documentElement.dataset.theme === t) return;
    document.documentElement.dataset.theme = t;
    for (const l of this.listeners) l(t);
  }

  destroy(): void {
    this.offAction();
    this.media.removeEventListener('change', this.onSystem);
    this.listeners.clear();
  }
}
