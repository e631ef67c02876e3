// What a card shows, kept across a reload: per exercise, the variant on screen (its seed) and the
// answers typed into its fields, in localStorage on this device only. Guarded like progress.ts:
// storage may be missing, full or blocked, and the card works without it; a failed save is said
// once per visit (progress.ts's notice).
//
// Stored document: { "<exercise id>": { "seed": 123, "answers": { "<group id>": ["0.5", "", …] } } }.
// A save rewrites only its own exercise's entry: other exercises, ids this build does not know
// and fields it does not know stay. Two tabs on one exercise: the last to type wins.
import type { ExerciseId } from './catalog';
import { isRecord, readDocument, reportUnsaved, type Notify, type StorageLike } from './progress';

export const DRAFTS_KEY = 'orientation:exercises:answers:v1';
/** A field longer than this is not kept (a stray paste; the parser refuses it anyway). */
export const MAX_DRAFT_FIELD = 1000;

export interface Draft {
  /** The variant on screen: 0 = the slide's problem, else a "새 문제" seed. */
  readonly seed: number;
  /** Typed text per answer group id, one string per field. */
  readonly answers: Readonly<Record<string, readonly string[]>>;
}

const isSeed = (x: unknown): x is number => typeof x === 'number' && Number.isInteger(x) && x >= 0 && x <= 0xffffffff;

/** The fields of one group as stored: strings only, none too long, at most 8. */
function fields(x: unknown): string[] | null {
  if (!Array.isArray(x) || x.length > 8) return null;
  return x.map((s) => (typeof s === 'string' && s.length <= MAX_DRAFT_FIELD ? s : ''));
}

/** The stored draft of exercise `id`, validated; null if there is none (or no storage). */
export function loadDraft(storage: StorageLike | null, id: ExerciseId): Draft | null {
  if (!storage) return null;
  const entry = readDocument(storage, DRAFTS_KEY)[id];
  if (!isRecord(entry) || !isSeed(entry.seed)) return null;
  const answers: Record<string, string[]> = {};
  if (isRecord(entry.answers)) {
    for (const [gid, v] of Object.entries(entry.answers)) {
      const f = fields(v);
      if (f) answers[gid] = f;
    }
  }
  return { seed: entry.seed, answers };
}

/**
 * Stores what exercise `id` shows. The slide's problem with nothing typed is nothing to keep: its
 * entry goes. Unchanged drafts are not written again.
 */
export function saveDraft(storage: StorageLike | null, id: ExerciseId, draft: Draft, notify: Notify = () => {}): void {
  if (!storage) return;
  const doc = readDocument(storage, DRAFTS_KEY);
  const answers: Record<string, string[]> = {};
  for (const [gid, v] of Object.entries(draft.answers)) {
    const kept = v.map((s) => (s.length <= MAX_DRAFT_FIELD ? s : ''));
    if (kept.some((s) => s !== '')) answers[gid] = kept;
  }
  const empty = draft.seed === 0 && Object.keys(answers).length === 0;
  const before = JSON.stringify(doc[id] ?? null);
  const previous = isRecord(doc[id]) ? (doc[id] as Record<string, unknown>) : {};
  if (empty) delete doc[id];
  else doc[id] = { ...previous, seed: draft.seed >>> 0, answers };
  if (JSON.stringify(doc[id] ?? null) === before) return;
  try {
    storage.setItem(DRAFTS_KEY, JSON.stringify(doc));
  } catch (e) {
    reportUnsaved(e, notify);
  }
}
