// The keyboard in a scene's figure: whatever the pointer does there, the keys do too.
//
// - The drawing area (`host.viewport`) is one Tab stop, named after the scene. In a 3D scene the
//   arrows orbit the camera (kit/3d/orbit.ts registers itself) and + − zoom; in a 2D scene, which
//   does not orbit, they move the selected handle (the last focused, else the first).
// - Every drag handle (kit/2d/drag.ts, kit/3d/drag.ts register theirs) has a focusable element over
//   it, placed after every render (the skeleton calls `layout` right after the labels' layout), so
//   Tab goes from the figure through the handles in their fixed order and on to the controls. The
//   arrows move the focused handle (Shift: a fine step); a key move runs the same start/drag/end
//   as a pointer drag, so update, readout and URL state follow as for the pointer. Hidden or
//   disabled handles are hidden here too, and so skipped by Tab.
// - Esc gives the focus back to the scene's panel (outside the figure, still on the slide), where
//   the deck's keys work again; the deck itself lets only a clicker's keys through from the figure
//   (src/deck/keyboard.ts). Nothing here holds the focus: Tab and Shift+Tab always leave.
// - The pointer is unchanged: the handle elements take no pointer events, and a press that would
//   focus the figure passes that focus on to where it went before the figure was focusable.
import { addDescribedBy, removeDescribedBy } from './described-by';
import { arrowOf, zoomOf } from './keys';
import { tr } from '../../i18n/text';

/** What a handle's element tells assistive technology about where the handle is. */
export interface HandleValue {
  /** aria-valuenow: the handle's number (an angle, t), or for a point its first coordinate. */
  readonly now: number;
  /** aria-valuetext: the handle's value in words, as the slide writes it ("θ = 30°", "(1.00, 0.50)"). */
  readonly text: string;
}

/** A dragger's handles, as the keyboard sees them. */
export interface HandleSet {
  readonly count: number;
  /** Handle i's position in viewport px (w × h) into `out`; false while it cannot be moved (hidden, disabled, out of view). */
  place(i: number, w: number, h: number, out: number[]): boolean;
  /** Its accessible name ("벡터 p 의 끝"). */
  name(i: number): string;
  value(i: number): HandleValue;
  /** One arrow press: (dx, dy) is its direction on screen (x right, y up); fine with Shift. */
  key(i: number, dx: number, dy: number, fine: boolean): void;
}

/** A camera that orbits (kit/3d/orbit.ts). */
export interface OrbitKeys {
  /** Whether + and − zoom. */
  readonly zooms: boolean;
  /** One arrow press: the camera goes round its target that way (x right, y up); fine with Shift. */
  turn(dx: number, dy: number, fine: boolean): void;
  /** One press of + (1) or − (−1). */
  zoom(dir: 1 | -1): void;
}

interface Entry {
  readonly set: HandleSet;
  readonly i: number;
  readonly el: HTMLElement;
  x: number;
  y: number;
  shown: boolean;
  /** The value text shown, to write the attributes only when it changed. */
  text: string;
}

/** The role description and the hints read with the figure and its handles. */
const FIGURE_ROLE = tr('조작할 수 있는 그림', 'interactive figure');
const HANDLE_ROLE = tr('손잡이', 'handle');
const ORBIT_HINT = tr('화살표 키: 시점 돌리기 (Shift: 1°씩).', 'Arrow keys: turn the view (Shift: 1° at a time).');
const ZOOM_HINT = tr('+ −: 확대·축소.', '+ −: zoom in and out.');
const MOVE_HINT = tr('화살표 키: 손잡이 움직이기 (Shift: 조금씩).', 'Arrow keys: move the handle (Shift: in small steps).');
const TAB_HINT = tr('Tab: 손잡이와 조작으로. Esc: 슬라이드로 돌아가기.', 'Tab: to the handles and controls. Esc: back to the slide.');
const HANDLE_HINT = tr(
  '화살표 키: 움직이기 (Shift: 조금씩). Esc: 슬라이드로 돌아가기.',
  'Arrow keys: move (Shift: in small steps). Esc: back to the slide.',
);

const figures = new WeakMap<HTMLElement, FigureKeys>();
let serial = 0;

/** The keyboard of the figure in `viewport`, if its scene has one (every scene built by the skeleton). */
export function figureKeysOf(viewport: HTMLElement): FigureKeys | null {
  return figures.get(viewport) ?? null;
}

export class FigureKeys {
  private readonly layer: HTMLElement;
  private readonly hint: HTMLElement;
  private readonly handleHint: HTMLElement;
  private readonly entries: Entry[] = [];
  private readonly byElement = new Map<Element, Entry>();
  private orbit: OrbitKeys | null = null;
  /** The handle focused last: a 2D figure's arrows move it. */
  private last: Entry | null = null;
  private readonly pos = [0, 0];
  /** The panel got a tabindex from `leave` (taken away when it loses the focus). */
  private lent = false;

  constructor(
    private readonly viewport: HTMLElement,
    /** The scene's panel: where Esc puts the focus. */
    private readonly panel: HTMLElement,
    name: string,
  ) {
    const id = `scene-keys-${++serial}`;
    // An application region, and only the drawing area: a screen reader passes the arrows on to the
    // figure (they orbit or move a handle, not read the page), while the slide's text and the readout
    // around it are still read as a document.
    viewport.tabIndex = 0;
    viewport.setAttribute('role', 'application');
    viewport.setAttribute('aria-roledescription', FIGURE_ROLE);
    viewport.setAttribute('aria-label', name);
    addDescribedBy(viewport, `${id}-hint`);
    this.hint = Object.assign(document.createElement('span'), { id: `${id}-hint`, hidden: true });
    this.handleHint = Object.assign(document.createElement('span'), { id: `${id}-handle`, hidden: true, textContent: HANDLE_HINT });
    this.layer = document.createElement('div');
    this.layer.className = 'scene-handles';
    this.layer.append(this.hint, this.handleHint);
    viewport.append(this.layer);
    this.describe();
    figures.set(viewport, this);
    viewport.addEventListener('keydown', this.onKey);
    viewport.addEventListener('focus', this.onFocus);
    viewport.addEventListener('focusin', this.onFocusIn);
  }

  /** The camera's keys (a 3D stage's orbit); returns their removal. */
  setOrbit(orbit: OrbitKeys): () => void {
    this.orbit = orbit;
    this.describe();
    return () => {
      if (this.orbit !== orbit) return;
      this.orbit = null;
      this.describe();
    };
  }

  /** Gives `set`'s handles their elements (after those added before, in Tab order); returns their removal. */
  add(set: HandleSet): () => void {
    for (let i = 0; i < set.count; i++) {
      const el = document.createElement('div');
      el.className = 'scene-handle';
      el.tabIndex = 0;
      el.hidden = true; // until a layout places it
      el.setAttribute('role', 'slider');
      el.setAttribute('aria-roledescription', HANDLE_ROLE);
      el.setAttribute('aria-label', set.name(i));
      el.setAttribute('aria-describedby', this.handleHint.id);
      const e: Entry = { set, i, el, x: NaN, y: NaN, shown: false, text: '' };
      this.layer.append(el);
      this.entries.push(e);
      this.byElement.set(el, e);
    }
    this.describe();
    return () => {
      for (const e of this.entries.filter((x) => x.set === set)) {
        e.el.remove();
        this.byElement.delete(e.el);
        if (this.last === e) this.last = null;
      }
      this.entries.splice(0, this.entries.length, ...this.entries.filter((x) => x.set !== set));
      this.describe();
    };
  }

  /** After each render (w × h CSS px): every handle's element over its handle, or hidden with it. */
  layout(w: number, h: number): void {
    const { pos } = this;
    for (let k = 0; k < this.entries.length; k++) {
      const e = this.entries[k];
      const shown = e.set.place(e.i, w, h, pos);
      // (Written as "not within", so that the first layout, from NaN, moves it too.)
      if (shown && !(Math.abs(pos[0] - e.x) <= 0.1 && Math.abs(pos[1] - e.y) <= 0.1)) {
        e.x = pos[0];
        e.y = pos[1];
        e.el.style.transform = `translate(${e.x}px, ${e.y}px)`;
      }
      if (shown === e.shown) continue;
      e.shown = shown;
      // A focused handle that goes (its view left, it moved out of sight) hands the focus to the figure.
      if (!shown && document.activeElement === e.el) this.viewport.focus({ preventScroll: true });
      e.el.hidden = !shown;
      if (shown) this.showValue(e);
    }
  }

  /** The figure's hint: what its arrows do (orbit or move), whether it zooms, and Tab and Esc. */
  private describe(): void {
    const parts = this.orbit ? [ORBIT_HINT, ...(this.orbit.zooms ? [ZOOM_HINT] : [])] : this.entries.length ? [MOVE_HINT] : [];
    this.hint.textContent = [...parts, TAB_HINT].join(' ');
  }

  /** Writes handle e's value into its attributes (when it is shown, on focus and after each key move: not per frame). */
  private showValue(e: Entry): void {
    const v = e.set.value(e.i);
    if (v.text === e.text) return;
    e.text = v.text;
    e.el.setAttribute('aria-valuenow', String(Math.round(v.now * 100) / 100));
    e.el.setAttribute('aria-valuetext', v.text);
  }

  /** The handle a 2D figure's arrows move: the last focused while it is shown, else the first shown. */
  private selected(): Entry | null {
    if (this.last?.shown) return this.last;
    return this.entries.find((e) => e.shown) ?? null;
  }

  private readonly onKey = (e: KeyboardEvent) => {
    if (e.defaultPrevented || e.altKey || e.ctrlKey || e.metaKey) return;
    const handle = this.byElement.get(e.target as Element) ?? null;
    if (!handle && e.target !== this.viewport) return;
    if (e.key === 'Escape') {
      e.preventDefault();
      this.leave();
      return;
    }
    const arrow = arrowOf(e.key);
    if (arrow) {
      e.preventDefault();
      const [dx, dy] = arrow;
      const target = handle ?? (this.orbit ? null : this.selected());
      if (target) {
        if (!handle) target.el.focus({ preventScroll: true });
        target.set.key(target.i, dx, dy, e.shiftKey);
        this.showValue(target);
      } else this.orbit?.turn(dx, dy, e.shiftKey);
      return;
    }
    const zoom = zoomOf(e.key);
    if (zoom && this.orbit?.zooms) {
      e.preventDefault();
      this.orbit.zoom(zoom);
    }
  };

  /**
   * Focus from a pointer press (not Tab) goes where the press put it before the figure was
   * focusable: to its nearest focusable ancestor (the deck), else nowhere. So a click in the figure
   * leaves the deck's keys to the deck, as before.
   */
  private readonly onFocus = () => {
    if (this.viewport.matches(':focus-visible')) return;
    const ancestor = this.viewport.parentElement?.closest<HTMLElement>('[tabindex]');
    if (ancestor) ancestor.focus({ preventScroll: true });
    else this.viewport.blur();
  };

  private readonly onFocusIn = (e: FocusEvent) => {
    const handle = this.byElement.get(e.target as Element);
    if (!handle) return;
    this.last = handle;
    this.showValue(handle);
  };

  /** Esc: the focus goes to the scene's panel, on the same slide, outside the figure. */
  private leave(): void {
    const { panel } = this;
    if (!panel.hasAttribute('tabindex')) {
      panel.tabIndex = -1;
      this.lent = true;
      panel.addEventListener('blur', this.onPanelBlur);
    }
    panel.focus({ preventScroll: true });
  }

  private readonly onPanelBlur = () => this.giveBack();

  /** The panel's borrowed tabindex back. */
  private giveBack(): void {
    if (!this.lent) return;
    this.lent = false;
    this.panel.removeEventListener('blur', this.onPanelBlur);
    this.panel.removeAttribute('tabindex');
  }

  dispose(): void {
    this.viewport.removeEventListener('keydown', this.onKey);
    this.viewport.removeEventListener('focus', this.onFocus);
    this.viewport.removeEventListener('focusin', this.onFocusIn);
    this.giveBack();
    if (figures.get(this.viewport) === this) figures.delete(this.viewport);
    for (const name of ['tabindex', 'role', 'aria-roledescription', 'aria-label']) this.viewport.removeAttribute(name);
    removeDescribedBy(this.viewport, this.hint.id);
    this.layer.remove();
    this.entries.length = 0;
    this.byElement.clear();
    this.orbit = null;
    this.last = null;
  }
}
