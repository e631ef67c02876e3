// Sync controller: the audience window and the presenter window follow each other, both ways,
// over a BroadcastChannel named after the deck's path.
//
// Messages (every one carries `from`, the sending window's random id):
//   state    {index, step, stamp}  where the deck is; sent after local moves (one per frame)
//   hello    {}                    a presenter window opened (again every HEARTBEAT_MS while open)
//   bye      {}                    that presenter window is closing
//   snapshot {index, src}          audience → presenter: a JPEG of the live scene on slide `index`
//   tool     {topic, body}         a hall tool's message (ink, pointer, …): see send/listen
//
// Two small pieces make concurrent windows safe; other shared state (ink strokes, …) can use them:
// - `LastWriterWins` orders changes by a stamp {t, from}: t is a hybrid logical clock (wall-clock
//   ms, but always past every stamp this window has seen), ties broken by window id. Every window
//   applies a change only if it is newer than all it has seen, so all windows converge on the
//   last writer's value, however messages cross.
// - `Coalescer` keeps only the latest of the values pushed before the next frame: a burst of
//   messages (a key held down, a backlog) becomes one change, not slides flipping by for seconds.
// A new window has seen no stamp, so it takes the first state it is told (a presenter's hello is
// answered with the audience's state); a window that reloads stamps its own state afresh, which
// wins, as the newest move does.
import type { Deck } from './deck';
import type { Action } from './actions';

/** Orders one change among windows: `t` (ms, hybrid logical clock), then `from` (window id). */
export interface Stamp {
  readonly t: number;
  readonly from: string;
}

/** A stamp from another window more than this far ahead of our clock is not believed. */
const MAX_CLOCK_SKEW_MS = 60_000;

/** True if `s` is a well-formed stamp (a message from a same-origin page can hold anything). */
export function isStamp(s: unknown): s is Stamp {
  const x = s as Stamp;
  return (
    typeof s === 'object' &&
    s !== null &&
    Number.isFinite(x.t) &&
    x.t >= 0 &&
    x.t <= Date.now() + MAX_CLOCK_SKEW_MS &&
    typeof x.from === 'string' &&
    x.from.length <= 64
  );
}

/** True if `a` orders after `b` (anything orders after nothing). */
export function isNewer(a: Stamp, b: Stamp | null): boolean {
  return !b || a.t > b.t || (a.t === b.t && a.from > b.from);
}

/** Last-writer-wins ordering of one shared value among windows. */
export class LastWriterWins {
  private newest: Stamp | null = null;

  constructor(private readonly id: string) {}

  /** The stamp of the change in effect (null before any). */
  get current(): Stamp | null {
    return this.newest;
  }

  /** Stamps a local change: later than every stamp seen here. */
  stamp(): Stamp {
    this.newest = { t: Math.max(Date.now(), (this.newest?.t ?? 0) + 1), from: this.id };
    return this.newest;
  }

  /** True (and remembered) if a remote change stamped `s` is the newest seen: apply it. False: drop it. */
  accept(s: unknown): boolean {
    if (!isStamp(s) || !isNewer(s, this.newest)) return false;
    this.newest = s;
    return true;
  }

  /** True while `s` is still the change in effect (nothing newer arrived or happened since). */
  isCurrent(s: Stamp): boolean {
    return this.newest === s;
  }
}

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
  | { type: 'state'; index: number; step: number; stamp: Stamp; from: string }
  | { type: 'hello'; from: string }
  | { type: 'bye'; from: string }
  | { type: 'snapshot'; index: number; src: string; from: string }
  | { type: 'tool'; topic: string; body: unknown; from: string };

/** A tool's (ink, pointer, QR) handler for the messages of its topic. */
export type ToolListener = (body: unknown) => void;

export type Role = 'audience' | 'presenter';

/** A presenter says hello this often while open; the audience forgets one silent for PRESENTER_TIMEOUT_MS. */
const HEARTBEAT_MS = 10_000;
const PRESENTER_TIMEOUT_MS = 35_000;
/** Longest scene picture accepted (a data URL; the audience's are about 50–150 KB). */
export const MAX_SNAPSHOT_CHARS = 600_000;

interface RemoteState {
  index: number;
  step: number;
  stamp: Stamp;
}

export class SyncController {
  private readonly channel: BroadcastChannel | null;
  private readonly id = Math.random().toString(36).slice(2);
  private readonly position = new LastWriterWins(this.id);
  private readonly incoming = new Coalescer<RemoteState>((s) => this.apply(s));
  private readonly outgoing = new Coalescer<Stamp>((s) => this.position.isCurrent(s) && this.post(this.stateMessage(s)));
  /** Audience: presenter windows by id, with when each last said hello. */
  private readonly presenters = new Map<string, number>();
  private readonly off: () => void;
  private heartbeat = 0;
  private readonly onMessage = (e: MessageEvent<Message>) => this.receive(e.data);
  private readonly onPageHide = () => this.post({ type: 'bye', from: this.id });
  private readonly tools = new Map<string, Set<ToolListener>>();
  private readonly presenterListeners = new Set<() => void>();
  private readonly snapshotListeners = new Set<(index: number, src: string) => void>();

  constructor(
    private readonly deck: Deck,
    private readonly role: Role,
  ) {
    this.channel = typeof BroadcastChannel === 'function' ? new BroadcastChannel(`orientation:${location.pathname}`) : null;
    this.channel?.addEventListener('message', this.onMessage);
    this.off = deck.onChange((c) => {
      if (c.source !== 'remote') this.outgoing.push(this.position.stamp());
    });
    if (role === 'presenter') {
      this.post({ type: 'hello', from: this.id });
      this.heartbeat = window.setInterval(() => this.post({ type: 'hello', from: this.id }), HEARTBEAT_MS);
      window.addEventListener('pagehide', this.onPageHide);
    } else this.post(this.stateMessage(this.position.stamp()));
  }

  /** Audience: calls `fn` when a presenter window connects (it wants scene pictures, and to know which tools are on); returns the unsubscribe. */
  onPresenter(fn: () => void): () => void {
    this.presenterListeners.add(fn);
    return () => this.presenterListeners.delete(fn);
  }

  /** Presenter: calls `fn(index, src)` when a picture of the live scene on slide `index` arrives; returns the unsubscribe. */
  onSnapshot(fn: (index: number, src: string) => void): () => void {
    this.snapshotListeners.add(fn);
    return () => this.snapshotListeners.delete(fn);
  }

  /** True while a presenter window is open and connected to this audience window. */
  get presenterConnected(): boolean {
    const now = Date.now();
    for (const [id, seen] of this.presenters) if (now - seen > PRESENTER_TIMEOUT_MS) this.presenters.delete(id);
    return this.presenters.size > 0;
  }

  /** Sends the presenter a picture of the live scene on slide `index`. */
  postSnapshot(index: number, src: string): void {
    if (src.length <= MAX_SNAPSHOT_CHARS) this.post({ type: 'snapshot', index, src, from: this.id });
  }

  /** Sends a tool's message (`topic`: 'ink', 'pointer', …) to the other windows of this deck. */
  send(topic: string, body: unknown): void {
    this.post({ type: 'tool', topic, body, from: this.id });
  }

  /** Calls `fn` with every message another window sends on `topic`; returns the unsubscribe. */
  listen(topic: string, fn: ToolListener): () => void {
    const set = this.tools.get(topic) ?? new Set<ToolListener>();
    this.tools.set(topic, set.add(fn));
    return () => set.delete(fn);
  }

  private stateMessage(stamp: Stamp): Message {
    return { type: 'state', index: this.deck.state.index, step: this.deck.state.step, stamp, from: this.id };
  }

  private post(m: Message): void {
    this.channel?.postMessage(m);
  }

  private receive(m: Message): void {
    if (!m || typeof m !== 'object' || typeof m.from !== 'string' || m.from === this.id) return;
    if (m.type === 'hello') this.hello(m.from);
    else if (m.type === 'bye') this.presenters.delete(m.from);
    else if (m.type === 'snapshot') this.snapshot(m);
    else if (m.type === 'tool') this.tools.get(m.topic)?.forEach((fn) => fn(m.body));
    else if (m.type === 'state' && Number.isInteger(m.index) && Number.isInteger(m.step) && this.position.accept(m.stamp))
      this.incoming.push({ index: m.index, step: m.step, stamp: m.stamp });
  }

  /** Audience: a presenter (re)connects; a new one is told where the deck is, with the stamp of that state. */
  private hello(from: string): void {
    if (this.role !== 'audience') return;
    const known = this.presenters.has(from);
    this.presenters.set(from, Date.now());
    if (known) return;
    this.post(this.stateMessage(this.position.current ?? this.position.stamp()));
    for (const fn of this.presenterListeners) fn();
  }

  /** Presenter: a picture for a slide of this deck, of a bounded size; anything else is ignored. */
  private snapshot(m: { index: number; src: string }): void {
    if (this.role !== 'presenter' || !Number.isInteger(m.index) || m.index < 0 || m.index >= this.deck.count) return;
    if (typeof m.src === 'string' && m.src.length <= MAX_SNAPSHOT_CHARS && m.src.startsWith('data:image/'))
      for (const fn of this.snapshotListeners) fn(m.index, m.src);
  }

  /** Shows a remote state unless something newer (a local move) has happened since it arrived. */
  private apply(s: RemoteState): void {
    if (this.position.isCurrent(s.stamp)) this.deck.show({ index: s.index, step: s.step }, 'remote');
  }

  destroy(): void {
    this.off();
    this.incoming.cancel();
    this.outgoing.cancel();
    window.clearInterval(this.heartbeat);
    window.removeEventListener('pagehide', this.onPageHide);
    if (this.role === 'presenter') this.onPageHide();
    this.channel?.removeEventListener('message', this.onMessage);
    this.channel?.close();
    this.tools.clear();
    this.presenterListeners.clear();
    this.snapshotListeners.clear();
  }
}

/** Opens (or focuses) the presenter window for this deck. */
export function openPresenter(): Window | null {
  const url = `${location.pathname}?presenter${location.hash}`;
  return window.open(url, 'orientation-presenter', 'popup,width=1280,height=800');
}

/** The audience window's S: opens the presenter window. */
export function presenterAction(): Action {
  return {
    name: 'presenter',
    keys: ['s', 'S'],
    keyLabel: 'S',
    label: '발표자 창',
    help: '발표자 창 열기',
    icon: '<rect x="2" y="3" width="16" height="10" rx="1"/><path d="M10 13v4M6 17h8"/>',
    run: () => void openPresenter(),
  };
}
