// Blackout controller (B): covers the screen in black, as a clicker's "blank" button does. Any
// other action, or a click on the cover, brings the slide back.
import type { Actions } from './actions';

export class BlackoutController {
  private readonly cover: HTMLElement;
  private readonly offs: (() => void)[];
  private readonly onClick = () => this.toggle(false);

  constructor(actions: Actions) {
    this.cover = document.createElement('div');
    this.cover.className = 'blackout';
    this.cover.hidden = true;
    this.cover.setAttribute('aria-label', '화면 가림 (B 키로 해제)');
    this.cover.addEventListener('click', this.onClick);
    document.body.append(this.cover);
    this.offs = [
      actions.add({
        name: 'blackout',
        keys: ['b', 'B', '.'],
        keyLabel: 'B',
        label: '화면 가리기',
        help: '화면 가리기 (검은 화면)',
        run: () => this.toggle(),
      }),
      actions.onRun((name) => name !== 'blackout' && this.toggle(false)),
    ];
  }

  get active(): boolean {
    return !this.cover.hidden;
  }

  toggle(on = !this.active): void {
    this.cover.hidden = !on;
  }

  destroy(): void {
    for (const off of this.offs) off();
    this.cover.removeEventListener('click', this.onClick);
    this.cover.remove();
  }
}
