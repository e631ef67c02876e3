// Ink board (loaded on first use by the controller): shows every slide's ink in its section (and
// the current slide's over the presenter's preview), turns gestures into strokes and erasures in
// the shared ink document (./doc.ts), and shows the other windows' strokes in progress, which
// travel in the awareness (field `ink`): each window's entry goes when that window does, so a
// window closed mid-stroke leaves nothing behind.
import './ink.css';
import type { Awareness } from 'y-protocols/awareness';
import type { Deck } from '../deck';
import type { Gesture, InkController } from './controller';
import { InkLayer, type LiveStroke } from './layer';
import { InkPalette } from './palette';
import type { InkDoc } from './doc';
import { raiseNotice } from '../notice';
import { DECK_VERSION } from '../deck-version';
import * as ink from './model';
import { tr } from '../../i18n/text';

/** A stroke in progress: the slide it is on (1-based) and its points so far. */
interface Live {
  readonly slide: number;
  readonly stroke: LiveStroke;
}

/** What a window puts in its awareness while it draws. */
interface LiveEntry {
  readonly slide: string;
  readonly stroke: ink.Stroke;
}

export class InkBoard {
  private readonly layers = new Map<number, InkLayer>();
  private readonly overlay: InkLayer | null;
  private readonly palette: InkPalette;
  private readonly local = new Map<string, Live>();
  private remote = new Map<string, Live>();
  /** The eraser pass in progress: strokes it has touched, hidden until it ends. */
  private erasing: { g: Gesture; hit: Set<string>; seen: number } | null = null;
  private readonly dirty = new Set<number>();
  private frame = 0;
  private published = false;
  private readonly offs: (() => void)[] = [];
  private readonly onAwareness = () => this.readRemote();

  constructor(
    private readonly deck: Deck,
    private readonly doc: InkDoc,
    private readonly awareness: Awareness,
    private readonly controller: InkController,
    overlay: ((el: Element) => () => void) | null,
  ) {
    this.overlay = overlay ? new InkLayer(null) : null;
    if (overlay && this.overlay) this.offs.push(overlay(this.overlay.svg));
    this.palette = new InkPalette(controller.tools, {
      undo: () => this.undo(this.current),
      clear: () => this.clear(this.current),
      exportFile: () => this.exportFile(),
      importFile: (text) => this.importFile(text),
      done: () => controller.toggleDraw(false),
    });
    awareness.on('change', this.onAwareness);
    this.offs.push(
      () => awareness.off('change', this.onAwareness),
      doc.onChange((id) => {
        const n = this.number(id);
        if (n) this.schedule(n);
      }),
      deck.onSlide(() => this.render(this.current)),
    );
    for (const id of doc.slides()) {
      const n = this.number(id);
      if (n) this.render(n);
    }
    this.render(this.current);
    this.readRemote();
    this.sayKept();
  }

  /** The current slide's 1-based number. */
  private get current(): number {
    return this.deck.state.index + 1;
  }

  /** The id of slide `n` (1-based). */
  private id(n: number): string {
    return this.deck.ids[n - 1] ?? '';
  }

  /** The 1-based number of the slide with id `id` in this deck, 0 for none. */
  private number(id: string): number {
    return this.deck.indexOf(id) + 1;
  }

  /** A message in the palette (shown the next time it is open, and to screen readers). */
  say(text: string): void {
    this.palette.say(text);
  }

  showPalette(on: boolean): void {
    this.palette.show(on);
  }

  undo(slide: number): void {
    if (!this.doc.undo(this.id(slide)))
      this.palette.say(tr('이 창에서 이 슬라이드에 되돌릴 잉크가 없습니다.', 'Nothing to undo on this slide in this window.'));
  }

  clear(slide: number): void {
    this.doc.clear(this.id(slide));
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
      live = { slide: g.slide, stroke };
      this.local.set(g.id, live);
    }
    if (!g.done) return this.schedule(g.slide);
    this.local.delete(g.id);
    this.schedule(g.slide); // the awareness entry goes in the next frame
    const { id, tool, color, size } = live.stroke;
    if (g.cancelled || !g.pts.length) return;
    if (this.doc.add(this.id(g.slide), { id, tool, color, size, pts: g.pts.slice() }) === 'full')
      this.palette.say(
        tr(
          `이 슬라이드에는 잉크를 ${ink.MAX_STROKES}획까지 둘 수 있습니다. 지우고 다시 그리세요.`,
          `A slide holds up to ${ink.MAX_STROKES} strokes. Erase some and draw again.`,
        ),
      );
  }

  private erase(g: Gesture): void {
    if (this.erasing?.g !== g) this.erasing = { g, hit: new Set(), seen: 0 };
    const e = this.erasing;
    const strokes = this.doc.strokes(this.id(g.slide));
    const r = this.controller.tools.width('eraser') / 2;
    for (; e.seen + 2 < g.pts.length; e.seen += 3) {
      const [x, y] = [g.pts[e.seen], g.pts[e.seen + 1]];
      for (const s of strokes) if (!e.hit.has(s.id) && ink.touches(s, x, y, r)) e.hit.add(s.id);
    }
    if (!g.done) return this.schedule(g.slide);
    this.erasing = null;
    if (g.cancelled || !this.doc.remove(this.id(g.slide), e.hit)) this.render(g.slide);
  }

  /** The other windows' strokes in progress, from the awareness (anything malformed is left out). */
  private readRemote(): void {
    const next = new Map<string, Live>();
    for (const [client, state] of this.awareness.getStates()) {
      if (client === this.awareness.clientID) continue;
      const entry = (state as { ink?: Partial<LiveEntry> | null }).ink;
      if (!entry || typeof entry.slide !== 'string') continue;
      const slide = this.number(entry.slide);
      const stroke = ink.parseStroke(entry.stroke);
      if (slide && stroke) next.set(stroke.id, { slide, stroke: { ...stroke, pts: stroke.pts.slice() } });
    }
    for (const [id, l] of this.remote) if (!next.has(id)) this.dirty.add(l.slide);
    for (const [id, l] of next) if (this.remote.get(id)?.stroke.pts.length !== l.stroke.pts.length) this.dirty.add(l.slide);
    this.remote = next;
    if (this.dirty.size) this.schedule(this.current);
  }

  /** Renders `slide` in the next frame, and sends this window's stroke in progress along. */
  private schedule(slide: number): void {
    this.dirty.add(slide);
    this.frame ||= requestAnimationFrame(() => this.flush());
  }

  private flush(): void {
    this.frame = 0;
    this.publish();
    for (const slide of this.dirty) this.render(slide);
    this.dirty.clear();
  }

  /** This window's stroke in progress into the awareness (its newest MAX_POINTS points), or out of it. */
  private publish(): void {
    const live = this.local.values().next().value as Live | undefined;
    if (!live && !this.published) return;
    this.published = !!live;
    if (!live) return this.awareness.setLocalStateField('ink', null);
    const { id, tool, color, size, pts } = live.stroke;
    const entry: LiveEntry = { slide: this.id(live.slide), stroke: { id, tool, color, size, pts: pts.slice(-3 * ink.MAX_POINTS) } };
    if (entry.stroke.pts.length) this.awareness.setLocalStateField('ink', entry);
  }

  /** Draws `slide`'s ink, finished and live, in its section and (if current) over the preview. */
  private render(slide: number): void {
    const section = this.deck.sections[slide - 1];
    if (!section) return;
    const strokes = this.doc.strokes(this.id(slide));
    const done = new Set(strokes.map((s) => s.id));
    const live = [...this.local.values(), ...this.remote.values()]
      .filter((l) => l.slide === slide && !done.has(l.stroke.id))
      .map((l) => l.stroke);
    const hidden = this.erasing?.g.slide === slide ? this.erasing.hit : null;
    let layer = this.layers.get(slide);
    if (!layer && (strokes.length || live.length)) {
      layer = new InkLayer(section);
      this.layers.set(slide, layer);
    }
    layer?.render(strokes, live, hidden);
    if (slide === this.current) this.overlay?.render(strokes, live, hidden);
  }

  /** Ink kept for slides this deck no longer has (a deploy removed them, or an old version's): said once. */
  private sayKept(): void {
    const kept = this.doc.slides().filter((id) => !this.number(id)).length;
    if (kept)
      raiseNotice({
        id: 'ink-kept',
        text: tr(
          `지금 덱에 없는 슬라이드 ${kept}장의 잉크를 보관하고 있습니다. 잉크 팔레트의 내보내기로 받을 수 있습니다.`,
          `Ink of ${kept} slide(s) no longer in the deck is kept. Export from the ink palette to get it.`,
        ),
      });
  }

  private exportFile(): void {
    const ids = this.doc.slides();
    const slides = new Map(ids.map((id) => [id, this.doc.strokes(id)] as const));
    const kept = ids.filter((id) => !this.number(id)).length;
    const text = JSON.stringify(ink.inkFile(DECK_VERSION, slides));
    const a = Object.assign(document.createElement('a'), {
      href: URL.createObjectURL(new Blob([text], { type: 'application/json' })),
      download: `orientation-ink-${DECK_VERSION}.json`,
    });
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
    const extra = kept ? tr(` (지금 덱에 없는 슬라이드 ${kept}장 포함)`, ` (including ${kept} slide(s) no longer in the deck)`) : '';
    this.palette.say(
      tr(`슬라이드 ${slides.size}장의 잉크를 내보냈습니다${extra}.`, `Exported the ink of ${slides.size} slide(s)${extra}.`),
    );
  }

  private importFile(text: string): void {
    const parsed = ink.parseInkFile(text, this.deck.ids);
    if ('error' in parsed) return this.palette.say(parsed.error);
    for (const [slide, strokes] of parsed.slides) this.doc.replace(slide, strokes);
    const missing = [...parsed.slides.keys()].filter((id) => !this.number(id)).length;
    const other =
      parsed.deck && parsed.deck !== DECK_VERSION
        ? tr(' (다른 버전의 덱에서 내보낸 파일입니다)', ' (exported from another version of the deck)')
        : '';
    const kept = missing
      ? tr(
          ` 지금 덱에 없는 슬라이드 ${missing}장의 잉크는 보관만 합니다.`,
          ` The ink of ${missing} slide(s) not in this deck is kept only.`,
        )
      : '';
    this.palette.say(
      tr(
        `슬라이드 ${parsed.slides.size - missing}장의 잉크를 가져왔습니다${other}.${kept}`,
        `Imported the ink of ${parsed.slides.size - missing} slide(s)${other}.${kept}`,
      ),
    );
  }

  destroy(): void {
    cancelAnimationFrame(this.frame);
    if (this.published) this.awareness.setLocalStateField('ink', null);
    this.offs.forEach((off) => off());
    this.palette.destroy();
    this.layers.forEach((l) => l.destroy());
    this.layers.clear();
    this.overlay?.destroy();
  }
}
