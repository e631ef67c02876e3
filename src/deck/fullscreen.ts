// Fullscreen controller (F, or the toolbar): the whole page fullscreen, and back.
import type { Actions } from './actions';
import { tr } from '../i18n/text';

export class FullscreenController {
  private readonly offAction: () => void;
  private readonly onChange = () => this.actions.refresh('fullscreen');

  constructor(private readonly actions: Actions) {
    this.offAction = actions.add({
      name: 'fullscreen',
      keys: ['f', 'F'],
      keyLabel: 'F',
      label: tr('전체 화면', 'Fullscreen'),
      icon: '<path d="M3 8V3h5M12 3h5v5M17 12v5h-5M8 17H3v-5"/>',
      pressed: () => !!document.fullscreenElement,
      run: () => this.toggle(),
    });
    document.addEventListener('fullscreenchange', this.onChange);
  }

  toggle(): void {
    if (document.fullscreenElement) void document.exitFullscreen();
    else void document.documentElement.requestFullscreen?.().catch(() => undefined);
  }

  destroy(): void {
    this.offAction();
    document.removeEventListener('fullscreenchange', this.onChange);
  }
}
