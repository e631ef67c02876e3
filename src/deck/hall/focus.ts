// Focus controller (Z, or the focus button on a scene panel): the current slide's scene fills the
// whole 16:9 slide and Esc or Z brings it back. Only the layout changes (the shell's `focus` mode,
// ./focus.css): the scene stays the same mounted object, so its state is kept, and the runtime,
// which watches its viewport's size, draws it again at the new size. Which slide's scene is focused
// is on the shared stage (key `focus`: a slide id, '' for none), so every audience window on that
// slide focuses it and the presenter's preview shows it; the presenter asks an audience window to
// toggle (topic 'focus'), since only an audience window knows whether its slide's scene can fill it.
import './focus.css';
import type { Deck } from '../deck';
import type { Actions } from '../actions';
import type { KeyboardController } from '../keyboard';
import type { Role, SyncController } from '../sync';
import { setMode } from '../shell';
import { parseSlideId, STAGE } from '../../shared/stage';
import type * as Y from 'yjs';
import { tr } from '../../i18n/text';

/** The button's name stays; aria-pressed says whether it is on (the tooltip says what a press does). */
const LABEL = tr('장면 크게 보기 (Z)', 'Enlarge the scene (Z)');
const TITLE_OFF = tr('장면 원래 크기로 (Z 또는 Esc)', 'Scene back to its size (Z or Esc)');
// A 20×20 line icon like the toolbar's: four corners out, or in.
const ICON_ON = '<path d="M3 8V3h5M12 3h5v5M17 12v5h-5M8 17H3v-5"/>';
const ICON_OFF = '<path d="M8 3v5H3M17 8h-5V3M12 17v-5h5M3 12h5v5"/>';

export class FocusController {
  /** True while this window shows a focused scene (the presenter: on its preview). */
  private on = false;
  private readonly buttons = new Set<HTMLButtonElement>();
  /** The shared stage, once the session is loaded. */
  private stage: Y.Map<unknown> | null = null;
  private readonly onStage = (e: Y.YMapEvent<unknown>) => {
    if (!e.transaction.local && e.keysChanged.has(STAGE.focus)) this.follow();
  };
  /** While focused, Esc returns (taken before older modes', e.g. draw mode turned on earlier). */
  private releaseKeys: (() => void) | null = null;
  private readonly offs: (() => void)[];
  private readonly onClick = (e: MouseEvent) => {
    if ((e.target as Element).closest('.scene-focus')) this.toggle();
  };

  constructor(
    private readonly role: Role,
    private readonly deck: Deck,
    private readonly actions: Actions,
    private readonly keyboard: KeyboardController,
    private readonly sync: SyncController,
    /** Audience window: false while the slides are not 16:9 frames (the phone's reading layout). */
    private readonly framed: () => boolean = () => true,
  ) {
    this.offs = [
      actions.add({
        name: 'focus',
        keys: ['z', 'Z'],
        keyLabel: 'Z',
        label: tr('장면 크게 보기', 'Enlarge the scene'),
        help: tr(
          '장면 크게 보기: 장면이 슬라이드 전체를 채움 (Esc 또는 Z 로 돌아오기)',
          'Enlarge the scene: it fills the whole slide (Esc or Z to return)',
        ),
        pressed: () => this.on,
        run: () => this.toggle(),
      }),
      deck.onSlide(() => {
        if (role === 'audience') this.set(false);
      }),
      deck.onChange(() => {
        this.showOnPreview();
        this.addButtons();
      }),
      deck.onContent((i) => i === deck.state.index && this.addButtons()),
      sync.listen('focus', (body) => {
        if ((body as { op?: unknown } | null)?.op === 'toggle' && role === 'audience') this.toggle();
      }),
      sync.withSession(({ stage }) => {
        this.stage = stage;
        stage.observe(this.onStage);
        // A scene focused before the session was in stays focused, and is shared, unless the lecture already has one.
        if (this.on && !stage.get(STAGE.focus)) this.publish();
        else this.follow();
        return () => stage.unobserve(this.onStage);
      }),
    ];
    deck.root.addEventListener('click', this.onClick);
    this.addButtons();
  }

  /** Focuses the current slide's scene, or brings it back; nothing on a slide without one. */
  toggle(): void {
    if (this.role === 'presenter') return this.sync.send('focus', { op: 'toggle' });
    this.set(!this.on);
  }

  private set(on: boolean): void {
    if (on && (!this.deck.section.querySelector('.slide-scene') || !this.framed())) return;
    if (on === this.on) return;
    this.show(on);
    this.updateButtons();
    this.publish();
  }

  /** Shows the focus on or off in this window, and lets Esc bring it back while on. */
  private show(on: boolean): void {
    this.on = on;
    setMode('focus', on);
    this.actions.refresh('focus');
    if (!on === !this.releaseKeys) return;
    this.releaseKeys?.();
    this.releaseKeys = on
      ? this.keyboard.intercept((e) => {
          if (e.key !== 'Escape') return false;
          e.preventDefault();
          this.toggle();
          return true;
        })
      : null;
  }

  /** The id of the current slide. */
  private get slideId(): string {
    return this.deck.section.dataset.id ?? '';
  }

  private publish(): void {
    const focus = this.on ? this.slideId : '';
    if (this.stage && this.stage.get(STAGE.focus) !== focus) this.stage.set(STAGE.focus, focus);
  }

  /** Another window focused a scene (or let it go): shown here while this window is on that slide. */
  private follow(): void {
    const focused = !!this.stage && parseSlideId(this.stage.get(STAGE.focus)) === this.slideId && this.slideId !== '';
    if (this.role === 'presenter') return this.show(focused);
    if (focused !== this.on) this.set(focused);
  }

  /** Presenter: the preview shows the audience's focus while this window is on the focused slide. */
  private showOnPreview(): void {
    if (this.role === 'presenter') this.follow();
  }

  /** A focus button in each scene panel of the current slide (the audience window's). */
  private addButtons(): void {
    if (this.role !== 'audience') return;
    for (const panel of this.deck.section.querySelectorAll<HTMLElement>('.slide-scene')) {
      if (panel.querySelector(':scope > .scene-focus')) continue;
      const btn = document.createElement('button');
      btn.type = 'button';
      btn.className = 'scene-focus';
      panel.append(btn);
      this.buttons.add(btn);
    }
    this.updateButtons();
  }

  private updateButtons(): void {
    for (const btn of this.buttons) {
      const on = this.on && this.deck.section.contains(btn);
      const title = on ? TITLE_OFF : LABEL;
      if (btn.title === title) continue;
      btn.title = title;
      btn.setAttribute('aria-label', LABEL);
      btn.setAttribute('aria-pressed', String(on));
      btn.innerHTML = `<svg viewBox="0 0 20 20" width="20" height="20" fill="none" stroke="currentColor" stroke-width="1.8" stroke-linecap="round" stroke-linejoin="round" aria-hidden="true">${on ? ICON_OFF : ICON_ON}</svg>`;
    }
  }

  destroy(): void {
    for (const off of this.offs) off();
    this.releaseKeys?.();
    this.releaseKeys = null;
    this.deck.root.removeEventListener('click', this.onClick);
    setMode('focus', false);
    this.on = false;
    for (const btn of this.buttons) btn.remove();
    this.buttons.clear();
  }
}
