// Session: the shared state of the windows of this deck in this browser, as Yjs documents. Loaded
// by the sync controller (./sync.ts) right after the deck starts, in a chunk of its own, so the
// first slide never waits for Yjs. It holds:
// - the stage document: where the lecture is (slide by id, step, the slide's scene state), the
//   focused scene and the black screen (src/shared/stage.ts). It lives while a window is open.
// - the ink document: every slide's strokes (./ink/doc.ts), kept in IndexedDB too (y-indexeddb).
// - the awareness: each window's role, version and opening time, its stroke in progress and its
//   laser pointer; a window's entry goes when it closes.
// All three are kept the same in every window by the window provider (src/shared/provider.ts).
//
// A window that starts shows the slide of its own URL, then listens: if another window answers,
// it takes the lecture's position from the document and writes nothing of its own (a late window
// never moves the others); if none does, or none that opened before it, it is the first and writes
// its position. From then on every local move is written (at most once a frame) and every other
// window's followed (once a frame, so a burst of moves is one jump) — unless the writer runs
// another version of the deck, which is said once, with the reload that brings this window to it.
import * as Y from 'yjs';
import { IndexeddbPersistence } from 'y-indexeddb';
import type { Deck } from './deck';
import type { HashController } from './hash';
import { Coalescer, type Role } from './sync';
import { raiseNotice } from './notice';
import { DECK_VERSION } from './deck-version';
import { InkDoc } from './ink/doc';
import { WindowProvider, type Port } from '../shared/provider';
import { parsePosition, STAGE, type Position } from '../shared/stage';
import { tr } from '../i18n/text';

/** What each window says of itself in the awareness (tools add their own fields: `ink`, `pointer`). */
export interface WindowState {
  readonly role: Role;
  readonly v: string;
  /** When the window opened (epoch ms): of windows that start together, the first says where the lecture is. */
  readonly opened: number;
}

export class Session {
  readonly stageDoc = new Y.Doc();
  readonly inkDoc = new Y.Doc();
  readonly stage: Y.Map<unknown> = this.stageDoc.getMap('stage');
  readonly provider: WindowProvider;
  readonly ink: InkDoc;
  /** Resolves once the stored ink is in the ink document (at once where IndexedDB is missing). */
  readonly stored: Promise<void>;
  private readonly store: IndexeddbPersistence | null;
  private readonly incoming = new Coalescer<null>(() => this.follow());
  private readonly outgoing = new Coalescer<null>(() => this.write());
  /** True once this window may write its position: it found the lecture, or was the first. */
  private joined = false;
  private warnedVersion = false;
  private readonly presenters = new Set<number>();
  private readonly offs: (() => void)[] = [];
  private readonly storageFull = new Set<() => void>();

  constructor(
    private readonly deck: Deck,
    private readonly role: Role,
    /** Audience: the URL, whose scene state travels with the position. */
    private readonly hash: HashController | null,
    port: Port,
    /** Called when a presenter window of this version appears. */
    private readonly onPresenter: () => void,
    /** Names this lecture apart (a student's class), for the stored ink. */
    scope = '',
  ) {
    this.provider = new WindowProvider(port, { stage: this.stageDoc, ink: this.inkDoc }, this.stageDoc);
    const awareness = this.provider.awareness;
    awareness.setLocalState({ role, v: DECK_VERSION, opened: performance.timeOrigin } satisfies WindowState);
    this.ink = new InkDoc(this.inkDoc);
    this.store =
      typeof indexedDB === 'object' ? new IndexeddbPersistence(`orientation-ink:${location.pathname}${scope}`, this.inkDoc) : null;
    this.stored = this.store ? this.store.whenSynced.then(() => this.watchStore()) : Promise.resolve();
    const onAwareness = () => this.watchPresenters();
    awareness.on('change', onAwareness);
    const onStage = (e: Y.YMapEvent<unknown>) => {
      if (!e.transaction.local && e.keysChanged.has(STAGE.position)) this.incoming.push(null);
    };
    this.stage.observe(onStage);
    this.offs.push(
      () => awareness.off('change', onAwareness),
      () => this.stage.unobserve(onStage),
      deck.onChange((c) => {
        if (c.source !== 'remote') this.outgoing.push(null);
      }),
    );
    if (hash) this.offs.push(hash.onQuerySet(() => this.outgoing.push(null)));
    void this.provider.joined.then((found) => {
      if (this.joined) return;
      this.joined = true;
      // The first window (an audience one: the presenter's own start is no place) says where it is.
      if (found && this.position) this.follow();
      else if (role === 'audience' && this.first()) this.write();
    });
  }

  /** The lecture's position in the document, if one was written and is well-formed. */
  get position(): Position | null {
    return parsePosition(this.stage.get(STAGE.position));
  }

  /** Presenter windows of this deck's version that are open now. */
  get presenterCount(): number {
    return this.presenters.size;
  }

  /**
   * Writes this window's position again, even if the document says the same: after a presenter's
   * window (re)joins a class, its position is then the newest write, whatever the relay kept
   * from before a reload (concurrent writes to one key are settled by client id, not by time).
   */
  restate(): void {
    if (!this.joined) return;
    this.write(true);
  }

  /** Writes this window's position (slide, step, scene state) unless the document already says so. */
  private write(force = false): void {
    if (!this.joined) return;
    const { index, step } = this.deck.state;
    const id = this.deck.ids[index] ?? '';
    const cur = this.position;
    // The presenter runs no scenes: a step on the same slide keeps the audience's scene state.
    const q = this.hash ? this.hash.query : cur?.id === id ? cur.q : '';
    if (!force && cur && cur.v === DECK_VERSION && cur.id === id && cur.step === step && cur.q === q) return;
    this.stage.set(STAGE.position, { v: DECK_VERSION, id, index, step, q } satisfies Position);
  }

  /** Shows the document's position (another window wrote it), if it is of this deck's version. */
  private follow(): void {
    this.joined = true;
    const p = this.position;
    if (!p) return;
    if (p.v !== DECK_VERSION) return this.otherVersion();
    showPosition(this.deck, this.hash, p);
  }

  private otherVersion(): void {
    if (this.warnedVersion) return;
    this.warnedVersion = true;
    raiseNotice({
      id: 'other-version',
      text: tr(
        '다른 창에 이 덱의 다른 버전이 열려 있어 그 창을 따라가지 않습니다. 새로 고침하면 같은 버전이 됩니다.',
        'Another window has a different version of this deck open, so this one does not follow it. Reload to get the same version.',
      ),
      action: { label: tr('새로 고침', 'Reload'), run: () => location.reload() },
    });
  }

  /** True when no other audience window of this version opened before this one. */
  private first(): boolean {
    const mine = performance.timeOrigin;
    for (const [client, s] of this.provider.awareness.getStates()) {
      const w = s as Partial<WindowState>;
      if (client !== this.provider.awareness.clientID && w.role === 'audience' && w.v === DECK_VERSION && (w.opened ?? Infinity) < mine)
        return false;
    }
    return true;
  }

  /** Keeps the set of presenter windows (of this version) in the awareness; tells of a new one. */
  private watchPresenters(): void {
    const seen = new Set<number>();
    for (const [client, s] of this.provider.awareness.getStates()) {
      const w = s as Partial<WindowState>;
      if (client !== this.provider.awareness.clientID && w.role === 'presenter' && w.v === DECK_VERSION) seen.add(client);
    }
    const added = [...seen].some((c) => !this.presenters.has(c));
    this.presenters.clear();
    for (const c of seen) this.presenters.add(c);
    if (added && this.role === 'audience') this.onPresenter();
  }

  /** Calls `fn` when the browser refuses to store the ink (its storage is full); returns the unsubscribe. */
  onStorageFull(fn: () => void): () => void {
    this.storageFull.add(fn);
    return () => this.storageFull.delete(fn);
  }

  /** A write that the browser aborts for want of space (the abort reaches the database) is told. */
  private watchStore(): void {
    const db = this.store?.db;
    if (!db) return;
    const onAbort = (e: Event) => {
      if ((e.target as IDBTransaction | null)?.error?.name !== 'QuotaExceededError') return;
      for (const fn of this.storageFull) fn();
    };
    db.addEventListener('abort', onAbort);
    this.offs.push(() => db.removeEventListener('abort', onAbort));
  }

  /** Says goodbye: this window's awareness entry goes from the others at once. */
  leave(): void {
    this.provider.leave();
  }

  destroy(): void {
    for (const off of this.offs) off();
    this.incoming.cancel();
    this.outgoing.cancel();
    this.storageFull.clear();
    this.provider.destroy();
    this.ink.destroy();
    void this.store?.destroy();
    this.stageDoc.destroy();
    this.inkDoc.destroy();
  }
}

/** Shows position `p` of another window (or the class's lecture) in `deck`: slide, step and, through the URL, scene state. */
export function showPosition(deck: Deck, hash: HashController | null, p: Position): void {
  const index = deck.indexFor(p.id, p.index);
  if (deck.state.index !== index || deck.state.step !== p.step) deck.show({ index, step: p.step }, 'remote');
  hash?.applyQuery(index, p.q);
}
