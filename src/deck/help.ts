// Help overlay (? or H): the action table's keys and what they do, then the inputs that are not
// one key, in a modal <dialog> (focus trap and Esc built in). The list is read from the table
// each time it opens, so every registered action is in it. Its switch turns the one-character
// keys off for this device (the toolbar, the arrows and Esc still work).
import type { Actions } from './actions';
import type { KeyboardController } from './keyboard';
import { tr } from '../i18n/text';

export class HelpController {
  private readonly dialog: HTMLDialogElement;
  private readonly table: HTMLTableElement;
  private readonly characterKeys: HTMLInputElement;
  private readonly offs: (() => void)[];
  private releaseKeys: (() => void) | null = null;
  private readonly onClose = () => this.dialog.close();
  private readonly onCharacterKeys = () => {
    this.keyboard.characterKeys = this.characterKeys.checked;
  };
  private readonly onClosed = () => {
    this.releaseKeys?.();
    this.releaseKeys = null;
  };

  constructor(
    private readonly actions: Actions,
    private readonly keyboard: KeyboardController,
  ) {
    this.dialog = document.createElement('dialog');
    this.dialog.className = 'help-dialog';
    this.dialog.setAttribute('aria-labelledby', 'help-title');
    this.table = document.createElement('table');
    // The title takes the focus when it opens (not the 닫기 button at the end: the list would open scrolled to its bottom).
    const title = Object.assign(document.createElement('h2'), {
      id: 'help-title',
      textContent: tr('단축키', 'Keyboard shortcuts'),
      tabIndex: -1,
      autofocus: true,
    });
    const close = Object.assign(document.createElement('button'), { type: 'button', className: 'btn', textContent: tr('닫기', 'Close') });
    close.addEventListener('click', this.onClose);
    this.characterKeys = Object.assign(document.createElement('input'), { type: 'checkbox', id: 'help-character-keys' });
    this.characterKeys.addEventListener('change', this.onCharacterKeys);
    const toggle = document.createElement('label');
    toggle.className = 'help-toggle';
    toggle.append(
      this.characterKeys,
      tr(
        ' 한 글자 단축키 사용 (끄면 화살표·PageUp·PageDown·Space·Home·End·Esc와 도구 막대만)',
        ' Single-character shortcuts (when off: only the arrows, PageUp, PageDown, Space, Home, End, Esc and the toolbar)',
      ),
    );
    this.dialog.addEventListener('close', this.onClosed);
    this.dialog.append(title, toggle, this.table, close);
    document.body.append(this.dialog);
    this.offs = [
      actions.add({
        name: 'help',
        keys: ['?', 'h', 'H'],
        keyLabel: '? H',
        label: tr('단축키 도움말', 'Keyboard shortcuts'),
        icon: '<circle cx="10" cy="10" r="7.5"/><path d="M7.8 7.6a2.3 2.3 0 1 1 3.3 2.1c-.7.4-1.1.9-1.1 1.7v.4"/><circle cx="10" cy="14.6" r=".6" fill="currentColor"/>',
        run: () => this.toggle(),
      }),
    ];
  }

  toggle(): void {
    if (this.dialog.open) return this.dialog.close();
    this.fill();
    this.characterKeys.checked = this.keyboard.characterKeys;
    this.dialog.showModal();
    // While open, Esc is the dialog's (it closes itself); the deck's other keys still work behind it.
    this.releaseKeys = this.keyboard.intercept((e) => e.key === 'Escape');
  }

  /** One row per action with keys, then the other inputs, each key drawn as a <kbd>. */
  private fill(): void {
    const rows = [
      ...this.actions.list().flatMap((a) => (a.keyLabel ? [{ keyLabel: a.keyLabel, help: a.help ?? a.label }] : [])),
      ...this.actions.otherInput(),
    ];
    this.table.replaceChildren();
    for (const r of rows) {
      const row = this.table.insertRow();
      const k = document.createElement('th');
      k.scope = 'row';
      k.append(...r.keyLabel.split(' ').map((p) => Object.assign(document.createElement('kbd'), { textContent: p })));
      row.append(k);
      row.insertCell().textContent = r.help;
    }
  }

  destroy(): void {
    for (const off of this.offs) off();
    this.releaseKeys?.();
    this.dialog.querySelector('button')?.removeEventListener('click', this.onClose);
    this.characterKeys.removeEventListener('change', this.onCharacterKeys);
    this.dialog.removeEventListener('close', this.onClosed);
    this.dialog.remove();
  }
}
