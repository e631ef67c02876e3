// Focus controller (Z, or the focus button on a scene panel): the current slide's scene fills the
// whole 16:9 slide and Esc or Z brings it back. Only the layout changes (section[data-focus],
// styles/focus.css): the scene stays the same mounted object, so its state is kept, and the
// runtime, which watches its viewport's size, draws it again at the new size. The presenter window
// asks the audience window to toggle (topic 'focus') and shows the focused layout on its preview.
import '../styles/focus.css';
import type { Deck } from './deck';
import type { KeyboardController } from './keyboard';
import type { Role, SyncController } from './sync';

/** The button's name stays; aria-pressed says whether it is on (the tooltip says what a press does). */
const LABEL = '장면 크게 보기 (Z)';
const TITLE_OFF = '장면 원래 크기로 (Z 또는 Esc)';
// A 20×20 line icon like the toolbar's: four corners out, or in.
const ICON_ON = '<path d="M3 8V3h5M12 3h5v5M17 12v5h-5M8 17H3v-5"/>';
const ICON_OFF = '<path d="M8 3v5H3M17 8h-5V3M12 17v-5h5M3 12h5v5"/>';

export class FocusController {
  /** Audience: the focused section; presenter: the preview frame showing the focus. */
  private focused: HTMLElement | null = null;
  private readonly buttons = new Set<HTMLButtonElement>();
  /** Presenter: the audience's last word, which slide (1-based) is focused, 0 for none; shown when this window is there too. */
  private remoteSlide = 0;
  private readonly offChange: () => void;
  private readonly offContent: () => void;
  /** While focused, Esc returns (taken before older modes', e.g. draw mode turned on earlier). */
  private releaseKeys: (() => void) | null = null;
  private readonly offSync: () => void;
  private readonly onClick = (e: MouseEvent) => {
    if ((e.target as Element).closest('.scene-focus')) this.toggle();
  };

  constructor(
    private readonly role: Role,
    private readonly deck: Deck,
    private readonly keyboard: KeyboardController,
    private readonly sync: SyncController,
    /** Presenter window: the current-slide preview, which shows the audience's focus. */
    private readonly preview: HTMLElement | null,
    /** Audience window: false while the slides are not 16:9 frames (the phone's reading layout). */
    private readonly framed: () => boolean = () => true,
  ) {
    this.offChange = deck.onChange((c) => {
      if (c.previous?.index !== c.state.index && role === 'audience') this.set(false);
      this.showOnPreview();
      this.addButtons();
    });
    this.offContent = deck.onContent((i) => i === deck.state.index && this.addButtons());
    this.offSync = sync.listen('focus', (body) => {
      const m = (body ?? {}) as { op?: unknown; on?: unknown; slide?: unknown };
      if (m.op === 'toggle' && role === 'audience') this.toggle();
      else if (m.op === 'state' && typeof m.on === 'boolean' && Number.isInteger(m.slide) && role === 'presenter') {
        this.remoteSlide = m.on ? (m.slide as number) : 0;
        this.showOnPreview();
      }
    });
    deck.root.addEventListener('click', this.onClick);
    this.addButtons();
  }

  /** True while the current slide's scene fills the slide. */
  get on(): boolean {
    return this.focused !== null;
  }

  /** Focuses the current slide's scene, or brings it back; nothing on a slide without one. */
  toggle(): void {
    if (this.role === 'presenter') return this.sync.send('focus', { op: 'toggle' });
    this.set(!this.focused);
  }

  /** Tells a presenter window that has just connected whether a scene is focused. */
  announce(): void {
    if (this.focused) this.publish();
  }

  private set(on: boolean): void {
    const section = on ? this.deck.section : null;
    if (section && (!section.querySelector('.slide-scene') || !this.framed())) return;
    if (section === this.focused) return;
    if (this.focused) delete this.focused.dataset.focus;
    this.focused = section;
    if (section) section.dataset.focus = 'scene';
    this.takeEscape();
    this.updateButtons();
    this.publish();
  }

  private publish(): void {
    this.sync.send('focus', { op: 'state', on: !!this.focused, slide: this.deck.state.index + 1 });
  }

  /** Presenter: the preview shows the audience's focus while both windows are on the focused slide. */
  private showOnPreview(): void {
    if (!this.preview) return;
    const on = this.remoteSlide === this.deck.state.index + 1;
    this.focused = on ? this.preview : null;
    this.takeEscape();
    if (on) this.preview.dataset.focus = 'scene';
    else delete this.preview.dataset.focus;
  }

  private takeEscape(): void {
    if (!this.focused === !this.releaseKeys) return;
    this.releaseKeys?.();
    this.releaseKeys = this.focused
      ? this.keyboard.intercept((e) => {
          if (e.key !== 'Escape') return false;
          e.preventDefault();
          this.toggle();
          return true;
        })
      : null;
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
      const on = this.focused?.contains(btn) ?? false;
      const title = on ? TITLE_OFF : LABEL;
      if (btn.title === title) continue;
      btn.title = title;
      btn.setAttribute('aria-label', LABEL);
      btn.setAttribute('aria-pressed', String(on));
      btn.innerHTML = `<svg viewBox="0 0 20 20" width="20" height="20" fill="none" stroke="currentColor" stroke-width="1.8" stroke-linecap="round" stroke-linejoin="round" aria-hidden="true">${on ? ICON_OFF : ICON_ON}</svg>`;
    }
  }

  destroy(): void {
    this.offChange();
    this.offContent();
    this.releaseKeys?.();
    this.releaseKeys = null;
    this.offSync();
    this.deck.root.removeEventListener('click', this.onClick);
    if (this.focused) delete this.focused.dataset.focus;
    this.focused = null;
    for (const btn of this.buttons) btn.remove();
    this.buttons.clear();
  }
}
