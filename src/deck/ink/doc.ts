// Ink document: every slide's strokes as items of one Y.Array per slide (`slide:<id>`, a top-level
// type, so two windows that ink a slide for the first time at once still share one array). A stroke
// is added when it ends, in one transaction; concurrent strokes of any number of windows all stay.
// Undo is this window's own: one Y.UndoManager per slide tracks the edits made with this window's
// origin, so an undo takes back this window's last edit there and never another window's.
// Stored strokes are read back through the model's checks: a bad one is skipped (and stays in the
// document, untouched), never taking its neighbours with it.
import * as Y from 'yjs';
import { MAX_POINTS, MAX_STROKES, parseStroke, splitStroke, type InkColor, type InkTool, type Stroke } from './model';

const PREFIX = 'slide:';

/** A stroke as the document keeps it: the points packed as 16-bit integers (x, y in 0.1 px; pressure in 0.01). */
interface StoredStroke {
  readonly id: string;
  readonly tool: InkTool;
  readonly color: InkColor;
  readonly size: number;
  readonly p: Uint8Array;
}

/** Packs points (x, y, pressure triples) into 2 bytes per number, little-endian. */
export function packPoints(pts: readonly number[]): Uint8Array {
  const out = new Uint8Array(pts.length * 2);
  const view = new DataView(out.buffer);
  for (let i = 0; i < pts.length; i++) {
    const scale = i % 3 === 2 ? 100 : 10;
    view.setInt16(i * 2, Math.max(-32768, Math.min(32767, Math.round(pts[i] * scale))), true);
  }
  return out;
}

/** Unpacks points packed by packPoints; null when the bytes cannot be points. */
export function unpackPoints(bytes: unknown): number[] | null {
  if (!(bytes instanceof Uint8Array) || bytes.byteLength % 6 || bytes.byteLength > 6 * MAX_POINTS) return null;
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const pts = new Array<number>(bytes.byteLength / 2);
  for (let i = 0; i < pts.length; i++) pts[i] = view.getInt16(i * 2, true) / (i % 3 === 2 ? 100 : 10);
  return pts;
}

function toStored(s: Stroke): StoredStroke {
  return { id: s.id, tool: s.tool, color: s.color, size: s.size, p: packPoints(s.pts) };
}

/** A stored item back as a stroke, or null when it is not one. */
function fromStored(x: unknown): Stroke | null {
  if (!x || typeof x !== 'object') return null;
  const o = x as Record<string, unknown>;
  const pts = unpackPoints(o.p);
  return pts ? parseStroke({ ...o, pts }) : null;
}

export type AddResult = 'added' | 'full';

export class InkDoc {
  private readonly cache = new Map<string, readonly Stroke[]>();
  private readonly undos = new Map<string, Y.UndoManager>();
  private readonly listeners = new Set<(slide: string) => void>();
  /** This window's edits carry it: the undo managers track it, and listeners can tell local from remote. */
  readonly origin = { ink: 'local' };
  private readonly onTransaction = (tr: Y.Transaction) => {
    for (const [name, type] of this.doc.share) {
      if (!name.startsWith(PREFIX) || !tr.changed.has(type)) continue;
      const slide = name.slice(PREFIX.length);
      this.cache.delete(slide);
      for (const fn of this.listeners) fn(slide);
    }
  };

  constructor(readonly doc: Y.Doc) {
    doc.on('afterTransaction', this.onTransaction);
  }

  /** The strokes of slide `slide` (an id), checked, each id once, at most MAX_STROKES. */
  strokes(slide: string): readonly Stroke[] {
    const hit = this.cache.get(slide);
    if (hit) return hit;
    const out: Stroke[] = [];
    const ids = new Set<string>();
    for (const item of this.array(slide)) {
      const s = fromStored(item);
      if (!s || ids.has(s.id)) continue;
      ids.add(s.id);
      out.push(s);
      if (out.length === MAX_STROKES) break;
    }
    this.cache.set(slide, out);
    return out;
  }

  /** Ids of the slides that have strokes (of this deck or not). */
  slides(): string[] {
    const out: string[] = [];
    for (const [name, type] of this.doc.share) if (name.startsWith(PREFIX) && type._length > 0) out.push(name.slice(PREFIX.length));
    return out.filter((id) => this.strokes(id).length > 0);
  }

  /** Adds a finished stroke (split if very long); 'full' when the slide has no room. */
  add(slide: string, stroke: Stroke): AddResult {
    const parts = splitStroke(stroke);
    if (this.array(slide).length + parts.length > MAX_STROKES) return 'full';
    this.edit(slide, (a) => a.push(parts.map(toStored)));
    return 'added';
  }

  /** Removes the strokes whose ids are in `ids`, as one edit; false when none was there. */
  remove(slide: string, ids: ReadonlySet<string>): boolean {
    const a = this.array(slide);
    const at: number[] = [];
    a.forEach((item, i) => {
      if (ids.has((item as { id?: unknown })?.id as string)) at.push(i);
    });
    if (!at.length) return false;
    this.edit(slide, (arr) => {
      for (let k = at.length - 1; k >= 0; k--) arr.delete(at[k], 1);
    });
    return true;
  }

  /** Removes every stroke of the slide (this window can undo it). */
  clear(slide: string): boolean {
    const a = this.array(slide);
    if (!a.length) return false;
    this.edit(slide, (arr) => arr.delete(0, arr.length));
    return true;
  }

  /** Replaces the slide's strokes by `strokes` (an import), as one edit. */
  replace(slide: string, strokes: readonly Stroke[]): void {
    const parts = strokes.flatMap(splitStroke).slice(0, MAX_STROKES);
    this.edit(slide, (a) => {
      a.delete(0, a.length);
      a.push(parts.map(toStored));
    });
  }

  /** Takes back this window's last edit of the slide; false when it has none left. */
  undo(slide: string): boolean {
    return this.undos.get(slide)?.undo() != null;
  }

  /** Calls `fn(slideId)` after any change of a slide's strokes, here or from another window; returns the unsubscribe. */
  onChange(fn: (slide: string) => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  private array(slide: string): Y.Array<unknown> {
    return this.doc.getArray(`${PREFIX}${slide}`);
  }

  /** One local transaction on the slide's array, tracked by this window's undo manager of that slide. */
  private edit(slide: string, fn: (a: Y.Array<unknown>) => void): void {
    const a = this.array(slide);
    if (!this.undos.has(slide)) this.undos.set(slide, new Y.UndoManager(a, { trackedOrigins: new Set([this.origin]), captureTimeout: 0 }));
    this.doc.transact(() => fn(a), this.origin);
  }

  destroy(): void {
    this.doc.off('afterTransaction', this.onTransaction);
    for (const u of this.undos.values()) u.destroy();
    this.undos.clear();
    this.listeners.clear();
  }
}
