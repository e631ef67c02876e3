// Theme controller: follows prefers-color-scheme until the user toggles; the choice is kept.
const KEY = 'orientation:theme';

export type Theme = 'light' | 'dark';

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

  constructor() {
    const t = stored();
    if (t) document.documentElement.dataset.theme = t;
  }

  /** The theme in effect now. */
  get theme(): Theme {
    const t = document.documentElement.dataset.theme;
    if (t === 'light' || t === 'dark') return t;
    return this.media.matches ? 'dark' : 'light';
  }

  toggle(): void {
    const t: Theme = this.theme === 'dark' ? 'light' : 'dark';
    document.documentElement.dataset.theme = t;
    try {
      localStorage.setItem(KEY, t);
    } catch {
      /* storage unavailable: the choice lasts for this page */
    }
    document.dispatchEvent(new CustomEvent('themechange', { detail: t }));
  }

  destroy(): void {
    delete document.documentElement.dataset.theme;
  }
}
