// The shell's modes: every state of the page that its stylesheets or the browser tests read, in
// one typed table. Each mode is a class on <body>, `mode-<name>`, and this module is the only
// writer of those classes (index.html's first-paint script sets `mode-read` before it runs). A
// controller sets its own modes and clears them in its destroy(); tests/deck/shell.test.ts checks
// that the stylesheets name no other mode and that every mode is read by something. The few states
// with more than two values are data attributes (BODY_DATA), written here too.

export const MODES = {
  /** The deck's script runs (until then the stylesheet shows slide 1 alone). */
  ready: 'read by CSS',
  /** The phone reading layout: one scrolling page, no 16:9 frames (src/deck/layout.ts). */
  read: 'read by CSS',
  /** The print layout: one page per slide, every step shown (src/deck/print.ts). */
  print: 'read by CSS',
  /** The print layout is complete: every slide's content, card and scene picture is in (tests wait for it). */
  'print-ready': 'read by tests',
  /** This window is the presenter view (src/deck/presenter-view.ts). */
  presenter: 'read by CSS',
  /** Draw mode: the mouse and fingers draw ink (src/deck/ink/controller.ts). */
  drawing: 'read by CSS',
  /** The mouse cursor is hidden after 2 s of stillness over the slide (src/deck/hall/idle-cursor.ts). */
  'cursor-hidden': 'read by CSS',
  /** The laser pointer is on (src/deck/hall/pointer-view.ts). */
  laser: 'read by CSS',
  /** The current slide's scene fills the slide; in the presenter window, its preview shows it so (src/deck/hall/focus.ts). */
  focus: 'read by CSS',
} as const;

export type Mode = keyof typeof MODES;

/** The class a mode puts on <body>. */
export const modeClass = (mode: Mode): string => `mode-${mode}`;

type Listener = (mode: Mode, on: boolean) => void;
const listeners = new Set<Listener>();

/** Whether `mode` is on. */
export function hasMode(mode: Mode): boolean {
  return document.body.classList.contains(modeClass(mode));
}

/** Turns `mode` on or off; listeners hear of real changes only. */
export function setMode(mode: Mode, on: boolean): void {
  if (hasMode(mode) === on) return;
  document.body.classList.toggle(modeClass(mode), on);
  for (const fn of [...listeners]) fn(mode, on);
}

/** Calls `fn(mode, on)` after each change of a mode; returns the unsubscribe. */
export function onMode(fn: Listener): () => void {
  listeners.add(fn);
  return () => listeners.delete(fn);
}

/** <body>'s data attributes: states with one of several values, which stylesheets and tests read (`data-class="student"`). */
export const BODY_DATA = {
  /** The page's part in a class, 'presenter' or 'student' (src/class/). */
  class: 'read by tests',
  /** A student's: 'follow' (the lecture) or 'browse' (on their own). */
  classMode: 'read by tests',
} as const;

/** Sets `<body data-…>` (null removes it). */
export function setBodyData(name: keyof typeof BODY_DATA, value: string | null): void {
  if (value === null) delete document.body.dataset[name];
  else document.body.dataset[name] = value;
}
