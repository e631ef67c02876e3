// Keyboard controller: runs the action table's keys (./actions), plus "a number, then Enter" to
// jump. Keys typed into inputs or a scene's controls are left to them, and so are the keys of a
// focused scene figure (its drawing area or a drag handle: arrows orbit or move, Esc gives the focus
// back, src/scenes/kit/figure-keys.ts) but a clicker's, which still change slides; an open overlay
// may take a key first (`intercept`). The one-character keys (letters, digits, punctuation) can be
// turned off for this device (WCAG 2.1.4: speech input types such characters); the arrows,
// PageUp/PageDown, Space, Home/End, Esc and Ctrl combinations always work.
import type { Deck } from './deck';
import { keyName, type Actions, type InputHelp } from './actions';
import { tr } from '../i18n/text';

/** Where the device's choice is kept: 'off' when one-character keys are turned off. */
const CHARACTER_KEYS = 'orientation-character-keys';

/** True for a key that types a character with no Ctrl/⌘/Alt: a letter, digit, punctuation or symbol (Space is not one). */
export const isCharacterKey = (e: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'metaKey' | 'altKey'>): boolean =>
  [...e.key].length === 1 && e.key !== ' ' && !e.ctrlKey && !e.metaKey && !e.altKey;

/** A handler that may take a key first (an open overlay); returns true when it did. */
export type KeyInterceptor = (e: KeyboardEvent) => boolean;

/** True when a key event belongs to a form control or editable text, not to the deck. */
export function isTypingTarget(target: EventTarget | null): boolean {
  return target instanceof Element && !!target.closest('input, textarea, select, [contenteditable=""], [contenteditable="true"], .lil-gui');
}

/** True when a key event comes from a scene's figure: its drawing area or one of its drag handles. */
export function isSceneTarget(target: EventTarget | null): boolean {
  return target instanceof Element && !!target.closest('.scene-viewport');
}

/** The keys a focused scene figure lets through to the deck: a clicker's (PageDown/PageUp) and reveal.js's n/p. */
const CLICKER_KEYS: ReadonlySet<string> = new Set(['PageUp', 'PageDown', 'n', 'p']);

/** The help overlay's rows for the keys of a scene's figure (src/scenes/kit/figure-keys.ts). */
const sceneKeys = (): InputHelp[] => [
  {
    keyLabel: 'Tab',
    help: tr(
      '장면 그림으로, 그다음 손잡이(벡터 끝, 키, 점)와 조작으로 (Shift+Tab: 거꾸로)',
      'To the scene’s figure, then its handles (vector tips, keys, points) and controls (Shift+Tab: back)',
    ),
  },
  {
    keyLabel: '← → ↑ ↓',
    help: tr(
      '3D 그림: 시점 돌리기 · 2D 그림과 손잡이: 손잡이 움직이기 (각도 손잡이는 돌리기)',
      '3D figure: orbit the view · 2D figure and handles: move the handle (an angle handle turns)',
    ),
  },
  { keyLabel: tr('Shift+화살표', 'Shift+arrows'), help: tr('조금씩 (시점·각도 1°씩)', 'Fine steps (1° for the view and angles)') },
  { keyLabel: '+ −', help: tr('3D 장면 확대 / 축소', 'Zoom a 3D scene in / out') },
  {
    keyLabel: 'Esc',
    help: tr(
      '장면 그림에서: 포커스를 슬라이드로 돌려주기 (한 번 더 누르면 평소의 Esc)',
      'In a scene’s figure: give the focus back to the slide (press again for the usual Esc)',
    ),
  },
  {
    keyLabel: 'PageDown PageUp',
    help: tr('장면 그림에 포커스가 있어도 슬라이드 넘기기 (리모컨)', 'Change slides even from a focused figure (a clicker)'),
  },
];

export class KeyboardController {
  private digits = '';
  private digitsTimer = 0;
  private readonly interceptors: KeyInterceptor[] = [];
  private readonly badge: HTMLElement;
  private readonly onKey = (e: KeyboardEvent) => this.handle(e);
  private readonly offHelp: () => void;
  private characters = readCharacterKeys();

  constructor(
    private readonly deck: Deck,
    private readonly actions: Actions,
  ) {
    this.badge = document.createElement('div');
    this.badge.className = 'jump-badge';
    this.badge.hidden = true;
    this.badge.setAttribute('aria-hidden', 'true');
    document.body.append(this.badge);
    const jump = { keyLabel: tr('숫자 + Enter', 'Number + Enter'), help: tr('해당 번호의 슬라이드로 이동', 'Go to that slide') };
    const offs = [jump, ...sceneKeys()].map((row) => actions.describe(row));
    this.offHelp = () => offs.forEach((off) => off());
    window.addEventListener('keydown', this.onKey);
  }

  /** Whether one-character keys run the deck's actions on this device (kept across visits). */
  get characterKeys(): boolean {
    return this.characters;
  }

  set characterKeys(on: boolean) {
    this.characters = on;
    try {
      if (on) localStorage.removeItem(CHARACTER_KEYS);
      else localStorage.setItem(CHARACTER_KEYS, 'off');
    } catch {
      /* storage refused: the choice lasts for this page */
    }
  }

  /** Lets `fn` see keys before the table; returns the function that removes it. */
  intercept(fn: KeyInterceptor): () => void {
    this.interceptors.unshift(fn);
    return () => {
      const i = this.interceptors.indexOf(fn);
      if (i >= 0) this.interceptors.splice(i, 1);
    };
  }

  private handle(e: KeyboardEvent): void {
    const combo = (e.ctrlKey || e.metaKey) && e.key !== 'Enter';
    const action = this.actions.forKey(combo ? keyName(e) : e.key);
    // Other Ctrl/⌘ combinations (copy, find, reload…) stay the browser's.
    if (e.defaultPrevented || e.altKey || (combo && !action)) return;
    if (isTypingTarget(e.target) && !action?.whileTyping) return;
    // A focused figure keeps its keys (arrows, +, −, Esc, letters too): only a clicker's and Ctrl/⌘ combinations (print) reach the deck.
    if (isSceneTarget(e.target) && !combo && !CLICKER_KEYS.has(e.key)) return;
    if (!this.characters && isCharacterKey(e)) return;
    // An open overlay takes plain keys; Ctrl/⌘ combinations (print, undo) still reach the table.
    if (!combo) for (const fn of this.interceptors) if (fn(e)) return;
    // A focused button or link keeps Space and Enter for itself.
    const onControl = e.target instanceof Element && e.target.closest('button, a[href], summary, [role="button"], [role="slider"]');
    if (/^[0-9]$/.test(e.key)) {
      this.pushDigit(e.key);
      e.preventDefault();
      return;
    }
    if (e.key === 'Enter' && this.digits) {
      const n = Number(this.digits);
      this.clearDigits();
      this.deck.goTo(n - 1, 'user');
      e.preventDefault();
      return;
    }
    if (!action || (onControl && (e.key === ' ' || e.key === 'Enter'))) return;
    e.preventDefault();
    this.clearDigits();
    this.actions.run(action.name, 'key');
  }

  private pushDigit(d: string): void {
    this.digits = (this.digits + d).slice(-4);
    this.badge.textContent = `${this.digits} ↵`;
    this.badge.hidden = false;
    window.clearTimeout(this.digitsTimer);
    this.digitsTimer = window.setTimeout(() => this.clearDigits(), 3000);
  }

  private clearDigits(): void {
    this.digits = '';
    this.badge.hidden = true;
    window.clearTimeout(this.digitsTimer);
  }

  destroy(): void {
    window.removeEventListener('keydown', this.onKey);
    window.clearTimeout(this.digitsTimer);
    this.offHelp();
    this.badge.remove();
  }
}

/** The device's choice: one-character keys are on unless turned off. */
function readCharacterKeys(): boolean {
  try {
    return localStorage.getItem(CHARACTER_KEYS) !== 'off';
  } catch {
    return true;
  }
}
