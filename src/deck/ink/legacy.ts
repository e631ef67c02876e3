// Ink kept by an older version of the deck: one localStorage key per slide number,
// `orientation:ink:<version>:<n>`, where <version> hashes the slide titles and step counts. It is
// moved into the ink document once: a key of this deck's own titles goes to its slide's id; a key of
// another version, whose numbers no longer name slides, to an id of its own (`legacy-<version>-<n>`),
// kept and exported, never shown on a wrong slide. A key that does not read is left where it is.
// The keys stay in localStorage (the document records which were moved, so none moves twice).
import type * as Y from 'yjs';
import { parseStroke, type Stroke } from './model';

export const LEGACY_PREFIX = 'orientation:ink:';

/** localStorage, or null where it is blocked (some private modes). */
function storage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

/** The old keys, with the version and slide number each names. */
export function legacyKeys(): { key: string; version: string; n: number }[] {
  const s = storage();
  const out: { key: string; version: string; n: number }[] = [];
  for (let i = 0; s && i < s.length; i++) {
    const m = /^orientation:ink:([a-z0-9]{1,16}):(\d{1,5})$/.exec(s.key(i) ?? '');
    if (m) out.push({ key: m[0], version: m[1], n: Number(m[2]) });
  }
  return out;
}

/** The old version name of a deck: its slide titles and step counts (FNV-1a), as the old store computed it. */
export function legacyVersion(slides: readonly { title: string; steps: number }[]): string {
  let h = 0x811c9dc5;
  const text = `${slides.length}\n${slides.map((s) => `${s.title}|${s.steps}`).join('\n')}`;
  for (let i = 0; i < text.length; i++) h = Math.imul(h ^ text.charCodeAt(i), 0x01000193);
  return (h >>> 0).toString(36);
}

/** The strokes of an old entry (each checked; a bad one is skipped), or null when the entry does not read. */
export function legacyStrokes(text: string | null): Stroke[] | null {
  let o: unknown;
  try {
    o = JSON.parse(text ?? '');
  } catch {
    return null;
  }
  const list = (o as { strokes?: unknown } | null)?.strokes;
  if (!Array.isArray(list)) return null;
  return list.map(parseStroke).filter((s): s is Stroke => s !== null);
}

export interface Migration {
  /** Slides moved, by id. */
  readonly moved: number;
  /** Entries of another version kept under ids of their own. */
  readonly kept: number;
  /** Entries that did not read, left in localStorage. */
  readonly damaged: number;
}

/**
 * Moves the old entries not yet moved into `doc` through `add`; `ids` are this deck's slide ids and
 * `version` its old version name.
 */
export function migrateLegacyInk(
  doc: Y.Doc,
  ids: readonly string[],
  version: string,
  add: (slide: string, strokes: readonly Stroke[]) => void,
): Migration {
  const done = doc.getMap<boolean>('legacy-moved');
  const s = storage();
  let moved = 0;
  let kept = 0;
  let damaged = 0;
  for (const { key, version: v, n } of legacyKeys()) {
    if (done.get(key)) continue;
    const strokes = legacyStrokes(s?.getItem(key) ?? null);
    if (!strokes) {
      damaged++;
      continue;
    }
    const own = v === version && n >= 1 && n <= ids.length;
    doc.transact(() => {
      if (strokes.length) add(own ? ids[n - 1] : `legacy-${v}-${n}`, strokes);
      done.set(key, true);
    });
    if (own) moved++;
    else kept++;
  }
  return { moved, kept, damaged };
}
