// The page's side of the offline service worker (src/build/offline.ts, service-worker.js), and
// the update notice.
// - It registers the worker only once the first visit has settled — the page loaded and painted,
//   the current slide's content in and its scene drawn (or given up), then an idle moment — so
//   precaching the deck never competes with what the student is waiting for.
// - It learns of a deploy from the server's version file (version.json, src/build/version.ts,
//   always from the network): read once the first visit has settled, whenever the page is looked
//   at again, when the network comes back, when a new worker takes over, and every 10 minutes
//   while the page is visible. When its version differs from this page's (DECK_VERSION), the page
//   keeps working (the worker keeps this version's files while it is open) and says so once:
//   "새 버전이 있습니다" with a 새로 고침 button, which reloads onto the same slide (by its id:
//   the new version may have slides inserted before it). Offline, or a file it cannot read, says nothing.
// `?nosw` opts out of the worker (the browser tests do, except those of the worker itself), not of the check.
import { raiseNotice } from './notice';
import { whenIdle } from './idle';
import { DECK_VERSION } from './deck-version';
import { tr } from '../i18n/text';

/** Longest wait for the current slide's scene before registering anyway. */
const SETTLE_MAX_MS = 15_000;
/** How often a visible page asks for the server's version. */
const CHECK_EVERY_MS = 10 * 60_000;
/** The version file, beside the page (relative: the deck works from any sub-path). */
const VERSION_URL = './version.json';

/** The server's version file, as far as this page uses it. */
interface ServerVersion {
  readonly version: string;
  /** The slides' ids in the server's order (empty if it gave none). */
  readonly slides: readonly string[];
}

/**
 * Checks the server's version (from now on, see the top of this file) and registers the worker once
 * the first visit has settled; `destroy()` stops both.
 */
export function registerOffline(params: URLSearchParams): { destroy(): void } {
  const listening = new AbortController();
  const destroy = () => listening.abort();
  if (!import.meta.env.PROD) return { destroy };
  const signal = listening.signal;
  const check = versionCheck(signal);
  let registration: ServiceWorkerRegistration | null = null;
  // A tab left open notices a deploy when it is looked at again or the network comes back.
  const look = () => {
    void registration?.update().catch(() => undefined);
    check();
  };
  window.addEventListener('online', look, { signal });
  document.addEventListener(
    'visibilitychange',
    () => {
      if (document.visibilityState === 'visible') look();
    },
    { signal },
  );
  const timer = window.setInterval(() => {
    if (document.visibilityState === 'visible') check();
  }, CHECK_EVERY_MS);
  signal.addEventListener('abort', () => window.clearInterval(timer));
  void firstVisitSettled().then(async () => {
    if (signal.aborted) return;
    if (!params.has('nosw') && 'serviceWorker' in navigator) registration = await register(signal, check);
    if (!signal.aborted) check();
  });
  return { destroy };
}

async function register(signal: AbortSignal, check: () => void): Promise<ServiceWorkerRegistration | null> {
  const sw = navigator.serviceWorker;
  const registration = await sw.register('./sw.js').catch(() => null);
  if (!registration || signal.aborted) return null;
  sw.addEventListener('controllerchange', check, { signal });
  return registration;
}

/**
 * The version check: `check()` reads the server's version (one read at a time; a call during one
 * makes one more after it) and offers the new version when it differs — once per server version,
 * so a closed notice stays closed until the next deploy.
 */
function versionCheck(signal: AbortSignal): () => void {
  let running = false;
  let again = false;
  let offered: string | null = null;
  const run = async (): Promise<void> => {
    running = true;
    do {
      again = false;
      // Offline is normal: no request that can only fail.
      const server = navigator.onLine ? await serverVersion() : null;
      if (signal.aborted) break;
      if (server && server.version !== DECK_VERSION && server.version !== offered) {
        offered = server.version;
        raiseNotice({
          id: 'new-version',
          text: tr(
            '새 버전이 있습니다. 새로 고침하면 이 슬라이드에서 새 버전이 열립니다.',
            'A new version is available. Reload to open it on this slide.',
          ),
          action: { label: tr('새로 고침', 'Reload'), run: () => reloadOnto(server.slides) },
        });
      }
    } while (again);
    running = false;
  };
  return () => {
    if (signal.aborted) return;
    if (running) again = true;
    else void run();
  };
}

/** The server's version file, or null if it cannot be read now (offline, a blip, not there, not one). */
async function serverVersion(): Promise<ServerVersion | null> {
  try {
    const res = await fetch(VERSION_URL, { cache: 'no-store' });
    if (!res.ok) return null;
    const data = (await res.json()) as { version?: unknown; slides?: unknown } | null;
    const version = data?.version;
    if (typeof version !== 'string' || !/^[\w.-]{1,64}$/.test(version)) return null;
    const slides = Array.isArray(data?.slides) ? data.slides.filter((id): id is string => typeof id === 'string') : [];
    return { version, slides };
  } catch {
    return null;
  }
}

/**
 * Reloads into the new version on the slide shown now: the address's slide number becomes that
 * slide's number in the new version (`slides`, its ids in order) when it has that slide; the scene
 * state after it stays. The address is rewritten in place, so this version does not move first.
 */
function reloadOnto(slides: readonly string[]): void {
  const id = document.querySelector<HTMLElement>('section[data-slide][aria-current="page"]')?.dataset.id;
  const n = id ? slides.indexOf(id) + 1 : 0;
  const m = /^#\/(\d+)(\?.*)?$/.exec(location.hash);
  if (n > 0 && m && Number(m[1]) !== n) history.replaceState(history.state, '', `#/${n}${m[2] ?? ''}`);
  location.reload();
}

/** Load, a painted frame, the current slide's scene drawn (or failed), and an idle moment. */
async function firstVisitSettled(): Promise<void> {
  if (document.readyState !== 'complete') await new Promise((r) => window.addEventListener('load', r, { once: true }));
  // A frame painted (a background tab paints none: then half a second).
  await new Promise((r) => {
    requestAnimationFrame(() => setTimeout(r, 0));
    setTimeout(r, 500);
  });
  const start = performance.now();
  while (!sceneSettled() && performance.now() - start < SETTLE_MAX_MS) await new Promise((r) => setTimeout(r, 250));
  await whenIdle({ timeout: 2000, fallbackMs: 200 });
}

/**
 * True once the current slide's content is in (or failed) and its scene, if any, has drawn, fallen
 * back, failed to load, or waits for the reader's first touch (a phone).
 */
function sceneSettled(): boolean {
  const section = document.querySelector('section[aria-current="page"]');
  if (!section) return true;
  if (!section.querySelector(':scope > .slide-body, :scope > .slide-status')) return false;
  const host = section.querySelector('[data-scene]');
  return !host || host.matches('[data-ready], [data-fallback], [data-load-error]') || !!host.querySelector('.scene-start');
}
