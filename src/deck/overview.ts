// Overview (O or Esc): a grid of text-only slide thumbnails. Arrows move, Enter or click jumps.
import type { Deck } from './deck';
import type { Actions } from './actions';
import type { KeyboardController } from './keyboard';
import { slideThumbnail } from './thumbnail';

export class OverviewController {
  private readonly layer: HTMLElement;
  private readonly grid: HTMLElement;
  private built = false;
  private releaseKeys: (() => void) | null = null;
  private readonly offs: (() => void)[];
  private readonly onClick = (e: MouseEvent) => {
    const btn = (e.target as Element).closest<HTMLButtonElement>('button[data-index]');
    if (btn) this.pick(Number(btn.dataset.index));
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
        label: '전체 보기',
        help: '전체 보기 (슬라이드 목록)',
        icon: grid,
        run: () => this.toggle(),
      }),
      actions.add({ name: 'escape', keys: ['Escape'], keyLabel: 'Esc', label: '전체 보기 / 열린 창 닫기', run: () => this.toggle() }),
    ];
    this.layer = document.createElement('div');
    this.layer.className = 'overview';
    this.layer.hidden = true;
    this.layer.setAttribute('role', 'dialog');
    this.layer.setAttribute('aria-modal', 'true');
    this.layer.setAttribute('aria-label', '전체 보기: 슬라이드 목록');
    this.grid = document.createElement('div');
    this.grid.className = 'overview-grid';
    this.layer.append(this.grid);
    this.layer.addEventListener('click', this.onClick);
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
    this.layer.hidden = false;
    this.grid.querySelectorAll('[aria-current]').forEach((el) => el.removeAttribute('aria-current'));
    const cur = this.button(this.deck.state.index);
    cur.setAttribute('aria-current', 'true');
    cur.focus();
    cur.scrollIntoView({ block: 'center' });
    this.releaseKeys = this.keyboard.intercept((e) => this.key(e));
  }

  close(): void {
    this.layer.hidden = true;
    this.releaseKeys?.();
    this.releaseKeys = null;
    (document.getElementById('deck') as HTMLElement | null)?.focus({ preventScroll: true });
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

  private pick(i: number): void {
    this.close();
    this.deck.goTo(i, 'user');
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
    this.close();
    this.layer.removeEventListener('click', this.onClick);
    this.layer.remove();
  }
}
