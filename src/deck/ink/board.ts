// Ink board (loaded on first use by the controller): shows every slide's ink in its section (and
// the current slide's over the presenter's preview), turns gestures into strokes and erasures,
// and keeps the other window in step over the deck's channel (topic 'ink'):
//   live  — the points of a stroke still being drawn, from offset `at` (repeats overwrite)
//   drop  — a stroke that was cancelled
//   slide — a slide's whole ink after an edit (stroke, erase, undo, clear, import); the newer wins
import './ink.css';
import type { Deck } from '../deck';
import type { SyncController } from '../sync';
import type { Gesture, InkController } from './controller';
import { InkLayer, type LiveStroke } from './layer';
import { InkPalette } from './palette';
import { InkStore } from './store';
import * as ink from './model';

/** A remote live stroke with no news for this long is dropped (its window closed mid-stroke). */
const STALE_MS = 5000;

interface Live {
  readonly slide: number;
  readonly stroke: LiveStroke;
  /** Local: points already sent. Remote: when it last changed. */
  mark: number;
}

export class InkBoard {
  private readonly store: InkStore;
  private readonly layers = new Map<number, InkLayer>();
  private readonly overlay: InkLayer | null;
  private readonly palette: InkPalette;
  private readonly local = new Map<string, Live>();
  private readonly remote = new Map<string, Live>();
  /** The eraser pass in progress: strokes it has touched, hidden until it ends. */
  private erasing: { g: Gesture; hit: Set<string>; seen: number } | null = null;
  private readonly dirty = new Set<number>();
  private frame = 0;
  private readonly offs: (() => void)[] = [];

  constructor(
    private readonly deck: Deck,
    private readonly sync: SyncController,
    private readonly controller: InkController,
    overlay: ((el: Element) => () => void) | null,
  ) {
    this.store = new InkStore(controller.deckVersion, controller.by);
    this.overlay = overlay ? new InkLayer(null) : null;
    if (overlay && this.overlay) this.offs.push(overlay(this.overlay.svg));
    this.palette = new InkPalette(controller.tools, {
      undo: () => this.undo(this.current),
      clear: () => this.clear(this.current),
      exportFile: () => this.exportFile(),
      importFile: (text) => this.importFile(text),
      done: () => controller.toggleDraw(false),
    });
    this.offs.push(
      this.store.onSaveError(() => this.palette.say('저장 공간이 부족해 잉크를 이 브라우저에 저장하지 못했습니다. 내보내기로 보관하세요.')),
      this.store.onChange((slide, value, source) => {
        if (source === 'local') this.sync.send('ink', { op: 'slide', slide, ink: value });
        for (const s of value.strokes) this.remote.delete(s.id);
        this.render(slide);
      }),
      deck.onSlide(() => this.render(this.current)),
    );
    for (const slide of this.store.inkedSlides()) this.render(slide);
    this.render(this.current);
  }

  /** The current slide's 1-based number. */
  private get current(): number {
    return this.deck.state.index + 1;
  }

  showPalette(on: boolean): void {
    this.palette.show(on);
  }

  undo(slide: number): void {
    this.store.edit(slide, ink.undo);
  }

  clear(slide: number): void {
    this.store.edit(slide, ink.clearInk);
  }

  /** Follows a gesture of the controller: new points, its end or its cancellation. */
  update(g: Gesture): void {
    if (g.tool === 'eraser') this.erase(g);
    else this.draw(g);
  }

  private draw(g: Gesture): void {
    let live = this.local.get(g.id);
    if (!live) {
      const tool = g.tool as ink.InkTool;
      const { color } = this.controller.tools;
      const stroke: LiveStroke = { id: g.id, tool, color: color[tool], size: this.controller.tools.width(tool), pts: g.pts };
      live = { slide: g.slide, stroke, mark: 0 };
      this.local.set(g.id, live);
    }
    if (!g.done) return this.schedule(g.slide);
    this.local.delete(g.id);
    const { id, tool, color, size } = live.stroke;
    if (g.cancelled || !g.pts.length) {
      this.sync.send('ink', { op: 'drop', slide: g.slide, id });
      return this.render(g.slide);
    }
    this.store.edit(g.slide, (s) => ink.addStroke(s, { id, tool, color, size, pts: g.pts.slice() }));
  }

  private erase(g: Gesture): void {
    if (this.erasing?.g !== g) this.erasing = { g, hit: new Set(), seen: 0 };
    const e = this.erasing;
    const strokes = this.store.get(g.slide).strokes;
    const r = this.controller.tools.width('eraser') / 2;
    for (; e.seen + 2 < g.pts.length; e.seen += 3) {
      const [x, y] = [g.pts[e.seen], g.pts[e.seen + 1]];
      for (const s of strokes) if (!e.hit.has(s.id) && ink.touches(s, x, y, r)) e.hit.add(s.id);
    }
    if (!g.done) return this.schedule(g.slide);
    this.erasing = null;
    if (g.cancelled || !this.store.edit(g.slide, (s) => ink.removeStrokes(s, e.hit))) this.render(g.slide);
  }

  /** Takes a message from the other window (anything malformed is ignored). */
  receive(body: unknown): void {
    const m = (body ?? {}) as { op?: unknown; slide?: unknown; id?: unknown };
    const slide = m.slide;
    if (typeof slide !== 'number' || !Number.isInteger(slide) || slide < 1 || slide > this.deck.count) return;
    if (m.op === 'slide') {
      const value = ink.parseSlideInk((body as { ink?: unknown }).ink);
      if (value) this.store.merge(slide, value);
    } else if (m.op === 'drop' && typeof m.id === 'string') {
      if (this.remote.delete(m.id)) this.render(slide);
    } else if (m.op === 'live') {
      this.receiveLive(slide, body as Record<string, unknown>);
    }
  }

  private receiveLive(slide: number, m: Record<string, unknown>): void {
    const at = m.at;
    const part = ink.parseStroke({ ...m, pts: Array.isArray(m.pts) && m.pts.length ? m.pts : [0, 0, 0] });
    if (!part || typeof at !== 'number' || !Number.isInteger(at) || at < 0 || at % 3) return;
    if (this.store.get(slide).strokes.some((s) => s.id === part.id)) return; // already finished here
    let live = this.remote.get(part.id);
    if (!live) {
      if (at !== 0) return; // missed its start: the finished stroke will come
      live = { slide, stroke: { ...part, pts: [] }, mark: 0 };
      this.remote.set(part.id, live);
    }
    const pts = live.stroke.pts;
    if (at > pts.length) return;
    const add = Array.isArray(m.pts) ? (m.pts as number[]) : [];
    for (let i = 0; i < add.length; i++) pts[at + i] = add[i];
    live.mark = performance.now();
    this.schedule(slide);
  }

  /** Renders `slide` in the next frame (with the live strokes' news sent along). */
  private schedule(slide: number): void {
    this.dirty.add(slide);
    this.frame ||= requestAnimationFrame(() => this.flush());
  }

  private flush(): void {
    this.frame = 0;
    for (const [id, live] of this.local) {
      const pts = live.stroke.pts;
      if (live.mark >= pts.length) continue;
      const { tool, color, size } = live.stroke;
      this.sync.send('ink', { op: 'live', slide: live.slide, id, tool, color, size, at: live.mark, pts: pts.slice(live.mark) });
      live.mark = pts.length;
    }
    const now = performance.now();
    for (const [id, live] of this.remote) {
      if (now - live.mark <= STALE_MS) continue;
      this.remote.delete(id);
      this.dirty.add(live.slide);
    }
    for (const slide of this.dirty) this.render(slide);
    this.dirty.clear();
  }

  /** Draws `slide`'s ink, finished and live, in its section and (if current) over the preview. */
  private render(slide: number): void {
    const section = this.deck.sections[slide - 1];
    if (!section) return;
    const strokes = this.store.get(slide).strokes;
    const live = [...this.local.values(), ...this.remote.values()].filter((l) => l.slide === slide).map((l) => l.stroke);
    const hidden = this.erasing?.g.slide === slide ? this.erasing.hit : null;
    let layer = this.layers.get(slide);
    if (!layer && (strokes.length || live.length)) {
      layer = new InkLayer(section);
      this.layers.set(slide, layer);
    }
    layer?.render(strokes, live, hidden);
    if (slide === this.current) this.overlay?.render(strokes, live, hidden);
  }

  private exportFile(): void {
    const slides = new Map(this.store.inkedSlides().map((n) => [n, this.store.get(n).strokes] as const));
    const text = JSON.stringify(ink.inkFile(this.controller.deckVersion, slides));
    const a = Object.assign(document.createElement('a'), {
      href: URL.createObjectURL(new Blob([text], { type: 'application/json' })),
      download: `orientation-ink-${this.controller.deckVersion}.json`,
    });
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
    this.palette.say(`슬라이드 ${slides.size}장의 잉크를 내보냈습니다.`);
  }

  private importFile(text: string): void {
    const parsed = ink.parseInkFile(text, this.deck.count);
    if ('error' in parsed) return this.palette.say(parsed.error);
    for (const [slide, strokes] of parsed.slides) this.store.edit(slide, (s) => ink.replaceStrokes(s, strokes));
    const other = parsed.deck && parsed.deck !== this.controller.deckVersion ? ' (다른 버전의 덱에서 내보낸 파일입니다)' : '';
    this.palette.say(`슬라이드 ${parsed.slides.size}장의 잉크를 가져왔습니다${other}.`);
  }

  destroy(): void {
    cancelAnimationFrame(this.frame);
    this.offs.forEach((off) => off());
    this.store.destroy();
    this.palette.destroy();
    this.layers.forEach((l) => l.destroy());
    this.layers.clear();
    this.overlay?.destroy();
  }
}
