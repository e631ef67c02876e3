// The deck's service worker. src/build/offline.ts writes it into the build as `sw.js`, with
// constants above this text: CACHE (this version's cache name), PAGES (the deck './' and the
// standalone pages such as './converter.html'), PRECACHE (its files) and VERSION_FILE
// ('./version.json', the deck's version: src/build/version.ts).
// - install: precache this version (low priority, revalidated: `no-cache`), then take over.
// - activate: claim the open windows. Older versions' caches stay while any window that was open
//   when this version took over is still open: it may run an older build and lazily load more of
//   its files (a tab left open across a deploy). They are deleted once those windows are gone
//   (checked on every navigation and every page's version check).
// - fetch: the version file is left to the network (never answered from a cache nor stored: a page
//   compares it with its own version to learn of a deploy); pages network-first, revalidated, else
//   the cached page; other same-origin GETs cache-first across the versions kept, else the network.
/* global CACHE, PAGES, PRECACHE, VERSION_FILE */

/** Holds the ids of the windows open when this version took over. */
const STATE = 'orientation:sw-state';
const LEGACY = './__legacy-clients';

self.addEventListener('install', (e) => {
  e.waitUntil(precache().then(() => self.skipWaiting()));
});

self.addEventListener('activate', (e) => {
  e.waitUntil(
    (async () => {
      await saveLegacy((await openWindows()).map((c) => c.id));
      await self.clients.claim();
      await prune();
    })(),
  );
});

/** The version file's address, without a query. */
const VERSION_URL = new URL(VERSION_FILE, self.location).href;

self.addEventListener('fetch', (e) => {
  const req = e.request;
  const url = new URL(req.url);
  if (req.method !== 'GET' || url.origin !== self.location.origin) return;
  if (url.origin + url.pathname === VERSION_URL) {
    // Not answered here: the browser asks the network, as the page asked (`no-store`).
    e.waitUntil(prune());
    return;
  }
  if (req.mode === 'navigate') {
    e.respondWith(page(req, e));
    e.waitUntil(prune());
  } else e.respondWith(asset(req, e));
});

async function precache() {
  const cache = await caches.open(CACHE);
  await Promise.all(
    PRECACHE.map(async (url) => {
      const res = await fetch(url, { cache: 'no-cache', priority: 'low' });
      if (!res.ok) throw new Error(`precache ${url}: HTTP ${res.status}`);
      await cache.put(url, res);
    }),
  );
}

/** The cache key of the page `req` navigates to: its own name for a standalone page, else the deck './'. */
function pageKey(req) {
  const name = './' + new URL(req.url).pathname.split('/').pop();
  return PAGES.includes(name) ? name : './';
}

/** A page: the network's newest (revalidated), kept as this version's page; offline, the cached one. */
async function page(req, e) {
  const key = pageKey(req);
  try {
    const res = await fetch(req, { cache: 'no-cache' });
    if (res.ok) {
      const copy = res.clone();
      e.waitUntil(caches.open(CACHE).then((c) => c.put(key, copy)));
    }
    return res;
  } catch (err) {
    const hit = (await (await caches.open(CACHE)).match(key)) ?? (await caches.match(key, { ignoreSearch: true }));
    if (hit) return hit;
    throw err;
  }
}

/** A file: from any kept version's cache (hashed names never change content), else the network. */
async function asset(req, e) {
  const hit = await caches.match(req);
  if (hit) return hit;
  const res = await fetch(req);
  if (res.ok) {
    const copy = res.clone();
    e.waitUntil(caches.open(CACHE).then((c) => c.put(req, copy)));
  }
  return res;
}

function openWindows() {
  return self.clients.matchAll({ type: 'window', includeUncontrolled: true });
}

async function saveLegacy(ids) {
  await (await caches.open(STATE)).put(LEGACY, new Response(JSON.stringify(ids)));
}

async function loadLegacy() {
  const res = await (await caches.open(STATE)).match(LEGACY);
  const ids = res ? await res.json().catch(() => []) : [];
  return Array.isArray(ids) ? ids : [];
}

/** Deletes older versions' caches once no window open at this version's takeover remains. */
async function prune() {
  const open = new Set((await openWindows()).map((c) => c.id));
  const alive = (await loadLegacy()).filter((id) => open.has(id));
  if (alive.length) return saveLegacy(alive);
  const old = (await caches.keys()).filter((k) => k.startsWith('orientation-') && k !== CACHE);
  await Promise.all(old.map((k) => caches.delete(k)));
}
