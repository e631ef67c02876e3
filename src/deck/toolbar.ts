// Toolbar: the deck's actions as buttons, for mouse, touch and screen-reader users.
import type { ActionName } from './shortcuts';

// 20×20 line icons (no icon font, no emoji: they must render with the bundled fonts alone).
const ICONS: Record<string, string> = {
  prev: '<path d="M13 4 7 10l6 6"/>',
  next: '<path d="m7 4 6 6-6 6"/>',
  overview:
    '<rect x="3" y="3" width="6" height="6"/><rect x="11" y="3" width="6" height="6"/><rect x="3" y="11" width="6" height="6"/><rect x="11" y="11" width="6" height="6"/>',
  presenter: '<rect x="2" y="3" width="16" height="10" rx="1"/><path d="M10 13v4M6 17h8"/>',
  theme: '<circle cx="10" cy="10" r="7"/><path d="M10 3a7 7 0 0 1 0 14z" fill="currentColor"/>',
  fullscreen: '<path d="M3 8V3h5M12 3h5v5M17 12v5h-5M8 17H3v-5"/>',
  draw: '<path d="M4 16l1-4 8.5-8.5a2.1 2.1 0 0 1 3 3L8 15z"/><path d="M12 5l3 3"/>',
  laser: '<circle cx="7" cy="13" r="3" fill="currentColor"/><path d="M11 9l5-5M12 13h5M7 8V3"/>',
  qr: '<rect x="3" y="3" width="5" height="5"/><rect x="12" y="3" width="5" height="5"/><rect x="3" y="12" width="5" height="5"/><path d="M12 12h2v2h-2zM15 15h2v2h-2zM12 16v1M16 12h1"/>',
  help: '<circle cx="10" cy="10" r="7.5"/><path d="M7.8 7.6a2.3 2.3 0 1 1 3.3 2.1c-.7.4-1.1.9-1.1 1.7v.4"/><circle cx="10" cy="14.6" r=".6" fill="currentColor"/>',
};

const BUTTONS: readonly { action: ActionName; label: string; toggle?: true }[] = [
  { action: 'prev', label: '이전 (←)' },
  { action: 'next', label: '다음 (→)' },
  { action: 'overview', label: '전체 보기 (O)' },
  { action: 'presenter', label: '발표자 창 (S)' },
  { action: 'theme', label: '테마 전환 (T)' },
  { action: 'fullscreen', label: '전체 화면 (F)' },
  { action: 'draw', label: '그리기 모드 (D)', toggle: true },
  { action: 'laser', label: '레이저 포인터 (L)', toggle: true },
  { action: 'qr', label: 'QR 코드 (Q)', toggle: true },
  { action: 'help', label: '단축키 도움말 (?)' },
];

export class Toolbar {
  private readonly nav: HTMLElement;
  private readonly onClick = (e: MouseEvent) => {
    const btn = (e.target as Element).closest<HTMLButtonElement>('button[data-action]');
    if (btn) this.run(btn.dataset.action as ActionName);
  };

  constructor(
    private readonly run: (action: ActionName) => void,
    omit: readonly ActionName[] = [],
  ) {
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
      if (b.toggle) btn.setAttribute('aria-pressed', 'false');
      btn.innerHTML = `<svg viewBox="0 0 20 20" width="18" height="18" fill="none" stroke="currentColor" stroke-width="1.8" stroke-linecap="round" stroke-linejoin="round" aria-hidden="true">${ICONS[b.action]}</svg>`;
      this.nav.append(btn);
    }
    this.nav.addEventListener('click', this.onClick);
    document.body.append(this.nav);
  }

  /** Shows a toggle's state (draw mode, laser, QR) on its button. */
  setPressed(action: ActionName, on: boolean): void {
    this.nav.querySelector(`button[data-action="${action}"]`)?.setAttribute('aria-pressed', String(on));
  }

  destroy(): void {
    this.nav.removeEventListener('click', this.onClick);
    this.nav.remove();
  }
}
