// The generated service worker run in a VM with fake caches, clients and network: a new version
// keeps an older version's cache while a window open at its takeover remains, serves that
// window's old files from it, and deletes it once that window is gone; the version file is always
// left to the network.
import { describe, expect, it } from 'vitest';
import vm from 'node:vm';
import { serviceWorkerSource } from '../../src/build/offline';

const ORIGIN = 'https://example.org/course/orientation/';

/** A fake worker global: Cache Storage in memory, a list of open windows, a network that serves `served`. */
function workerWorld(served: Record<string, string>) {
  const stores = new Map<string, Map<string, Response>>();
  const key = (r: RequestInfo | URL) => new URL(typeof r === 'string' || r instanceof URL ? r : r.url, ORIGIN).href;
  const cacheOf = (name: string) => {
    if (!stores.has(name)) stores.set(name, new Map());
    const m = stores.get(name)!;
    return {
      match: async (r: RequestInfo) => m.get(key(r))?.clone(),
      put: async (r: RequestInfo, res: Response) => void m.set(key(r), res),
    };
  };
  const windows: { id: string }[] = [];
  const handlers: Record<string, (e: unknown) => void> = {};
  const fetched: string[] = [];
  const self = {
    location: new URL('sw.js', ORIGIN),
    addEventListener: (type: string, h: (e: unknown) => void) => (handlers[type] = h),
    skipWaiting: async () => undefined,
    clients: { matchAll: async () => [...windows], claim: async () => undefined },
  };
  const context = vm.createContext({
    self,
    URL,
    Response,
    JSON,
    Promise,
    Array,
    Set,
    Boolean,
    Error,
    caches: {
      open: async (name: string) => cacheOf(name),
      keys: async () => [...stores.keys()],
      delete: async (name: string) => stores.delete(name),
      match: async (r: RequestInfo) => {
        for (const m of stores.values()) if (m.has(key(r))) return m.get(key(r))!.clone();
        return undefined;
      },
    },
    fetch: async (r: RequestInfo) => {
      const url = key(r);
      fetched.push(url);
      const path = url.slice(ORIGIN.length) || './';
      return path in served ? new Response(served[path]) : new Response('not found', { status: 404 });
    },
  });
  /** Dispatches an event and waits for everything it asked to wait for. */
  async function dispatch(type: string, extra: Record<string, unknown> = {}): Promise<Response | undefined> {
    const waits: Promise<unknown>[] = [];
    let response: Promise<Response> | undefined;
    handlers[type]({ waitUntil: (p: Promise<unknown>) => waits.push(p), respondWith: (p: Promise<Response>) => (response = p), ...extra });
    const res = await response;
    await Promise.all(waits);
    return res;
  }
  return { stores, windows, fetched, context, dispatch };
}

const get = (path: string, mode = 'no-cors') => ({ request: { method: 'GET', mode, url: new URL(path, ORIGIN).href } });

describe('service worker across a deploy', () => {
  it('keeps the old version’s files while a window open at the takeover remains, then deletes them', async () => {
    const world = workerWorld({ './': 'page v2', 'favicon.svg': '<svg/>', 'assets/main-v2.js': 'v2' });
    // Version 1 was installed and a tab ran it: its cache holds its lazily loaded chunk.
    world.stores.set('orientation-v1', new Map([[`${ORIGIN}assets/scene-v1.js`, new Response('scene v1')]]));
    world.windows.push({ id: 'old-tab' });
    vm.runInContext(serviceWorkerSource(['assets/main-v2.js'], 'v2'), world.context);
    await world.dispatch('install');
    expect([...world.stores.get('orientation-v2')!.keys()].sort()).toEqual([ORIGIN, `${ORIGIN}assets/main-v2.js`, `${ORIGIN}favicon.svg`]);
    await world.dispatch('activate');
    expect(world.stores.has('orientation-v1')).toBe(true); // the old tab is still open

    // The old tab loads a chunk of its version, gone from the server: served from the kept cache.
    const res = await world.dispatch('fetch', get('assets/scene-v1.js'));
    expect(await res!.text()).toBe('scene v1');

    // A new tab navigates: it gets the network's page, revalidated.
    world.windows.push({ id: 'new-tab' });
    expect(await (await world.dispatch('fetch', get('./', 'navigate')))!.text()).toBe('page v2');
    expect(world.stores.has('orientation-v1')).toBe(true);

    // The old tab reloads (a new window id) and checks the deck's version: old files go.
    world.windows.splice(0, 1, { id: 'old-tab-reloaded' });
    expect(await world.dispatch('fetch', get('version.json', 'cors'))).toBeUndefined();
    expect(world.stores.has('orientation-v1')).toBe(false);
    expect(world.stores.has('orientation-v2')).toBe(true);
  });

  it('leaves the version file to the network: never precached, answered from a cache or stored', async () => {
    const world = workerWorld({ './': 'page', 'favicon.svg': '', 'assets/main-v2.js': '', 'version.json': '{"version":"v2"}' });
    vm.runInContext(serviceWorkerSource(['assets/main-v2.js'], 'v2'), world.context);
    await world.dispatch('install');
    expect(world.stores.get('orientation-v2')!.has(`${ORIGIN}version.json`)).toBe(false);
    // Even a copy in a kept cache is not served: the worker does not answer at all.
    world.stores.set('orientation-v1', new Map([[`${ORIGIN}version.json`, new Response('{"version":"v1"}')]]));
    world.fetched.length = 0;
    for (const q of ['version.json', 'version.json?t=1']) expect(await world.dispatch('fetch', get(q, 'cors'))).toBeUndefined();
    expect(world.fetched).toEqual([]); // the browser fetches it, as the page asked (no-store)
    expect(world.stores.get('orientation-v2')!.has(`${ORIGIN}version.json`)).toBe(false);
    // Other files are still answered (from the cache).
    expect(await (await world.dispatch('fetch', get('assets/main-v2.js')))!.text()).toBe('');
  });

  it('serves the cached page when the network is down', async () => {
    const world = workerWorld({ './': 'page v2', 'favicon.svg': '', 'assets/main-v2.js': '' });
    vm.runInContext(serviceWorkerSource(['assets/main-v2.js'], 'v2'), world.context);
    await world.dispatch('install');
    world.context.fetch = async () => {
      throw new TypeError('Failed to fetch');
    };
    expect(await (await world.dispatch('fetch', get('./?presenter', 'navigate')))!.text()).toBe('page v2');
  });
});
