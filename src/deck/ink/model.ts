// Ink model: pure data and edits, no DOM. A slide's ink is a list of strokes in the slide's
// 1280×720 logical frame plus a short undo history. Every edit returns a new SlideInk; strokes are
// never mutated, so histories share them. Windows agree on a slide's ink by last writer wins on
// (rev, by): the store bumps `rev` on every local edit and `by` (a window id) breaks ties.

export type InkTool = 'pen' | 'highlighter';
export const INK_TOOLS: readonly InkTool[] = ['pen', 'highlighter'];

/** Colours are names of theme colours (src/styles/ink.css), so ink follows a theme change. */
export type InkColor = 'fg' | 'accent' | 'bad' | 'ok' | 'highlight';
export const INK_COLORS: readonly InkColor[] = ['fg', 'accent', 'bad', 'ok', 'highlight'];

export interface Stroke {
  readonly id: string;
  readonly tool: InkTool;
  readonly color: InkColor;
  /** Diameter in logical px. */
  readonly size: number;
  /** Flat x, y, pressure triples in the 1280×720 frame (pressure 0…1). */
  readonly pts: readonly number[];
}

/** One undoable edit: strokes it added (by id) and strokes it removed (with their positions). */
export interface Edit {
  readonly added: readonly string[];
  readonly removed: readonly { readonly at: number; readonly stroke: Stroke }[];
}

export interface SlideInk {
  readonly rev: number;
  readonly by: string;
  readonly strokes: readonly Stroke[];
  readonly history: readonly Edit[];
}

export const EMPTY_INK: SlideInk = { rev: 0, by: '', strokes: [], history: [] };
export const HISTORY_LIMIT = 40;
export const MIN_SIZE = 1;
export const MAX_SIZE = 64;
const MAX_COORDS = 3 * 20_000;
const FRAME_MARGIN = 200;

function commit(s: SlideInk, strokes: readonly Stroke[], edit: Edit): SlideInk {
  return { ...s, strokes, history: [...s.history, edit].slice(-HISTORY_LIMIT) };
}

/** Adds `stroke` (a stroke id already present leaves the ink as it is: adding is idempotent). */
export function addStroke(s: SlideInk, stroke: Stroke): SlideInk {
  if (s.strokes.some((k) => k.id === stroke.id)) return s;
  return commit(s, [...s.strokes, stroke], { added: [stroke.id], removed: [] });
}

/** Removes the strokes whose ids are in `ids`, as one edit. */
export function removeStrokes(s: SlideInk, ids: Iterable<string>): SlideInk {
  const gone = new Set(ids);
  const removed = s.strokes.flatMap((stroke, at) => (gone.has(stroke.id) ? [{ at, stroke }] : []));
  if (!removed.length) return s;
  return commit(
    s,
    s.strokes.filter((k) => !gone.has(k.id)),
    { added: [], removed },
  );
}

/** Removes every stroke (undoable). */
export function clearInk(s: SlideInk): SlideInk {
  return removeStrokes(
    s,
    s.strokes.map((k) => k.id),
  );
}

/** Replaces every stroke by `strokes` (an import), as one edit. */
export function replaceStrokes(s: SlideInk, strokes: readonly Stroke[]): SlideInk {
  return commit(s, strokes, { added: strokes.map((k) => k.id), removed: s.strokes.map((stroke, at) => ({ at, stroke })) });
}

/** Takes back the last edit; with no history the ink is unchanged. */
export function undo(s: SlideInk): SlideInk {
  const edit = s.history[s.history.length - 1];
  if (!edit) return s;
  const added = new Set(edit.added);
  const strokes = s.strokes.filter((k) => !added.has(k.id));
  for (const { at, stroke } of [...edit.removed].sort((a, b) => a.at - b.at)) strokes.splice(at, 0, stroke);
  return { ...s, strokes, history: s.history.slice(0, -1) };
}

/** True when `a` should replace `b` (last writer wins; equal stamps are the same write). */
export function newer(a: SlideInk, b: SlideInk): boolean {
  return a.rev > b.rev || (a.rev === b.rev && a.by > b.by);
}

/** Squared distance from (x, y) to the segment (ax, ay)–(bx, by). */
function segmentDistance2(x: number, y: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / len2)) : 0;
  const ex = ax + t * dx - x;
  const ey = ay + t * dy - y;
  return ex * ex + ey * ey;
}

/** True when a circle of radius `r` at (x, y) touches `stroke` (the eraser's hit test). */
export function touches(stroke: Stroke, x: number, y: number, r: number): boolean {
  const reach = r + stroke.size / 2;
  const p = stroke.pts;
  if (p.length < 3) return false;
  if (p.length === 3) return (p[0] - x) ** 2 + (p[1] - y) ** 2 <= reach * reach;
  for (let i = 3; i < p.length; i += 3) {
    if (segmentDistance2(x, y, p[i - 3], p[i - 2], p[i], p[i + 1]) <= reach * reach) return true;
  }
  return false;
}

/** A stroke from untrusted JSON (storage, a file, another window), or null if it is not one. */
export function parseStroke(x: unknown): Stroke | null {
  if (!x || typeof x !== 'object') return null;
  const o = x as Record<string, unknown>;
  if (typeof o.id !== 'string' || !/^[\w-]{1,64}$/.test(o.id)) return null;
  if (!INK_TOOLS.includes(o.tool as InkTool) || !INK_COLORS.includes(o.color as InkColor)) return null;
  if (typeof o.size !== 'number' || !(o.size >= MIN_SIZE && o.size <= MAX_SIZE)) return null;
  const pts = o.pts;
  if (!Array.isArray(pts) || pts.length < 3 || pts.length % 3 || pts.length > MAX_COORDS) return null;
  for (let i = 0; i < pts.length; i++) {
    const v = pts[i];
    if (typeof v !== 'number' || !Number.isFinite(v)) return null;
    const k = i % 3;
    if (k === 2 ? v < 0 || v > 1 : v < -FRAME_MARGIN || v > (k === 0 ? 1280 : 720) + FRAME_MARGIN) return null;
  }
  return { id: o.id, tool: o.tool as InkTool, color: o.color as InkColor, size: o.size, pts: pts as number[] };
}

/** A list of strokes from untrusted JSON; null if any is malformed or an id repeats. */
export function parseStrokes(x: unknown): Stroke[] | null {
  if (!Array.isArray(x)) return null;
  const out: Stroke[] = [];
  const ids = new Set<string>();
  for (const item of x) {
    const s = parseStroke(item);
    if (!s || ids.has(s.id)) return null;
    ids.add(s.id);
    out.push(s);
  }
  return out;
}

function parseEdit(x: unknown): Edit | null {
  if (!x || typeof x !== 'object') return null;
  const o = x as Record<string, unknown>;
  if (!Array.isArray(o.added) || !o.added.every((id) => typeof id === 'string') || !Array.isArray(o.removed)) return null;
  const removed: { at: number; stroke: Stroke }[] = [];
  for (const r of o.removed as unknown[]) {
    const at = (r as { at?: unknown })?.at;
    const stroke = parseStroke((r as { stroke?: unknown })?.stroke);
    if (!stroke || typeof at !== 'number' || !Number.isInteger(at) || at < 0) return null;
    removed.push({ at, stroke });
  }
  return { added: o.added as string[], removed };
}

/** A slide's ink from untrusted JSON, or null. */
export function parseSlideInk(x: unknown): SlideInk | null {
  if (!x || typeof x !== 'object') return null;
  const o = x as Record<string, unknown>;
  const strokes = parseStrokes(o.strokes);
  if (!strokes || typeof o.rev !== 'number' || !Number.isInteger(o.rev) || o.rev < 0 || typeof o.by !== 'string') return null;
  const history = Array.isArray(o.history) ? o.history.map(parseEdit) : [];
  if (history.some((e) => !e)) return null;
  return { rev: o.rev, by: o.by, strokes, history: (history as Edit[]).slice(-HISTORY_LIMIT) };
}

export const FILE_FORMAT = 'orientation-ink';

/** The export file: every slide's strokes (by 1-based slide number) of deck version `deck`. */
export function inkFile(deck: string, slides: ReadonlyMap<number, readonly Stroke[]>): object {
  const out: Record<string, readonly Stroke[]> = {};
  for (const [n, strokes] of [...slides].sort((a, b) => a[0] - b[0])) if (strokes.length) out[String(n)] = strokes;
  return { format: FILE_FORMAT, version: 1, deck, slides: out };
}

export type ParsedFile = { slides: Map<number, Stroke[]>; deck: string } | { error: string };

/** Reads an export file's text for a deck of `count` slides; a clear Korean message when it is not one. */
export function parseInkFile(text: string, count: number): ParsedFile {
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch {
    return { error: '잉크 파일이 아닙니다 (JSON 형식 오류).' };
  }
  const o = (data ?? {}) as Record<string, unknown>;
  if (o.format !== FILE_FORMAT || o.version !== 1 || !o.slides || typeof o.slides !== 'object')
    return { error: '이 덱에서 내보낸 잉크 파일이 아닙니다.' };
  const slides = new Map<number, Stroke[]>();
  for (const [key, value] of Object.entries(o.slides as Record<string, unknown>)) {
    const n = Number(key);
    if (!Number.isInteger(n) || n < 1 || n > count) return { error: `슬라이드 번호 ${key} 는 이 덱에 없습니다 (1–${count}).` };
    const strokes = parseStrokes(value);
    if (!strokes) return { error: `슬라이드 ${n} 의 잉크가 손상되었습니다.` };
    slides.set(n, strokes);
  }
  return { slides, deck: typeof o.deck === 'string' ? o.deck : '' };
}
