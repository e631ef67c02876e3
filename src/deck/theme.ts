// Theme controller: `data-theme` on <html> is always 'light' or 'dark' (index.html sets it before
// the first paint). It follows prefers-color-scheme until the user toggles; the choice is kept.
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
  private readonly onSystem = () => {
    if (!stored()) this.apply(this.media.matches ? 'dark' : 'light');
  };

  constructor() {
    this.apply(stored() ?? (this.media.matches ? 'dark' : 'light'));
    this.media.addEventListener('change', this.onSystem);
  }

  /** The theme in effect now. */
  get theme(): Theme {
    return document.documentElement.dataset.theme === 'dark' ? 'dark' : 'light';
  }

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
    document.dispatchEvent(new CustomEvent('themechange', { detail: t }));
  }

  destroy(): void {
    this.media.removeEventListener('change', this.onSystem);
  }
}
