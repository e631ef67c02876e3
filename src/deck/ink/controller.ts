// Ink controller: always loaded, and small. A stylus draws on the current slide at once, with no
// mode switch: its press is taken in the capture phase, before a scene's OrbitControls or drag
// handles see it, while fingers and the mouse keep orbiting and dragging. In draw mode (D, or the
// toolbar button; Esc or D leaves) the mouse and fingers draw too. The ink itself is the shared ink
// document (./doc.ts) of the session, kept in IndexedDB; the board — stroke shapes, layers, palette — loads on
// first use: at start when the stored document has strokes (or an older version's ink is to be
// moved in), else on the first stroke, on D, or when another window draws.
import type { Deck } from '../deck';
import type { Actions } from '../actions';
import type { KeyboardController } from '../keyboard';
import { hasMode, setMode } from '../shell';
import type { SyncController } from '../sync';
import { framePoint } from '../frame';
import type { Session } from '../session';
import { legacyKeys, legacyVersion, migrateLegacyInk } from './legacy';
import { raiseNotice } from '../notice';
import { LECTURE_ORIGIN } from '../../shared/stage';
import { InkTools, NO_PRESSURE, roundPoint, type ToolName } from './tools';
import type { InkBoard } from './board';
import { tr } from '../../i18n/text';

/** Where a press lands: the box that is the slide's 1280×720 frame, and the 1-based slide number. */
export interface InkTarget {
  readonly box: Element;
  readonly slide: number;
}

export interface InkOptions {
  /** The slide frame under a press on `target`, or null when it is not on the current slide. */
  target(target: EventTarget | null): InkTarget | null;
  /** Presenter window: keeps a layer over the preview of the current slide (returns its removal). */
  readonly overlay: ((el: Element) => () => void) | null;
}

/** A stroke (or an eraser pass) being drawn; the controller appends points, the board shows them. */
export interface Gesture {
  readonly id: string;
  readonly slide: number;
  readonly tool: ToolName;
  readonly pts: number[];
  done: boolean;
  cancelled: boolean;
}

/** The eraser end of a stylus reports button 5 (buttons bit 32). */
const ERASER_BUTTON = 5;

export class InkController {
  readonly tools = new InkTools();
  /** This window's id: stroke ids start with it. */
  readonly by = Math.random().toString(36).slice(2, 10);
  private gesture: { g: Gesture; box: Element; pointerId: number } | null = null;
  private board: InkBoard | null = null;
  private loading: Promise<InkBoard> | null = null;
  private strokes = 0;
  private destroyed = false;
  private releaseKeys: (() => void) | null = null;
  private readonly offs: (() => void)[];
  private readonly onDown = (e: PointerEvent) => this.down(e);
  private readonly onMove = (e: PointerEvent) => this.move(e);
  private readonly onUp = (e: PointerEvent) => this.up(e, false);
  private readonly onCancel = (e: PointerEvent) => this.up(e, true);
  /** Set from a stroke's end until the click the browser sends after it, which is the ink's too. */
  private swallowClick = 0;
  private readonly onClick = (e: MouseEvent) => {
    if (!this.swallowClick) return;
    e.preventDefault();
    e.stopPropagation();
  };
  /** In draw mode a finger's stroke is ink, not a swipe to the next slide. */
  private readonly onTouch = (e: TouchEvent) => {
    if (this.drawing && this.options.target(e.target)) e.stopPropagation();
  };
  /** Another window's stroke (finished, or in progress), or the class lecture's, shows here too: the board loads for it. */
  private readonly onRemoteInk = (_u: Uint8Array, origin: unknown) => {
    if (origin === this.sync.session?.provider || origin === LECTURE_ORIGIN) void this.load();
  };
  private readonly onAwareness = () => {
    if (this.board || !this.sync.session) return;
    for (const s of this.sync.session.provider.awareness.getStates().values()) if ((s as { ink?: unknown }).ink) return void this.load();
  };
  /**
   * A refused write also rejects y-indexeddb's promise, which nobody awaits: the quota error, or the
   * abort of its transaction (whose cause the session's abort listener tells), is this
   * controller's to tell, not the console's.
   */
  private readonly onRejection = (e: PromiseRejectionEvent) => {
    const r: unknown = e.reason;
    // lib0 rejects with an Error naming the request's error, or with the IndexedDB event itself.
    const idbEvent = r instanceof Event && (r.target instanceof IDBRequest || r.target instanceof IDBTransaction);
    const text = idbEvent
      ? `${(r.target as IDBRequest | IDBTransaction).error?.name ?? 'AbortError'}: The transaction was aborted`
      : r instanceof Error || r instanceof DOMException
        ? `${r.name} ${r.message}`
        : '';
    const quota = /QuotaExceededError/.test(text);
    if (!quota && !/AbortError: The transaction was aborted/.test(text)) return;
    e.preventDefault();
    if (quota) this.storageFull();
  };

  constructor(
    private readonly deck: Deck,
    private readonly actions: Actions,
    private readonly keyboard: KeyboardController,
    private readonly sync: SyncController,
    private readonly options: InkOptions,
  ) {
    window.addEventListener('unhandledrejection', this.onRejection);
    window.addEventListener('pointerdown', this.onDown, true);
    window.addEventListener('pointermove', this.onMove, true);
    window.addEventListener('pointerup', this.onUp, true);
    window.addEventListener('pointercancel', this.onCancel, true);
    window.addEventListener('click', this.onClick, true);
    window.addEventListener('touchstart', this.onTouch, { capture: true, passive: true });
    this.offs = [
      actions.add({
        name: 'draw',
        keys: ['d', 'D'],
        keyLabel: 'D',
        label: tr('그리기 모드', 'Draw'),
        help: tr('그리기 모드 (펜 · 형광펜 · 지우개, Esc 로 끝내기)', 'Draw (pen, highlighter, eraser; Esc to stop)'),
        icon: '<path d="M4 16l1-4 8.5-8.5a2.1 2.1 0 0 1 3 3L8 15z"/><path d="M12 5l3 3"/>',
        pressed: () => this.drawing,
        run: () => this.toggleDraw(),
      }),
      actions.add({
        name: 'undo',
        keys: ['Ctrl+z', 'Ctrl+Z'],
        keyLabel: 'Ctrl+Z',
        label: tr('잉크 되돌리기', 'Undo ink'),
        run: () => this.undo(),
      }),
      actions.describe({
        keyLabel: tr('스타일러스', 'Stylus'),
        help: tr(
          '모드 전환 없이 바로 그리기 (손가락과 마우스는 장면 조작)',
          'Draws at any time, no mode switch (fingers and the mouse keep working the scenes)',
        ),
      }),
      sync.withSession((s) => this.start(s)),
    ];
  }

  /** The session is here: stored ink (or an older version's to move in) loads the board; other windows' ink will. */
  private start(s: Session): () => void {
    void s.stored.then(() => {
      if (this.destroyed) return;
      if (s.ink.slides().length) void this.load();
      if (legacyKeys().length) this.migrate(s);
    });
    s.inkDoc.on('update', this.onRemoteInk);
    s.provider.awareness.on('change', this.onAwareness);
    const offFull = s.onStorageFull(() => this.storageFull());
    return () => {
      offFull();
      s.inkDoc.off('update', this.onRemoteInk);
      s.provider.awareness.off('change', this.onAwareness);
    };
  }

  /** Moves an older version's ink (localStorage, by slide number) into the document, once. */
  private migrate(s: Session): void {
    const sections = this.deck.sections;
    const version = legacyVersion(sections.map((x) => ({ title: x.dataset.title ?? '', steps: Number(x.dataset.steps) || 0 })));
    const done = migrateLegacyInk(s.inkDoc, this.deck.ids, version, (slide, strokes) => strokes.forEach((k) => s.ink.add(slide, k)));
    if (done.moved || done.kept) void this.load();
    if (done.damaged)
      raiseNotice({
        id: 'ink-damaged',
        text: tr(
          `이전 버전의 잉크 ${done.damaged}장은 읽을 수 없어 옮기지 않았습니다 (브라우저에 그대로 남아 있습니다).`,
          `The ink of ${done.damaged} slide(s) from the earlier version could not be read and was not moved (it stays in the browser).`,
        ),
      });
  }

  private storageFull(): void {
    const text = tr(
      '저장 공간이 부족해 잉크를 이 브라우저에 저장하지 못했습니다. 내보내기로 보관하세요.',
      'Not enough storage to save the ink in this browser. Export it to keep it.',
    );
    raiseNotice({ id: 'ink-storage-full', text });
    this.board?.say(text);
  }

  get drawing(): boolean {
    return hasMode('drawing');
  }

  /** Turns draw mode on or off (the mouse and fingers draw; the palette shows). */
  toggleDraw(on = !this.drawing): void {
    if (on === this.drawing) return;
    setMode('drawing', on);
    this.releaseKeys?.();
    this.releaseKeys = on
      ? this.keyboard.intercept((e) => {
          if (e.key !== 'Escape') return false;
          this.toggleDraw(false);
          return true;
        })
      : null;
    this.actions.refresh('draw');
    void this.load().then((b) => b.showPalette(this.drawing));
  }

  /** Takes back the current slide's last ink edit (whoever made it). */
  undo(): void {
    void this.load().then((b) => b.undo(this.deck.state.index + 1));
  }

  /** The board, loaded once. */
  load(): Promise<InkBoard> {
    this.loading ??= Promise.all([import('./board'), this.sync.ready]).then(([{ InkBoard }, s]) => {
      const board = new InkBoard(this.deck, s.ink, s.provider.awareness, this, this.options.overlay);
      if (this.destroyed) board.destroy();
      else this.board = board;
      return board;
    });
    return this.loading;
  }

  private down(e: PointerEvent): void {
    if (this.gesture) {
      // A palm or a second finger on the slide while a stroke is drawn is not the scene's either.
      if (e.pointerId !== this.gesture.pointerId && this.options.target(e.target)) {
        e.preventDefault();
        e.stopPropagation();
      }
      return;
    }
    if (!(e.pointerType === 'pen' || this.drawing)) return;
    if (e.button !== 0 && !(e.pointerType === 'pen' && e.button === ERASER_BUTTON)) return;
    const target = this.options.target(e.target);
    if (!target || !framePoint(target.box, e.clientX, e.clientY)) return;
    // The press is the ink's: no scene, drag handle or text selection sees it.
    e.preventDefault();
    e.stopPropagation();
    (target.box as HTMLElement).setPointerCapture?.(e.pointerId);
    const tool = e.button === ERASER_BUTTON ? 'eraser' : this.tools.tool;
    const g: Gesture = { id: `${this.by}-${++this.strokes}`, slide: target.slide, tool, pts: [], done: false, cancelled: false };
    this.gesture = { g, box: target.box, pointerId: e.pointerId };
    this.addPoints(e);
    if (this.board) this.board.update(g);
    else void this.load().then((b) => b.update(g));
  }

  private move(e: PointerEvent): void {
    if (!this.gesture || e.pointerId !== this.gesture.pointerId) return;
    e.stopPropagation();
    this.addPoints(e);
    this.board?.update(this.gesture.g);
  }

  private up(e: PointerEvent, cancelled: boolean): void {
    const cur = this.gesture;
    if (!cur || e.pointerId !== cur.pointerId) return;
    e.stopPropagation();
    if (!cancelled) this.addPoints(e);
    this.gesture = null;
    window.clearTimeout(this.swallowClick);
    this.swallowClick = window.setTimeout(() => (this.swallowClick = 0), 0);
    cur.g.done = true;
    cur.g.cancelled = cancelled;
    if ((cur.box as HTMLElement).hasPointerCapture?.(e.pointerId)) (cur.box as HTMLElement).releasePointerCapture(e.pointerId);
    this.board?.update(cur.g);
  }

  /** Appends the event's (coalesced) positions, in the slide's frame, skipping repeats. */
  private addPoints(e: PointerEvent): void {
    const cur = this.gesture!;
    const pts = cur.g.pts;
    const events = e.type === 'pointermove' ? (e.getCoalescedEvents?.() ?? [e]) : [e];
    for (const ev of events.length ? events : [e]) {
      const p = framePoint(cur.box, ev.clientX, ev.clientY, true)!;
      const pressure = ev.pointerType === 'pen' && ev.pressure > 0 ? ev.pressure : NO_PRESSURE;
      const [x, y, z] = roundPoint(p.x, p.y, pressure);
      const n = pts.length;
      if (n && Math.abs(pts[n - 3] - x) < 0.5 && Math.abs(pts[n - 2] - y) < 0.5) continue;
      pts.push(x, y, z);
    }
  }

  destroy(): void {
    window.removeEventListener('pointerdown', this.onDown, true);
    window.removeEventListener('pointermove', this.onMove, true);
    window.removeEventListener('pointerup', this.onUp, true);
    window.removeEventListener('pointercancel', this.onCancel, true);
    window.removeEventListener('click', this.onClick, true);
    window.removeEventListener('touchstart', this.onTouch, true);
    window.clearTimeout(this.swallowClick);
    window.removeEventListener('unhandledrejection', this.onRejection);
    for (const off of this.offs) off();
    this.destroyed = true;
    this.releaseKeys?.();
    setMode('drawing', false);
    this.board?.destroy();
    this.board = null;
  }
}
