// Sync controller: the windows of this deck in this browser (the audience window, the presenter
// window, a second audience window) share one lecture over a BroadcastChannel named after the
// deck's path. What they share is state, in the session's Yjs documents (./session.ts: position,
// focus, black screen, ink, awareness), loaded in a chunk of its own once the page has loaded and
// is idle, so the first slide never waits for it; the controller passes the session its messages
// (those that come before it is loaded wait for it, a bounded few: the session's greeting fetches
// anything missed).
// Besides, plain messages for what is not state: scene pictures for the presenter (`snapshot`) and
// hall tools' requests (`tool`: QR, focus toggles).
import type { Deck } from './deck';
import type { Action } from './actions';
import type { HashController } from './hash';
import type { Session } from './session';
import type { YMessage } from '../shared/provider';
import { whenIdle } from './idle';
import { tr } from '../i18n/text';

/** Delivers the latest pushed value once per animation frame (or after `fallbackMs` where frames stop, e.g. a hidden tab). */
export class Coalescer<T> {
  private pending: { value: T } | null = null;
  private frame = 0;
  private timer = 0;

  constructor(
    private readonly deliver: (value: T) => void,
    private readonly fallbackMs = 100,
  ) {}

  push(value: T): void {
    this.pending = { value };
    if (this.frame) return;
    this.frame = requestAnimationFrame(this.flush);
    this.timer = window.setTimeout(this.flush, this.fallbackMs);
  }

  readonly flush = (): void => {
    cancelAnimationFrame(this.frame);
    window.clearTimeout(this.timer);
    this.frame = 0;
    const p = this.pending;
    this.pending = null;
    if (p) this.deliver(p.value);
  };

  cancel(): void {
    this.pending = null;
    this.flush();
  }
}

type Message =
  | YMessage
  | { type: 'snapshot'; index: number; src: string; panel?: string; from: string }
  | { type: 'tool'; topic: string; body: unknown; from: string };

/** A tool's (QR, focus) handler for the messages of its topic. */
export type ToolListener = (body: unknown) => void;

export type Role = 'audience' | 'presenter';

/** Longest scene picture accepted (a data URL; the audience's are about 50–150 KB). */
export const MAX_SNAPSHOT_CHARS = 600_000;
/** Longest copy of a scene panel accepted (HTML with its own picture; KaTeX readouts are 10–100 KB). */
export const MAX_PANEL_CHARS = 1_000_000;
/** Session messages kept while the session loads (a window's greeting is a handful). */
const MAX_WAITING = 256;

export class SyncController {
  /** The session, once loaded (null before, and after destroy). */
  session: Session | null = null;
  /** Resolves with the session once it is loaded. */
  readonly ready: Promise<Session>;
  private readonly id = Math.random().toString(36).slice(2);
  private readonly channel: BroadcastChannel | null;
  private waiting: unknown[] | null = [];
  private destroyed = false;
  private readonly onMessage = (e: MessageEvent<Message>) => this.receive(e.data);
  private readonly onPageHide = () => this.session?.leave();
  private readonly tools = new Map<string, Set<ToolListener>>();
  private readonly presenterListeners = new Set<() => void>();
  private readonly snapshotListeners = new Set<(index: number, src: string, panel: string | null) => void>();

  constructor(
    private readonly deck: Deck,
    private readonly role: Role,
    /** Audience: the URL, whose scene state travels with the position. */
    hash: HashController | null = null,
    /** Names this lecture apart from the deck's own (a student's class: `:class:<room>`), for its channel and stored ink. */
    scope = '',
  ) {
    this.channel = typeof BroadcastChannel === 'function' ? new BroadcastChannel(`orientation:${location.pathname}${scope}`) : null;
    this.channel?.addEventListener('message', this.onMessage);
    window.addEventListener('pagehide', this.onPageHide);
    this.ready = new Promise<Session>((resolve) => {
      // Its chunk may fail to load (offline before the worker has it, a blip): tried again when the
      // network returns, or in half a minute.
      this.attempt = () => {
        window.clearTimeout(this.retryTimer);
        window.removeEventListener('online', this.attempt);
        if (this.destroyed || this.session) return;
        import('./session').then(({ Session }) => {
          if (this.destroyed) return;
          const session = new Session(
            deck,
            role,
            hash,
            { post: (m) => this.post(m) },
            () => this.presenterListeners.forEach((fn) => fn()),
            scope,
          );
          this.session = session;
          for (const m of this.waiting ?? []) session.provider.receive(m);
          this.waiting = null;
          resolve(session);
        }, this.retryOnline);
      };
      void afterLoad().then(this.attempt);
    });
  }

  /** Loads the session (again, after a failed load). */
  private attempt: () => void = () => undefined;
  private retryTimer = 0;
  private readonly retryOnline = () => {
    window.addEventListener('online', this.attempt, { once: true });
    this.retryTimer = window.setTimeout(this.attempt, 30_000);
  };

  /**
   * Runs `fn` with the session once it is loaded (at once if it is); the returned function undoes
   * it (calls what `fn` returned), or keeps `fn` from running if the session is not there yet.
   */
  withSession(fn: (s: Session) => (() => void) | void): () => void {
    let undo: (() => void) | void;
    let off = false;
    if (this.session) undo = fn(this.session);
    else
      void this.ready.then((s) => {
        if (!off) undo = fn(s);
      });
    return () => {
      off = true;
      undo?.();
    };
  }

  /** Audience: calls `fn` when a presenter window connects (it wants scene pictures, and to know which tools are on); returns the unsubscribe. */
  onPresenter(fn: () => void): () => void {
    this.presenterListeners.add(fn);
    return () => this.presenterListeners.delete(fn);
  }

  /** Presenter: calls `fn(index, src)` when a picture of the live scene on slide `index` arrives; returns the unsubscribe. */
  onSnapshot(fn: (index: number, src: string, panel: string | null) => void): () => void {
    this.snapshotListeners.add(fn);
    return () => this.snapshotListeners.delete(fn);
  }

  /** True while a presenter window of this deck is open. */
  get presenterConnected(): boolean {
    return (this.session?.presenterCount ?? 0) > 0;
  }

  /** Sends the presenter a picture of the live scene on slide `index`. */
  postSnapshot(index: number, src: string, panel: string | null = null): void {
    if (src.length > MAX_SNAPSHOT_CHARS) return;
    this.post({ type: 'snapshot', index, src, ...(panel && panel.length <= MAX_PANEL_CHARS ? { panel } : {}), from: this.id });
  }

  /** Sends a tool's message (`topic`: 'qr', 'focus', …) to the other windows of this deck. */
  send(topic: string, body: unknown): void {
    this.post({ type: 'tool', topic, body, from: this.id });
  }

  /** Calls `fn` with every message another window sends on `topic`; returns the unsubscribe. */
  listen(topic: string, fn: ToolListener): () => void {
    const set = this.tools.get(topic) ?? new Set<ToolListener>();
    this.tools.set(topic, set.add(fn));
    return () => set.delete(fn);
  }

  private post(m: Message): void {
    this.channel?.postMessage(m);
  }

  private receive(m: Message): void {
    if (!m || typeof m !== 'object') return;
    if ('y' in m) {
      if (this.session) this.session.provider.receive(m);
      else if (this.waiting && this.waiting.length < MAX_WAITING) this.waiting.push(m);
      return;
    }
    if (typeof m.from !== 'string' || m.from === this.id) return;
    if (m.type === 'snapshot') this.snapshot(m);
    else if (m.type === 'tool' && typeof m.topic === 'string') this.tools.get(m.topic)?.forEach((fn) => fn(m.body));
  }

  /** Presenter: a picture for a slide of this deck, of a bounded size; anything else is ignored. */
  private snapshot(m: { index: number; src: string; panel?: unknown }): void {
    if (this.role !== 'presenter' || !Number.isInteger(m.index) || m.index < 0 || m.index >= this.deck.count) return;
    const panel = typeof m.panel === 'string' && m.panel.length <= MAX_PANEL_CHARS ? m.panel : null;
    if (typeof m.src === 'string' && m.src.length <= MAX_SNAPSHOT_CHARS && m.src.startsWith('data:image/'))
      for (const fn of this.snapshotListeners) fn(m.index, m.src, panel);
  }

  destroy(): void {
    this.destroyed = true;
    window.removeEventListener('pagehide', this.onPageHide);
    window.removeEventListener('online', this.attempt);
    window.clearTimeout(this.retryTimer);
    this.session?.destroy();
    this.session = null;
    this.waiting = null;
    this.channel?.removeEventListener('message', this.onMessage);
    this.channel?.close();
    this.tools.clear();
    this.presenterListeners.clear();
    this.snapshotListeners.clear();
  }
}

/** Once the page has loaded and the browser is idle (at most a second more). */
async function afterLoad(): Promise<void> {
  if (document.readyState !== 'complete') await new Promise((r) => window.addEventListener('load', r, { once: true }));
  await whenIdle({ timeout: 1000 });
}

/** Opens (or focuses) the presenter window for this deck. */
export function openPresenter(): Window | null {
  // The class relay's address comes along: the presenter window can open the class too.
  const relay = new URLSearchParams(location.search).get('relay');
  const url = `${location.pathname}?presenter${relay ? `&relay=${encodeURIComponent(relay)}` : ''}${location.hash}`;
  return window.open(url, 'orientation-presenter', 'popup,width=1280,height=800');
}

/** The audience window's S: opens the presenter window. */
export function presenterAction(): Action {
  return {
    name: 'presenter',
    keys: ['s', 'S'],
    keyLabel: 'S',
    label: tr('발표자 창', 'Presenter window'),
    help: tr('발표자 창 열기', 'Open the presenter window'),
    icon: '<rect x="2" y="3" width="16" height="10" rx="1"/><path d="M10 13v4M6 17h8"/>',
    run: () => void openPresenter(),
  };
}
