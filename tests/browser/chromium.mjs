// Debian's Chromium as every browser test and measurement script launches it: headless, software
// GL (SwiftShader), and none of its own network traffic (no request may leave the page).

/** The full browser (package chromium): what the benchmark, Lighthouse and screenshots measure. */
export const CHROMIUM_PATH = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

/**
 * The browser tests' Chromium: Debian's headless shell (package chromium-headless-shell), the same
 * Blink, V8 and SwiftShader build without the desktop browser around them. A fresh window costs a
 * third of the CPU there (0.5 s against 2.1 s for #/1), and the suite is bound by this machine's
 * two cores. `headless-shell.test.ts` checks that it lays out and draws a slide as the browser does.
 */
export const HEADLESS_SHELL_PATH = process.env.HEADLESS_SHELL_PATH ?? '/usr/bin/chromium-headless-shell';

export const CHROMIUM_FLAGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  // The headless shell hints glyphs harder by default than the browser does here, which lays text
  // out a few pixels wider; "slight" is the browser's own setting (the same pixels, see above).
  '--font-render-hinting=slight',
];
