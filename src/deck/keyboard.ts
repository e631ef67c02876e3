// Keyboard controller: dispatches the shortcut table, plus "number then Enter" to jump.
// Keys typed into inputs or a scene's controls are left alone.
import type { Deck } from './deck';
import { isTypingTarget, keyName, shortcutFor, type ActionName } from './shortcuts';

/** A handler that may take a key first (an open overlay); returns true when it did. */
export type KeyInterceptor = (e: KeyboardEvent) => boolean;

export class KeyboardController {
  private digits = '';
  private digitsTimer = 0;
  private readonly interceptors: KeyInterceptor[] = [];
  private readonly badge: HTMLElement;
  private readonly onKey = (e: KeyboardEvent) => this.handle(e);

  constructor(
    private readonly deck: Deck,
    private readonly run: (action: ActionName) => void,
  ) {
    this.badge = document.createElement('div');
    this.badge.className = 'jump-badge';
    this.badge.hidden = true;
    this.badge.setAttribute('aria-hidden', 'true');
    document.body.append(this.badge);
    window.addEventListener('keydown', this.onKey);
  }

  /** Lets `fn` see keys before the table; returns the function that removes it. */
  intercept(fn: KeyInterceptor): () => void {
    this.interceptors.unshift(fn);
    return () => {
      const i = this.interceptors.indexOf(fn);
      if (i >= 0) this.interceptors.splice(i, 1);
    };
  }

  private handle(e: KeyboardEvent): void {
    const combo = (e.ctrlKey || e.metaKey) && e.key !== 'Enter';
    if (e.defaultPrevented || e.altKey || (combo && !shortcutFor(keyName(e)))) return;
    if (isTypingTarget(e.target)) return;
    for (const fn of this.interceptors) if (fn(e)) return;
    // A focused button or link keeps Space and Enter for itself.
    const onControl = e.target instanceof Element && e.target.closest('button, a[href], summary, [role="button"], [role="slider"]');
    if (/^[0-9]$/.test(e.key)) {
      this.pushDigit(e.key);
      e.preventDefault();
      return;
    }
    if (e.key === 'Enter' && this.digits) {
      const n = Number(this.digits);
      this.clearDigits();
      this.deck.goTo(n - 1, 'key');
      e.preventDefault();
      return;
    }
    if (onControl && (e.key === ' ' || e.key === 'Enter')) return;
    const sc = shortcutFor(combo ? keyName(e) : e.key);
    if (!sc) return;
    e.preventDefault();
    this.clearDigits();
    this.run(sc.action);
  }

  private pushDigit(d: string): void {
    this.digits = (this.digits + d).slice(-4);
    this.badge.textContent = `${this.digits} ↵`;
    this.badge.hidden = false;
    window.clearTimeout(this.digitsTimer);
    this.digitsTimer = window.setTimeout(() => this.clearDigits(), 3000);
  }

  private clearDigits(): void {
    this.digits = '';
    this.badge.hidden = true;
    window.clearTimeout(this.digitsTimer);
  }

  destroy(): void {
    window.removeEventListener('keydown', this.onKey);
    window.clearTimeout(this.digitsTimer);
    this.badge.remove();
  }
}
