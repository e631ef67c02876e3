// Deck-level notices: a short message near the bottom edge, announced politely (role="status")
// and never taking focus, with at most one action button ("새로 고침") and a close button.
// Any module can raise one without importing the deck's controllers: `raiseNotice` dispatches a
// `deck-notice` event on document, which the NoticeController (created by main.ts) shows. A
// notice id is shown once at a time; raising it again while it is open changes nothing.
import './status.css';
import { tr } from '../i18n/text';

export interface Notice {
  /** Identifies the notice: the same id is never shown twice at once. */
  readonly id: string;
  readonly text: string;
  readonly action?: { readonly label: string; readonly run: () => void };
}

export const NOTICE_EVENT = 'deck-notice';

/** Asks the deck to show `notice` (nothing happens where there is no document, as in unit tests). */
export function raiseNotice(notice: Notice): void {
  if (typeof document === 'undefined') return;
  document.dispatchEvent(new CustomEvent<Notice>(NOTICE_EVENT, { detail: notice }));
}

export class NoticeController {
  private readonly root: HTMLElement;
  private readonly shown = new Map<string, HTMLElement>();
  private readonly onNotice = (e: Event) => {
    const n = (e as CustomEvent<Notice>).detail;
    if (n && typeof n.id === 'string' && typeof n.text === 'string') this.show(n);
  };

  constructor() {
    this.root = document.createElement('div');
    this.root.className = 'deck-notices';
    this.root.setAttribute('role', 'status');
    document.body.append(this.root);
    document.addEventListener(NOTICE_EVENT, this.onNotice);
  }

  show(n: Notice): void {
    if (this.shown.has(n.id)) return;
    const el = document.createElement('div');
    el.className = 'deck-notice';
    el.dataset.notice = n.id;
    el.append(Object.assign(document.createElement('span'), { className: 'deck-notice-text', textContent: n.text }));
    if (n.action) {
      const run = n.action.run;
      el.append(button(n.action.label, 'btn deck-notice-action', () => run()));
    }
    el.append(button(tr('닫기', 'Close'), 'btn deck-notice-close', () => this.dismiss(n.id)));
    this.shown.set(n.id, el);
    this.root.append(el);
  }

  dismiss(id: string): void {
    this.shown.get(id)?.remove();
    this.shown.delete(id);
  }

  destroy(): void {
    document.removeEventListener(NOTICE_EVENT, this.onNotice);
    this.root.remove();
    this.shown.clear();
  }
}

function button(label: string, className: string, onClick: () => void): HTMLButtonElement {
  const b = Object.assign(document.createElement('button'), { type: 'button', className, textContent: label });
  b.addEventListener('click', onClick);
  return b;
}
