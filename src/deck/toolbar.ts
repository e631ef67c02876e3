// Toolbar: the deck's actions as buttons, for mouse, touch and screen-reader users.
import type { ActionName } from './shortcuts';

const BUTTONS: readonly { action: ActionName; icon: string; label: string }[] = [
  { action: 'prev', icon: '◀', label: '이전 (←)' },
  { action: 'next', icon: '▶', label: '다음 (→)' },
  { action: 'overview', icon: '▦', label: '전체 보기 (O)' },
  { action: 'presenter', icon: '🗒', label: '발표자 창 (S)' },
  { action: 'theme', icon: '◐', label: '테마 전환 (T)' },
  { action: 'fullscreen', icon: '⛶', label: '전체 화면 (F)' },
  { action: 'help', icon: '?', label: '단축키 도움말 (?)' },
];

export class Toolbar {
  private readonly nav: HTMLElement;
  private readonly onClick = (e: MouseEvent) => {
    const btn = (e.target as Element).closest<HTMLButtonElement>('button[data-action]');
    if (btn) this.run(btn.dataset.action as ActionName);
  };

  constructor(private readonly run: (action: ActionName) => void, omit: readonly ActionName[] = []) {
    this.nav = document.createElement('nav');
    this.nav.className = 'toolbar';
    this.nav.setAttribute('aria-label', '슬라이드 조작');
    for (const b of BUTTONS) {
      if (omit.includes(b.action)) continue;
      const btn = document.createElement('button');
      btn.type = 'button';
      btn.dataset.action = b.action;
      btn.title = b.label;
      btn.setAttribute('aria-label', b.label);
      btn.textContent = b.icon;
      this.nav.append(btn);
    }
    this.nav.addEventListener('click', this.onClick);
    document.body.append(this.nav);
  }

  destroy(): void {
    this.nav.removeEventListener('click', this.onClick);
    this.nav.remove();
  }
}
