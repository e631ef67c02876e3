// Window provider: keeps Yjs documents and one awareness the same in every window that shares a
// message port (the deck's BroadcastChannel; the class relay of another device uses the same
// documents through its own provider). Only Yjs's own encodings cross: state vectors and updates
// (y-protocols' sync idea, without its framing) and awareness updates.
//
// Handshake: a window that starts posts each document's state vector (`sv`); a window that hears
// one answers that window alone with what it lacks (`state`) and, the first time it hears that
// window, with its own state vector, so both end up with everything. After that every local update
// is posted as it happens (`update`).
// Limits: an update over MAX_UPDATE_BYTES, or an awareness update over MAX_AWARENESS_BYTES, is
// refused unread, so no message can hold a window for long. A larger state (a whole lecture's ink)
// crosses only as a `state` that this window asked for (MAX_STATE_BYTES); a local update too large
// to post (an import) asks the others (`ask`) to fetch it that way. A message that does not decode
// is refused whole (Yjs applies an update all or nothing).
import * as Y from 'yjs';
import { Awareness, applyAwarenessUpdate, encodeAwarenessUpdate, removeAwarenessStates } from 'y-protocols/awareness';

/** The largest update another window may post unasked (a stroke of the longest kind is 24 KB). */
export const MAX_UPDATE_BYTES = 512 * 1024;
/** The largest state taken in answer to this window's own request. */
export const MAX_STATE_BYTES = 64 * 1024 * 1024;
/** How long an answer to this window's request is awaited. */
const ANSWER_WAIT_MS = 10_000;
/** The largest awareness update taken (a live stroke of the longest kind is about 60 KB). */
export const MAX_AWARENESS_BYTES = 256 * 1024;
/** The most windows greeted back (a page inventing senders gets no more answers than this). */
const MAX_PEERS = 64;
/** A window that hears nobody for this long after starting is alone. */
const JOIN_WAIT_MS = 800;

/** What crosses the port. `doc` names one of the provider's documents. */
export type YMessage =
  | { readonly y: 'sv' | 'update'; readonly from: string; readonly doc: string; readonly data: Uint8Array }
  | { readonly y: 'state'; readonly from: string; readonly to: string; readonly doc: string; readonly data: Uint8Array }
  | { readonly y: 'awareness'; readonly from: string; readonly data: Uint8Array }
  | { readonly y: 'ask'; readonly from: string; readonly data: Uint8Array };

/** The port the provider talks over: post to every other window, and hear theirs. */
export interface Port {
  post(m: YMessage): void;
}

export class WindowProvider {
  readonly id = Math.random().toString(36).slice(2);
  readonly awareness: Awareness;
  /** Resolves true once another window has answered, false when none did within JOIN_WAIT_MS. */
  readonly joined: Promise<boolean>;
  /** Messages refused (too large, malformed), and the longest a refusal took (ms): for the tests. */
  refused = 0;
  slowestRefusal = 0;
  private readonly heard = new Set<string>();
  /** Until when an answer (`state`) to this window's own state vectors is taken. */
  private asking = 0;
  private answered: ((v: boolean) => void) | null = null;
  private readonly joinTimer: ReturnType<typeof setTimeout>;
  private readonly offs: (() => void)[] = [];

  constructor(
    private readonly port: Port,
    private readonly docs: Readonly<Record<string, Y.Doc>>,
    /** The document whose client id names this window in the awareness. */
    awarenessDoc: Y.Doc,
  ) {
    this.awareness = new Awareness(awarenessDoc);
    this.joined = new Promise((resolve) => (this.answered = resolve));
    this.joinTimer = setTimeout(() => this.settle(false), JOIN_WAIT_MS);
    for (const [name, doc] of Object.entries(docs)) {
      const onUpdate = (update: Uint8Array, origin: unknown) => {
        if (origin === this) return;
        if (update.byteLength <= MAX_UPDATE_BYTES) this.port.post({ y: 'update', from: this.id, doc: name, data: update });
        else this.port.post({ y: 'ask', from: this.id, data: new Uint8Array(0) });
      };
      doc.on('update', onUpdate);
      this.offs.push(() => doc.off('update', onUpdate));
    }
    const onAwareness = ({ added, updated, removed }: Record<'added' | 'updated' | 'removed', number[]>, origin: unknown) => {
      if (origin === this) return;
      const changed = [...added, ...updated, ...removed];
      this.port.post({ y: 'awareness', from: this.id, data: encodeAwarenessUpdate(this.awareness, changed) });
    };
    this.awareness.on('update', onAwareness);
    this.offs.push(() => this.awareness.off('update', onAwareness));
    this.greet();
  }

  /** Takes a message from another window; false when it is not a provider message. */
  receive(m: unknown): boolean {
    const start = performance.now();
    const before = this.refused;
    const mine = this.handle(m);
    if (this.refused !== before) this.slowestRefusal = Math.max(this.slowestRefusal, performance.now() - start);
    return mine;
  }

  private handle(m: unknown): boolean {
    const msg = m as YMessage;
    if (!m || typeof m !== 'object' || typeof msg.y !== 'string') return false;
    if (typeof msg.from !== 'string' || msg.from === this.id || msg.from.length > 64 || !(msg.data instanceof Uint8Array)) {
      this.refused++;
      return true;
    }
    if (!this.heard.has(msg.from) && this.heard.size < MAX_PEERS) {
      this.heard.add(msg.from);
      this.greet(); // a window we had not heard: it gets our state vectors (and our awareness) too
    }
    if (msg.y === 'awareness') {
      if (msg.data.byteLength > MAX_AWARENESS_BYTES || !this.attempt(() => applyAwarenessUpdate(this.awareness, msg.data, this)))
        this.refused++;
      return true;
    }
    if (msg.y === 'ask') {
      this.greet(); // another window has more than it may post: we fetch it as a state
      return true;
    }
    if (msg.y === 'state' && msg.to !== this.id) return true; // an answer to another window
    const doc = Object.hasOwn(this.docs, msg.doc) ? this.docs[msg.doc] : null;
    const limit = msg.y === 'state' ? MAX_STATE_BYTES : MAX_UPDATE_BYTES;
    if (!doc || msg.data.byteLength > limit || (msg.y === 'state' && Date.now() > this.asking)) {
      this.refused++;
      return true;
    }
    if (msg.y === 'sv') {
      const ok = this.attempt(() =>
        this.port.post({ y: 'state', from: this.id, to: msg.from, doc: msg.doc, data: Y.encodeStateAsUpdate(doc, msg.data) }),
      );
      if (!ok) this.refused++;
    } else if (msg.y === 'update' || msg.y === 'state') {
      if (this.attempt(() => Y.applyUpdate(doc, msg.data, this))) this.settle(true);
      else this.refused++;
    } else this.refused++;
    return true;
  }

  /** Says goodbye: this window's awareness (live stroke, laser) goes from the others at once. */
  leave(): void {
    removeAwarenessStates(this.awareness, [this.awareness.clientID], 'leave');
  }

  private greet(): void {
    this.asking = Date.now() + ANSWER_WAIT_MS;
    for (const [name, doc] of Object.entries(this.docs))
      this.port.post({ y: 'sv', from: this.id, doc: name, data: Y.encodeStateVector(doc) });
    const local = this.awareness.getLocalState();
    if (local) this.port.post({ y: 'awareness', from: this.id, data: encodeAwarenessUpdate(this.awareness, [this.awareness.clientID]) });
  }

  private settle(joined: boolean): void {
    clearTimeout(this.joinTimer);
    this.answered?.(joined);
    this.answered = null;
  }

  /** Runs `fn`; false if it threw (a malformed update from another window must not stop this one). */
  private attempt(fn: () => void): boolean {
    try {
      fn();
      return true;
    } catch {
      return false;
    }
  }

  destroy(): void {
    this.leave();
    this.settle(false);
    for (const off of this.offs) off();
    this.awareness.destroy();
  }
}
