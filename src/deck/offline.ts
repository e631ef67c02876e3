// The page's side of the offline service worker (src/build/offline.ts, service-worker.js).
// - It registers the worker only once the first visit has settled — the page loaded and painted,
//   the current slide's content in and its scene drawn (or given up), then an idle moment — so
//   precaching the deck never competes with what the student is waiting for.
// - When a newer version of the deck takes over while this page is open (a deploy), the page
//   keeps working (the worker keeps this version's files while it is open) and says so once:
//   "새 버전이 있습니다" with a 새로 고침 button, which reloads onto the same slide.
// `?nosw` opts out (the browser tests do, except those of the worker itself).
import { raiseNotice } from './notice';
import { whenIdle } from './idle';

/** Longest wait for the current slide's scene before registering anyway. */
const SETTLE_MAX_MS = 15_000;

/** Registers the worker once the first visit has settled; `destroy()` stops listening (and registering, if not yet). */
export function registerOffline(params: URLSearchParams): { destroy(): void } {
  const listening = new AbortController();
  if (import.meta.env.PROD && !params.has('nosw') && 'serviceWorker' in navigator)
    void firstVisitSettled().then(() => {
      if (!listening.signal.aborted) void register(listening.signal);
    });
  return { destroy: () => listening.abort() };
}

async function register(signal: AbortSignal): Promise<void> {
  const sw = navigator.serviceWorker;
  const registration = await sw.register('./sw.js').catch(() => null);
  if (!registration || signal.aborted) return;
  sw.addEventListener('controllerchange', () => void checkVersion(), { signal });
  void checkVersion();
  // A tab left open notices a deploy when it is looked at again or the network comes back.
  const update = () => void registration.update().catch(() => undefined);
  window.addEventListener('online', update, { signal });
  document.addEventListener(
    'visibilitychange',
    () => {
      if (document.visibilityState === 'visible') update();
    },
    { signal },
  );
}

/** Asks the controlling worker whether this page's own script is one of its files; if not, offers the new version. */
async function checkVersion(): Promise<void> {
  const worker = navigator.serviceWorker.controller;
  if (!worker) return;
  const reply = new MessageChannel();
  const has = await new Promise<boolean | null>((resolve) => {
    const timer = window.setTimeout(() => resolve(null), 5000);
    reply.port1.onmessage = (e: MessageEvent<{ has?: unknown }>) => {
      window.clearTimeout(timer);
      resolve(typeof e.data?.has === 'boolean' ? e.data.has : null);
    };
    worker.postMessage({ type: 'has', url: import.meta.url }, [reply.port2]);
  });
  reply.port1.close();
  if (has !== false) return;
  raiseNotice({
    id: 'new-version',
    text: '새 버전이 있습니다. 새로 고침하면 이 슬라이드에서 새 버전이 열립니다.',
    action: { label: '새로 고침', run: () => location.reload() },
  });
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
