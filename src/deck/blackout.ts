// Blackout controller (B): covers the screen in black, as a clicker's "blank" button does. Any
// other action, or a click on the cover, brings the slide back. The black screen is on the shared
// stage (key `black`), so B in the presenter window, or in any audience window, blanks every
// audience window; only an audience window has the cover.
import type * as Y from 'yjs';
import type { Actions } from './actions';
import type { SyncController } from './sync';
import { STAGE } from '../shared/stage';
import { tr } from '../i18n/text';

export class BlackoutController {
  private readonly cover: HTMLElement | null;
  private readonly offs: (() => void)[];
  private readonly onClick = () => this.toggle(false);
  private readonly onStage = (e: Y.YMapEvent<unknown>) => {
    if (e.keysChanged.has(STAGE.black)) this.show();
  };

  /** The shared stage, once the session is loaded. */
  private stage: Y.Map<unknown> | null = null;

  constructor(
    private readonly actions: Actions,
    private readonly sync: SyncController,
    /** False in the presenter window: it blanks the others, not itself. */
    withCover: boolean,
  ) {
    this.cover = withCover ? document.createElement('div') : null;
    if (this.cover) {
      this.cover.className = 'blackout';
      this.cover.hidden = true;
      this.cover.setAttribute('aria-label', tr('화면 가림 (B 키로 해제)', 'Screen blacked out (press B to restore)'));
      this.cover.addEventListener('click', this.onClick);
      document.body.append(this.cover);
    }
    this.offs = [
      actions.add({
        name: 'blackout',
        keys: ['b', 'B', '.'],
        keyLabel: 'B',
        label: tr('화면 가리기', 'Black screen'),
        help: tr('화면 가리기 (검은 화면)', 'Black out the screen'),
        pressed: () => this.active,
        run: () => this.toggle(),
      }),
      actions.onRun((name) => name !== 'blackout' && this.toggle(false)),
      sync.withSession(({ stage }) => {
        this.stage = stage;
        stage.observe(this.onStage);
        this.show();
        return () => stage.unobserve(this.onStage);
      }),
    ];
  }

  get active(): boolean {
    return this.stage?.get(STAGE.black) === true;
  }

  /** Blanks (or brings back) every audience window; pressed before the session is there, it waits for it. */
  toggle(on = !this.active): void {
    if (on === this.active) return;
    if (this.stage) this.stage.set(STAGE.black, on);
    else void this.sync.ready.then((s) => s.stage.set(STAGE.black, on));
  }

  private show(): void {
    if (this.cover) this.cover.hidden = !this.active;
    this.actions.refresh('blackout');
  }

  destroy(): void {
    for (const off of this.offs) off();
    this.cover?.removeEventListener('click', this.onClick);
    this.cover?.remove();
  }
}
