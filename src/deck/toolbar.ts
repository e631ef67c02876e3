// Toolbar: a button for every action of the table that has an icon, in the table's order, for
// mouse, touch and screen-reader users. A toggle's button shows its state (aria-pressed). Its
// width is the page's `--toolbar-width`, so the footer's counter sits beside it, never under it;
// the room it takes at the window's bottom is `--toolbar-height` (the presenter's notes end above it).
import { titleOf, type Action, type Actions } from './actions';
import { tr } from '../i18n/text';

/** A 20×20 line icon (no icon font, no emoji: it must render with the bundled fonts alone). */
const svg = (paths: string): string =>
  `<svg viewBox="0 0 20 20" width="18" height="18" fill="none" stroke="currentColor" stroke-width="1.8" stroke-linecap="round" stroke-linejoin="round" aria-hidden="true">${paths}</svg>`;

export class Toolbar {
  private readonly nav: HTMLElement;
  private readonly buttons = new Map<string, HTMLButtonElement>();
  private readonly offChange: () => void;
  private readonly sizes = new ResizeObserver(() => {
    const r = this.nav.getBoundingClientRect();
    document.documentElement.style.setProperty('--toolbar-width', `${Math.ceil(r.width)}px`);
    document.documentElement.style.setProperty('--toolbar-height', `${Math.ceil(window.innerHeight - r.top)}px`);
  });
  private readonly onClick = (e: MouseEvent) => {
    const btn = (e.target as Element).closest<HTMLButtonElement>('button[data-action]');
    if (btn?.dataset.action) this.actions.run(btn.dataset.action, 'button');
  };

  constructor(
    private readonly actions: Actions,
    /** Actions of the table left off this window's toolbar (the presenter window has no fullscreen button). */
    private readonly omit: readonly string[] = [],
  ) {
    this.nav = document.createElement('nav');
    this.nav.className = 'toolbar';
    this.nav.setAttribute('aria-label', tr('슬라이드 조작', 'Slide controls'));
    this.nav.addEventListener('click', this.onClick);
    this.offChange = actions.onChange((name) => {
      const btn = this.buttons.get(name);
      const a = actions.get(name);
      if (btn && a) this.showPressed(btn, a);
      else this.build();
    });
    this.build();
    document.body.append(this.nav);
    this.sizes.observe(this.nav);
  }

  /** One button per action with an icon, in table order (built again when actions come or go). */
  private build(): void {
    const shown = this.actions.list().filter((a) => a.icon && !this.omit.includes(a.name));
    if (shown.length === this.buttons.size && shown.every((a) => this.buttons.has(a.name))) return;
    this.buttons.clear();
    this.nav.replaceChildren(
      ...shown.map((a) => {
        const btn = document.createElement('button');
        btn.type = 'button';
        btn.dataset.action = a.name;
        btn.title = titleOf(a);
        btn.setAttribute('aria-label', titleOf(a));
        btn.innerHTML = svg(a.icon ?? '');
        this.showPressed(btn, a);
        this.buttons.set(a.name, btn);
        return btn;
      }),
    );
  }

  private showPressed(btn: HTMLButtonElement, a: Action): void {
    if (a.pressed) btn.setAttribute('aria-pressed', String(a.pressed()));
  }

  destroy(): void {
    this.sizes.disconnect();
    document.documentElement.style.removeProperty('--toolbar-width');
    document.documentElement.style.removeProperty('--toolbar-height');
    this.offChange();
    this.nav.removeEventListener('click', this.onClick);
    this.nav.remove();
  }
}
