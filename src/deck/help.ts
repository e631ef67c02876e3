// Help overlay (? or H): the shortcut table, in a modal <dialog> (focus trap and Esc built in).
import { OTHER_INPUT, SHORTCUTS } from './shortcuts';

export class HelpController {
  private readonly dialog: HTMLDialogElement;
  private readonly onClose = () => this.dialog.close();

  constructor() {
    this.dialog = document.createElement('dialog');
    this.dialog.className = 'help-dialog';
    this.dialog.setAttribute('aria-labelledby', 'help-title');
    const rows = [...SHORTCUTS.map((s) => ({ label: s.label, help: s.help })), ...OTHER_INPUT];
    const table = document.createElement('table');
    for (const r of rows) {
      const tr = table.insertRow();
      const k = document.createElement('th');
      k.scope = 'row';
      k.append(...r.label.split(' ').map((p) => Object.assign(document.createElement('kbd'), { textContent: p })));
      const d = tr.insertCell();
      d.textContent = r.help;
      tr.prepend(k);
    }
    const title = Object.assign(document.createElement('h2'), { id: 'help-title', textContent: '단축키' });
    const close = Object.assign(document.createElement('button'), { type: 'button', className: 'btn', textContent: '닫기' });
    close.addEventListener('click', this.onClose);
    this.dialog.append(title, table, close);
    document.body.append(this.dialog);
  }

  get open(): boolean {
    return this.dialog.open;
  }

  toggle(): void {
    if (this.dialog.open) this.dialog.close();
    else this.dialog.showModal();
  }

  destroy(): void {
    this.dialog.querySelector('button')?.removeEventListener('click', this.onClose);
    this.dialog.remove();
  }
}
