// Ink model: pure data, no DOM. A stroke is a list of points in the slide's 1280×720 logical
// frame; a slide's ink is its strokes, kept in the shared ink document (./doc.ts) by slide id.
// Everything that comes from outside (another window, the stored document, a file) is checked here.
import { tr } from '../../i18n/text';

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

export const MIN_SIZE = 1;
export const MAX_SIZE = 64;
/** The most points one stored stroke holds; a longer stroke is kept as several (splitStroke). */
export const MAX_POINTS = 4000;
/** The most strokes a slide keeps: a further one is refused with a message. */
export const MAX_STROKES = 2000;
/** Points a little off the slide are kept (a stroke may start in the margin). */
const FRAME_MARGIN = 200;

/** Cuts a stroke of more than MAX_POINTS points into consecutive strokes that share their joints. */
export function splitStroke(stroke: Stroke): Stroke[] {
  const n = stroke.pts.length / 3;
  if (n <= MAX_POINTS) return [stroke];
  const out: Stroke[] = [];
  for (let start = 0, part = 0; start < n - 1; start += MAX_POINTS - 1, part++) {
    const pts = stroke.pts.slice(start * 3, Math.min(n, start + MAX_POINTS) * 3);
    out.push({ ...stroke, id: part ? `${stroke.id}-${part}` : stroke.id, pts });
  }
  return out;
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
  if (!Array.isArray(pts) || pts.length < 3 || pts.length % 3 || pts.length > 3 * MAX_POINTS) return null;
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

export const FILE_FORMAT = 'orientation-ink';

/** The export file: every slide's strokes by slide id, and the deck version they were drawn on. */
export function inkFile(deck: string, slides: ReadonlyMap<string, readonly Stroke[]>): object {
  const out: Record<string, readonly Stroke[]> = {};
  for (const [id, strokes] of slides) if (strokes.length) out[id] = strokes;
  return { format: FILE_FORMAT, version: 2, deck, slides: out };
}

export type ParsedFile = { slides: Map<string, Stroke[]>; deck: string } | { error: string };

/** A slide id as the deck writes them (letters, digits, hyphens). */
const SLIDE_ID = /^[a-z0-9][a-z0-9-]{0,63}$/;

/**
 * Reads an export file's text; `ids` are the deck's slide ids in order, for files of version 1
 * (by 1-based slide number). A clear Korean message when it is not one.
 */
export function parseInkFile(text: string, ids: readonly string[]): ParsedFile {
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch {
    return { error: tr('잉크 파일이 아닙니다 (JSON 형식 오류).', 'Not an ink file (invalid JSON).') };
  }
  const o = (data ?? {}) as Record<string, unknown>;
  if (o.format !== FILE_FORMAT || (o.version !== 1 && o.version !== 2) || !o.slides || typeof o.slides !== 'object')
    return { error: tr('이 덱에서 내보낸 잉크 파일이 아닙니다.', 'Not an ink file exported from this deck.') };
  const slides = new Map<string, Stroke[]>();
  for (const [key, value] of Object.entries(o.slides as Record<string, unknown>)) {
    let id = key;
    if (o.version === 1) {
      const n = Number(key);
      if (!Number.isInteger(n) || n < 1 || n > ids.length)
        return {
          error: tr(
            `슬라이드 번호 ${key} 는 이 덱에 없습니다 (1–${ids.length}).`,
            `This deck has no slide number ${key} (1–${ids.length}).`,
          ),
        };
      id = ids[n - 1];
    } else if (!SLIDE_ID.test(key))
      return { error: tr(`슬라이드 이름 ${key.slice(0, 40)} 이 올바르지 않습니다.`, `The slide name ${key.slice(0, 40)} is not valid.`) };
    const strokes = parseStrokes(value);
    if (!strokes)
      return { error: tr(`슬라이드 ${key.slice(0, 40)} 의 잉크가 손상되었습니다.`, `The ink of slide ${key.slice(0, 40)} is damaged.`) };
    slides.set(id, strokes);
  }
  return { slides, deck: typeof o.deck === 'string' ? o.deck : '' };
}
