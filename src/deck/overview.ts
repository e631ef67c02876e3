// Overview (O or Esc): a grid of text-only slide thumbnails in a modal <dialog> (the page behind
// is inert, Tab stays in the grid). Arrows move, Enter or click jumps. Opening it puts the focus on
// the current slide's item; closing it (Esc, O, a slide chosen) gives the focus back to where it
// was — or to the deck, when that was nothing or is no longer shown (a field on the slide left).
import type { Deck } from './deck';
import type { Actions } from './actions';
import type { KeyboardController } from './keyboard';
import { slideThumbnail } from './thumbnail';
import { tr } from '../i18n/text';

export class OverviewController {
  private readonly layer: HTMLDialogElement;
  /** What had the focus before the overview opened. */
  private returnTo: Element | null = null;
  private readonly grid: HTMLElement;
  private built = false;
  private releaseKeys: (() => void) | null = null;
  private readonly offs: (() => void)[];
  private readonly onClick = (e: MouseEvent) => {
    const btn = (e.target as Element).closest<HTMLButtonElement>('button[data-index]');
    if (btn) this.pick(Number(btn.dataset.index));
  };
  /** The dialog's own Esc (should the key reach it): closed as the deck closes it. */
  private readonly onCancel = (e: Event) => {
    e.preventDefault();
    this.close();
  };

  constructor(
    private readonly deck: Deck,
    actions: Actions,
    private readonly keyboard: KeyboardController,
  ) {
    const grid =
      '<rect x="3" y="3" width="6" height="6"/><rect x="11" y="3" width="6" height="6"/><rect x="3" y="11" width="6" height="6"/><rect x="11" y="11" width="6" height="6"/>';
    this.offs = [
      actions.add({
        name: 'overview',
        keys: ['o', 'O'],
        keyLabel: 'O',
        label: tr('전체 보기', 'Overview'),
        help: tr('전체 보기 (슬라이드 목록)', 'Overview (all slides)'),
        icon: grid,
        run: () => this.toggle(),
      }),
      actions.add({
        name: 'escape',
        keys: ['Escape'],
        keyLabel: 'Esc',
        label: tr('전체 보기 / 열린 창 닫기', 'Overview / close what is open'),
        run: () => this.toggle(),
      }),
    ];
    this.layer = document.createElement('dialog');
    this.layer.className = 'overview';
    this.layer.hidden = true;
    this.layer.setAttribute('aria-label', tr('전체 보기: 슬라이드 목록', 'Overview: all slides'));
    this.grid = document.createElement('div');
    this.grid.className = 'overview-grid';
    this.layer.append(this.grid);
    this.layer.addEventListener('click', this.onClick);
    this.layer.addEventListener('cancel', this.onCancel);
    document.body.append(this.layer);
  }

  get open(): boolean {
    return !this.layer.hidden;
  }

  toggle(): void {
    if (this.open) this.close();
    else this.show();
  }

  show(): void {
    if (!this.built) this.build();
    this.returnTo = document.activeElement;
    this.layer.hidden = false;
    if (!this.layer.open) this.layer.showModal();
    this.grid.querySelectorAll('[aria-current]').forEach((el) => el.removeAttribute('aria-current'));
    const cur = this.button(this.deck.state.index);
    cur.setAttribute('aria-current', 'true');
    cur.focus();
    cur.scrollIntoView({ block: 'center' });
    this.releaseKeys = this.keyboard.intercept((e) => this.key(e));
  }

  close(): void {
    if (this.layer.open) this.layer.close();
    this.layer.hidden = true;
    this.releaseKeys?.();
    this.releaseKeys = null;
    const back = this.returnTo;
    this.returnTo = null;
    if (back instanceof HTMLElement && back !== document.body && back.isConnected && back.checkVisibility({ visibilityProperty: true }))
      back.focus({ preventScroll: true });
    else (document.getElementById('deck') as HTMLElement | null)?.focus({ preventScroll: true });
  }

  private build(): void {
    this.deck.sections.forEach((section, i) => {
      const btn = document.createElement('button');
      btn.type = 'button';
      btn.className = 'overview-item';
      btn.dataset.index = String(i);
      btn.setAttribute('aria-label', `${i + 1}. ${this.deck.title(i)}`);
      const num = Object.assign(document.createElement('span'), { className: 'overview-num', textContent: String(i + 1) });
      const frame = document.createElement('div');
      frame.className = 'overview-frame';
      frame.append(slideThumbnail(section));
      // A slide whose content is not in yet shows its title until the deck has it.
      if (!this.deck.hasContent(i)) void this.deck.ensureContent(i).then((ok) => ok && frame.replaceChildren(slideThumbnail(section)));
      btn.append(frame, num);
      this.grid.append(btn);
    });
    this.built = true;
  }

  private button(i: number): HTMLButtonElement {
    return this.grid.children[i] as HTMLButtonElement;
  }

  /** Goes to slide `i`, then closes (the focus goes back once the chosen slide is shown). */
  private pick(i: number): void {
    this.deck.goTo(i, 'user');
    this.close();
  }

  /** Grid navigation while open. */
  private key(e: KeyboardEvent): boolean {
    const focused = document.activeElement instanceof HTMLElement ? Number(document.activeElement.dataset.index) : NaN;
    const i = Number.isFinite(focused) ? focused : this.deck.state.index;
    const cols = Math.max(1, Math.round(this.grid.clientWidth / (this.button(0).offsetWidth || 1)));
    const move: Record<string, number> = { ArrowRight: 1, ArrowLeft: -1, ArrowDown: cols, ArrowUp: -cols, Home: -Infinity, End: Infinity };
    if (e.key in move) {
      const j = Math.min(this.deck.count - 1, Math.max(0, i + move[e.key]));
      this.button(j).focus();
      this.button(j).scrollIntoView({ block: 'nearest' });
      e.preventDefault();
      return true;
    }
    if (e.key === 'Enter' || e.key === ' ') {
      this.pick(i);
      e.preventDefault();
      return true;
    }
    if (e.key === 'Escape' || e.key === 'o' || e.key === 'O') {
      this.close();
      e.preventDefault();
      return true;
    }
    return e.key === 'Tab' ? false : true; // the grid is modal: other keys don't move the deck
  }

  destroy(): void {
    for (const off of this.offs) off();
    if (this.open) this.close();
    this.layer.removeEventListener('click', this.onClick);
    this.layer.removeEventListener('cancel', this.onCancel);
    this.layer.remove();
  }
}
