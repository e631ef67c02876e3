// converter.html: the rotation converter as a page of its own (bookmarkable: its state is the
// URL's hash, `#form=euler&value=30%2C%2045%2C%2060&order=ZYX`), with the deck's theme and fonts.
// The scene runs in the deck's scene runtime; without WebGL its fields still work, only the 3D view
// is replaced by a message. Offline once opened (the deck's service worker, src/build/offline.ts).
import '@fontsource/jetbrains-mono/latin-400.css';
import './page.css';
import '../styles/content'; // KaTeX's stylesheet: the messages' formulas (and their MathML, hidden from sight)
import { ThemeController } from '../deck/theme';
import { NoticeController } from '../deck/notice';
import { registerOffline } from '../deck/offline';
import { parseQuery } from '../url/hash';
import { NO_WEBGL_MESSAGE, SceneRuntime } from '../scenes/runtime';
import { paramsFromQuery, queryFromParams } from '../scenes/url-state';
import { resolveSceneParams, type SceneParams } from '../scenes/catalog';
import type { SceneHost } from '../scenes/types';
import { lang } from '../i18n/lang';
import { tr } from '../i18n/text';

const ID = 'rotation-converter';

/** The page's state from its hash (anything invalid is dropped: the defaults stand). */
function stateFromHash(): SceneParams {
  return paramsFromQuery(ID, {}, parseQuery(location.hash.replace(/^#\??/, '')));
}

/** Writes the state into the hash (only what differs from the defaults), without a history entry. */
function saveHash(state: SceneParams): void {
  const q = queryFromParams(ID, state, resolveSceneParams(ID, {}));
  const hash = Object.entries(q)
    .map(([k, v]) => `${k}=${encodeURIComponent(v)}`)
    .join('&');
  history.replaceState(history.state, '', hash ? `#${hash}` : location.pathname + location.search);
}

/** Without WebGL: the scene module mounted on a host of our own, whose view is a message (the fields need no GL). */
async function mountWithoutGL(element: HTMLElement, params: SceneParams): Promise<void> {
  const { mount } = await import('../scenes/rotation-converter/index');
  const part = (cls: string) => Object.assign(document.createElement('div'), { className: cls });
  const viewport = part('scene-fallback-view');
  viewport.textContent = `${tr('3D 보기', '3D view')}: ${NO_WEBGL_MESSAGE}`;
  viewport.setAttribute('role', 'status');
  const panel = part('scene-panel');
  const readout = part('scene-readout');
  const controls = part('scene-controls');
  panel.append(readout, controls);
  element.replaceChildren(viewport, panel);
  const host: SceneHost = {
    element,
    viewport,
    controls,
    readout,
    reducedMotion: true,
    colors: () => ({ background: '#ffffff', foreground: '#1b1f24', grid: '#d0d7de', muted: '#6e7781' }),
    requestRender: () => undefined,
    animate: () => () => undefined,
    saveState: saveHash,
  };
  mount(host, params);
}

/**
 * The page's own text in English, for a device that chose it in the deck (src/i18n/lang.ts); the
 * page carries the Korean (the converter's panel is the scene's, translated with the scenes).
 */
function englishPage(): void {
  const text: [string, string][] = [
    ['.skip-link', 'Skip to content'],
    ['.cv-page-header h1', 'Rotation converter'],
    [
      '.cv-page-lead',
      'One rotation as a quaternion, a matrix, axis–angle, a rotation vector and Euler angles (12 orders × Euler/Fixed). Edit any field and press Enter.',
    ],
    ['.cv-page-nav a', 'Back to the lecture slides'],
    ['[data-theme-toggle]', 'Switch theme'],
  ];
  for (const [selector, en] of text) {
    const el = document.querySelector(selector);
    if (el) el.textContent = en;
  }
  document.querySelector('.cv-page-nav')?.setAttribute('aria-label', 'Page');
  document.querySelector(`[data-scene="${ID}"]`)?.setAttribute('aria-label', 'Rotation converter');
  document.title = 'Rotation converter — Representing orientation in 3D';
  document
    .querySelector('meta[name="description"]')
    ?.setAttribute(
      'content',
      'Rotation converter: turn one rotation into a quaternion, a rotation matrix, axis–angle, a rotation vector and Euler angles (12 orders, Euler/Fixed)',
    );
  // The head's guard shows the page from here on.
  document.documentElement.dataset.langIn = '';
}

async function start(): Promise<void> {
  if (lang() === 'en') englishPage();
  const element = document.querySelector<HTMLElement>(`[data-scene="${ID}"]`);
  if (!element) throw new Error('converter.html lacks its scene host');
  const theme = new ThemeController();
  document.querySelector('[data-theme-toggle]')?.addEventListener('click', () => theme.toggle());
  const runtime = new SceneRuntime(theme.onChange);
  let m = await runtime.mount(element, ID, stateFromHash(), saveHash);
  if (!m) {
    await mountWithoutGL(element, stateFromHash());
    element.dataset.ready = 'true';
    return;
  }
  runtime.activate(m);
  // A link pasted into the address bar while the page is open: the converter again, with its state.
  window.addEventListener('hashchange', async () => {
    if (m) runtime.unmount(m);
    m = await runtime.mount(element, ID, stateFromHash(), saveHash);
    if (m) runtime.activate(m);
  });
}

void start();
// The deck's worker, registered once the page has settled ("새 버전이 있습니다" after a deploy, as in the deck).
new NoticeController();
registerOffline(new URLSearchParams(location.search));
