// Blackout controller (B): covers the screen in black, as a clicker's "blank" button does.
export class BlackoutController {
  private readonly cover: HTMLElement;
  private readonly onClick = () => this.toggle(false);

  constructor() {
    this.cover = document.createElement('div');
    this.cover.className = 'blackout';
    this.cover.hidden = true;
    this.cover.setAttribute('aria-label', '화면 가림 (B 키로 해제)');
    this.cover.addEventListener('click', this.onClick);
    document.body.append(this.cover);
  }

  get active(): boolean {
    return !this.cover.hidden;
  }

  toggle(on = !this.active): void {
    this.cover.hidden = !on;
  }

  destroy(): void {
    this.cover.removeEventListener('click', this.onClick);
    this.cover.remove();
  }
}
