// Progress per exercise (which variants were attempted and solved), kept in localStorage on this
// device only. Storage may be missing, full or blocked: every access is guarded, and the card
// works without it.
import { isExerciseId, type ExerciseId } from './catalog';

export const STORAGE_KEY = 'orientation:exercises:v1';
/** At most this many variant seeds are remembered per exercise and list. */
const MAX_SEEDS = 200;

export interface ExerciseProgress {
  /** Variant seeds the student typed an answer for (0 = the slide's problem). */
  readonly attempted: readonly number[];
  /** Variant seeds whose every answer was correct. */
  readonly solved: readonly number[];
}

export type ProgressStore = Partial<Record<ExerciseId, ExerciseProgress>>;

/** The subset of Storage used here (tests pass a Map-backed fake). */
export interface StorageLike {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
}

/** window.localStorage when it can be reached, else null (private mode, sandboxed frames, Node). */
export function defaultStorage(): StorageLike | null {
  try {
    return typeof localStorage === 'undefined' ? null : localStorage;
  } catch {
    return null;
  }
}

function seeds(x: unknown): number[] {
  if (!Array.isArray(x)) return [];
  return x.filter((s): s is number => typeof s === 'number' && Number.isInteger(s) && s >= 0 && s <= 0xffffffff).slice(-MAX_SEEDS);
}

/** Reads the stored progress; anything malformed is ignored. */
export function loadProgress(storage: StorageLike | null): ProgressStore {
  if (!storage) return {};
  let raw: string | null;
  try {
    raw = storage.getItem(STORAGE_KEY);
  } catch {
    return {};
  }
  if (!raw) return {};
  let parsed: unknown;
  try {
    parsed = JSON.parse(raw);
  } catch {
    return {};
  }
  if (typeof parsed !== 'object' || parsed === null || Array.isArray(parsed)) return {};
  const out: ProgressStore = {};
  for (const [id, v] of Object.entries(parsed as Record<string, unknown>)) {
    if (!isExerciseId(id) || typeof v !== 'object' || v === null) continue;
    const r = v as Record<string, unknown>;
    out[id] = { attempted: seeds(r.attempted), solved: seeds(r.solved) };
  }
  return out;
}

/** Progress of one exercise (empty lists if none). */
export function progressOf(store: ProgressStore, id: ExerciseId): ExerciseProgress {
  return store[id] ?? { attempted: [], solved: [] };
}

function withSeed(list: readonly number[], seed: number): readonly number[] {
  return list.includes(seed) ? list : [...list, seed].slice(-MAX_SEEDS);
}

/**
 * Records that variant `seed` of `id` was attempted (and solved, if `solved`); re-reads storage
 * first so several cards never overwrite each other. Returns the exercise's new progress.
 */
export function record(storage: StorageLike | null, id: ExerciseId, seed: number, solved: boolean): ExerciseProgress {
  const store = loadProgress(storage);
  const cur = progressOf(store, id);
  const next: ExerciseProgress = {
    attempted: withSeed(cur.attempted, seed),
    solved: solved ? withSeed(cur.solved, seed) : cur.solved,
  };
  if (next.attempted === cur.attempted && next.solved === cur.solved) return cur;
  store[id] = next;
  if (storage) {
    try {
      storage.setItem(STORAGE_KEY, JSON.stringify(store));
    } catch {
      /* full or blocked: progress lasts for this page only */
    }
  }
  return next;
}
