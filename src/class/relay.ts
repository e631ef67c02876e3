// The class's connection to its relay: one websocket (Hocuspocus, reconnecting by itself with
// backoff) carrying a room's documents. The presenter's windows attach their session's own stage
// and ink documents, so the relay holds what the projector shows, and read the answers; a
// student's window attaches documents of the class's own, which the class controller copies into
// its session while it follows. The awareness (laser, live stroke) crosses through a bridge: the
// relay provider keeps an awareness of its own, and only what another device said crosses into the
// session's awareness (and, from a presenter's window, only this browser's windows' entries out).
import * as Y from 'yjs';
import * as encoding from 'lib0/encoding';
import { Awareness, applyAwarenessUpdate, encodeAwarenessUpdate, removeAwarenessStates } from 'y-protocols/awareness';
import { HocuspocusProvider, HocuspocusProviderWebsocket, WebSocketStatus } from '@hocuspocus/provider';
import { DOCS, docName, parseCount, presenterToken, studentToken, type CountMessage } from '../shared/class-protocol.js';

/** The connection's state, as the deck shows it. */
export type LinkStatus = 'connecting' | 'connected' | 'offline' | 'refused';

/** A relay provider that never echoes the relay's awareness back; a student's sends none at all (the relay refuses it). */
class RelayProvider extends HocuspocusProvider {
  constructor(
    config: ConstructorParameters<typeof HocuspocusProvider>[0],
    private readonly listenOnly: boolean,
  ) {
    super(config);
  }

  override awarenessUpdateHandler(changes: Record<'added' | 'updated' | 'removed', number[]>, origin: unknown): void {
    if (this.listenOnly || origin === this) return;
    super.awarenessUpdateHandler(changes, origin);
  }
}

/** The awareness fields a presenter's window shows other devices: its laser and its stroke in progress (not its role: a student's deck must not take it for a presenter window of its own). */
const SHARED_FIELDS = ['pointer', 'ink'] as const;

/** An awareness update of `clients` (y-protocols' encoding) carrying only the shared fields of their states. */
function encodeShared(aw: Awareness, clients: readonly number[]): Uint8Array {
  const enc = encoding.createEncoder();
  encoding.writeVarUint(enc, clients.length);
  for (const c of clients) {
    const state = aw.getStates().get(c) as Record<string, unknown> | undefined;
    let shared: Record<string, unknown> | null = null;
    if (state) {
      shared = { class: 'presenter' };
      for (const k of SHARED_FIELDS) if (k in state) shared[k] = state[k];
    }
    encoding.writeVarUint(enc, c);
    encoding.writeVarUint(enc, aw.meta.get(c)?.clock ?? 0);
    encoding.writeVarString(enc, JSON.stringify(shared));
  }
  return encoding.toUint8Array(enc);
}

/** The most awareness updates a second a presenter's window sends the relay. */
export const LASER_RATE = 30;

/** Where the awareness entries that came through the bridge are marked from. */
const BRIDGE = Symbol('class-bridge');

export interface LinkOptions {
  readonly relay: string;
  readonly room: string;
  /** The presenter's secret, or the student's id. */
  readonly who: { readonly role: 'presenter'; readonly secret: string } | { readonly role: 'student'; readonly id: string };
  readonly stage: Y.Doc;
  readonly ink: Y.Doc;
  /** The session's awareness: remote entries cross into it; a presenter's own cross out. */
  readonly awareness: Awareness;
}

export class ClassLink {
  /** The answers (presenter only). */
  readonly answers: Y.Doc | null;
  status: LinkStatus = 'connecting';
  private readonly socket: HocuspocusProviderWebsocket;
  private readonly providers: RelayProvider[] = [];
  private readonly stageProvider: RelayProvider;
  private readonly relayAwareness = new Awareness(new Y.Doc());
  private readonly statusListeners = new Set<(s: LinkStatus) => void>();
  private readonly countListeners = new Set<(c: CountMessage) => void>();
  private readonly syncedListeners = new Set<() => void>();
  private readonly offs: (() => void)[] = [];

  constructor(private readonly o: LinkOptions) {
    const presenter = o.who.role === 'presenter';
    const token = o.who.role === 'presenter' ? presenterToken(o.who.secret) : studentToken(o.who.id);
    this.socket = new HocuspocusProviderWebsocket({ url: o.relay, delay: 500, maxDelay: 10_000, minDelay: 500 });
    this.answers = presenter ? new Y.Doc() : null;
    // The relay provider's awareness has no state of its own (an Awareness starts with `{}`): it
    // only carries the session's entries out (a presenter) and the others' in.
    this.relayAwareness.setLocalState(null);
    const attach = (doc: string, document: Y.Doc, awareness: Awareness | null): RelayProvider => {
      const p = new RelayProvider({ websocketProvider: this.socket, name: docName(o.room, doc), document, token, awareness }, !presenter);
      p.attach();
      this.providers.push(p);
      return p;
    };
    this.stageProvider = attach(DOCS.stage, o.stage, this.relayAwareness);
    attach(DOCS.ink, o.ink, null);
    if (this.answers) attach(DOCS.answers, this.answers, null);
    this.stageProvider.on('stateless', this.onStateless);
    this.stageProvider.on('synced', this.handleSynced);
    this.stageProvider.on('authenticationFailed', this.onRefused);
    this.socket.on('status', this.onStatus);
    this.bridge(presenter);
  }

  /** Whether the stage has been received from the relay since the last connect. */
  get synced(): boolean {
    return this.stageProvider.isSynced;
  }

  /** Sends the relay a stateless message on the stage document (a student's answer or follow state). */
  send(message: string): void {
    this.stageProvider.sendStateless(message);
  }

  onStatusChange(fn: (s: LinkStatus) => void): () => void {
    this.statusListeners.add(fn);
    return () => this.statusListeners.delete(fn);
  }

  /** Presenter: the relay's count of students, as it changes. */
  onCount(fn: (c: CountMessage) => void): () => void {
    this.countListeners.add(fn);
    return () => this.countListeners.delete(fn);
  }

  /** Calls `fn` each time the stage is in sync with the relay (after every connect). */
  onSynced(fn: () => void): () => void {
    this.syncedListeners.add(fn);
    return () => this.syncedListeners.delete(fn);
  }

  private readonly handleSynced = ({ state }: { state: boolean }) => {
    if (state) for (const fn of this.syncedListeners) fn();
  };

  private readonly onStateless = ({ payload }: { payload: string }) => {
    const c = parseCount(payload);
    if (c) for (const fn of this.countListeners) fn(c);
  };

  private readonly onRefused = () => this.setStatus('refused');

  private readonly onStatus = ({ status }: { status: WebSocketStatus }) => {
    if (this.status === 'refused') return;
    this.setStatus(status === WebSocketStatus.Connected ? 'connected' : status === WebSocketStatus.Connecting ? 'connecting' : 'offline');
  };

  private setStatus(s: LinkStatus): void {
    if (s === this.status) return;
    this.status = s;
    for (const fn of this.statusListeners) fn(s);
  }

  /** Remote entries into the session's awareness; a presenter's own windows' entries out to the relay. */
  private bridge(presenter: boolean): void {
    const session = this.o.awareness;
    const relay = this.relayAwareness;
    const fromRelay = ({ added, updated, removed }: Record<'added' | 'updated' | 'removed', number[]>, origin: unknown) => {
      if (origin === BRIDGE) return;
      const changed = [...added, ...updated, ...removed].filter((c) => c !== session.clientID);
      for (const c of added) this.bridged.add(c);
      if (changed.length) applyAwarenessUpdate(session, encodeAwarenessUpdate(relay, changed), BRIDGE);
    };
    relay.on('update', fromRelay);
    this.offs.push(
      () => relay.off('update', fromRelay),
      // A student's class closed: what came from the lecture (a laser left on) goes with it. (A
      // presenter's window took only its own browser's windows from the relay, which stay.)
      () => {
        if (!presenter)
          removeAwarenessStates(
            session,
            [...this.bridged].filter((c) => c !== session.clientID),
            BRIDGE,
          );
      },
    );
    if (!presenter) return;
    // Out at most LASER_RATE times a second (the laser and a live stroke move once a frame): the
    // latest entries of the windows that changed since the last send.
    const pending = new Set<number>();
    let last = 0;
    const flush = () => {
      this.bridgeTimer = 0;
      last = performance.now();
      const changed = [...pending];
      pending.clear();
      if (changed.length) applyAwarenessUpdate(relay, encodeShared(session, changed), BRIDGE);
    };
    const toRelay = ({ added, updated, removed }: Record<'added' | 'updated' | 'removed', number[]>, origin: unknown) => {
      if (origin === BRIDGE) return;
      for (const c of [...added, ...updated, ...removed]) pending.add(c);
      if (!this.bridgeTimer) this.bridgeTimer = window.setTimeout(flush, Math.max(0, 1000 / LASER_RATE - (performance.now() - last)));
    };
    session.on('update', toRelay);
    this.offs.push(() => session.off('update', toRelay));
    // What this browser's windows already say goes out at once.
    for (const c of session.getStates().keys()) pending.add(c);
    flush();
  }

  private bridgeTimer = 0;
  /** Clients whose entries came from the relay into the session's awareness. */
  private readonly bridged = new Set<number>();

  destroy(): void {
    window.clearTimeout(this.bridgeTimer);
    for (const off of this.offs) off();
    this.stageProvider.off('stateless', this.onStateless);
    this.stageProvider.off('synced', this.handleSynced);
    this.stageProvider.off('authenticationFailed', this.onRefused);
    this.socket.off('status', this.onStatus);
    for (const p of this.providers) p.destroy();
    this.socket.destroy();
    this.relayAwareness.destroy();
    this.answers?.destroy();
    this.statusListeners.clear();
    this.countListeners.clear();
    this.syncedListeners.clear();
  }
}
