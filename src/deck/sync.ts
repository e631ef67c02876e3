// Sync controller: the audience window and the presenter window follow each other, both ways,
// over a BroadcastChannel. A window that (re)loads says hello and is told where the deck is.
import type { Deck } from './deck';

type Message =
  | { type: 'state'; index: number; step: number; from: string }
  | { type: 'hello'; from: string }
  | { type: 'snapshot'; index: number; src: string; from: string }
  | { type: 'tool'; topic: string; body: unknown; from: string };

/** A tool's (ink, pointer, QR) handler for the messages of its topic. */
export type ToolListener = (body: unknown) => void;

export type Role = 'audience' | 'presenter';

export class SyncController {
  private readonly channel: BroadcastChannel | null;
  private readonly id = Math.random().toString(36).slice(2);
  private readonly off: () => void;
  private readonly onMessage = (e: MessageEvent<Message>) => this.receive(e.data);
  private presenterSeen = false;
  private readonly tools = new Map<string, Set<ToolListener>>();
  /** Audience: a presenter window said hello (so it wants scene snapshots). */
  onPresenter: (() => void) | null = null;
  /** Presenter: a picture of the live scene on slide `index` arrived. */
  onSnapshot: ((index: number, src: string) => void) | null = null;

  constructor(
    private readonly deck: Deck,
    private readonly role: Role,
  ) {
    this.channel = typeof BroadcastChannel === 'function' ? new BroadcastChannel(`orientation:${location.pathname}`) : null;
    this.channel?.addEventListener('message', this.onMessage);
    this.off = deck.onChange((c) => {
      if (c.source !== 'remote') this.post(this.stateMessage());
    });
    this.post(role === 'presenter' ? { type: 'hello', from: this.id } : this.stateMessage());
  }

  /** True once a presenter window has connected to this audience window. */
  get presenterConnected(): boolean {
    return this.presenterSeen;
  }

  /** Sends the presenter a picture of the live scene on slide `index`. */
  postSnapshot(index: number, src: string): void {
    this.post({ type: 'snapshot', index, src, from: this.id });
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

  private stateMessage(): Message {
    return { type: 'state', index: this.deck.state.index, step: this.deck.state.step, from: this.id };
  }

  private post(m: Message): void {
    this.channel?.postMessage(m);
  }

  private receive(m: Message): void {
    if (!m || typeof m !== 'object' || m.from === this.id) return;
    if (m.type === 'hello') {
      if (this.role !== 'audience') return;
      this.presenterSeen = true;
      this.post(this.stateMessage());
      this.onPresenter?.();
    } else if (m.type === 'snapshot') {
      if (this.role === 'presenter' && Number.isInteger(m.index) && typeof m.src === 'string' && m.src.startsWith('data:image/'))
        this.onSnapshot?.(m.index, m.src);
    } else if (m.type === 'tool') {
      this.tools.get(m.topic)?.forEach((fn) => fn(m.body));
    } else if (m.type === 'state' && Number.isInteger(m.index) && Number.isInteger(m.step)) {
      this.deck.show({ index: m.index, step: m.step }, 'remote');
    }
  }

  destroy(): void {
    this.off();
    this.channel?.removeEventListener('message', this.onMessage);
    this.channel?.close();
    this.tools.clear();
  }
}

/** Opens (or focuses) the presenter window for this deck. */
export function openPresenter(): Window | null {
  const url = `${location.pathname}?presenter${location.hash}`;
  return window.open(url, 'orientation-presenter', 'popup,width=1280,height=800');
}
