// Progress per exercise (which variants were attempted and solved), kept in localStorage on this
// device only. Storage may be missing, full or blocked: every access is guarded, and the card
// works without it.
//
// Saving never deletes: the stored document is read back and only this exercise's two lists are
// merged into it, so ids this build does not know (a newer or older deck) and fields it does not
// know survive. Progress only grows (sets of seeds), so two tabs merge by union: a tab re-saves
// what it recorded when another tab's save, made at the same moment, dropped it.
import { isExerciseId, type ExerciseId } from './catalog';
import { tr } from '../i18n/text';

export const STORAGE_KEY = 'orientation:exercises:v1';
/** Said once per visit when a save fails (full or blocked storage). */
export const PROGRESS_UNSAVED = tr('진도를 저장할 수 없습니다', 'Progress cannot be saved');
/** At most this many variant seeds are remembered per exercise and list. */
const MAX_SEEDS = 200;

export interface ExerciseProgress {
  /** Variant seeds the student typed an answer for (0 = the slide's problem). */
  readonly attempted: readonly number[];
  /** Variant seeds whose every answer was correct. */
  readonly solved: readonly number[];
}

export type ProgressStore = Partial<Record<ExerciseId, ExerciseProgress>>;

/** Shows the student a message outside the card (the deck's notices); the same id is shown once at a time. */
export type Notify = (notice: { readonly id: string; readonly text: string }) => void;

/** The subset of Storage used here (tests pass a Map-backed fake). */
export interface StorageLike {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
}

type List = 'attempted' | 'solved';
type StoredDocument = Record<string, unknown>;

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

/** A JSON object (not null, not an array). */
export const isRecord = (x: unknown): x is Record<string, unknown> => typeof x === 'object' && x !== null && !Array.isArray(x);

/** The stored JSON document as it is (unknown ids and fields included); {} if absent or malformed. */
function parseDocument(raw: string | null): StoredDocument {
  if (!raw) return {};
  try {
    const parsed: unknown = JSON.parse(raw);
    return isRecord(parsed) ? parsed : {};
  } catch {
    return {};
  }
}

/** The JSON object stored under `key` as it is; {} if absent, malformed or unreadable (blocked storage). Drafts are read so too. */
export function readDocument(storage: StorageLike, key = STORAGE_KEY): StoredDocument {
  try {
    return parseDocument(storage.getItem(key));
  } catch {
    return {};
  }
}

/** The known exercises of a stored document, validated. */
function storeOf(doc: StoredDocument): ProgressStore {
  const out: ProgressStore = {};
  for (const [id, v] of Object.entries(doc)) {
    if (!isExerciseId(id) || !isRecord(v)) continue;
    out[id] = { attempted: seeds(v.attempted), solved: seeds(v.solved) };
  }
  return out;
}

/** Reads the stored progress; anything malformed is ignored. */
export function loadProgress(storage: StorageLike | null): ProgressStore {
  return storage ? storeOf(readDocument(storage)) : {};
}

/** Progress of one exercise (empty lists if none). */
export function progressOf(store: ProgressStore, id: ExerciseId): ExerciseProgress {
  return store[id] ?? { attempted: [], solved: [] };
}

function withSeeds(list: readonly number[], add: Iterable<number>): readonly number[] {
  const extra = [...add].filter((s, i, all) => !list.includes(s) && all.indexOf(s) === i);
  return extra.length ? [...list, ...extra].slice(-MAX_SEEDS) : list;
}

/**
 * Seeds this page recorded that no other tab's save has been seen to contain yet, per storage:
 * they are merged into every save, and re-saved if a concurrent save from another tab drops them.
 */
const unconfirmed = new WeakMap<StorageLike, Map<ExerciseId, Record<List, Set<number>>>>();
let warned = false;

function pendingOf(storage: StorageLike, id: ExerciseId): Record<List, Set<number>> {
  let byId = unconfirmed.get(storage);
  if (!byId) {
    unconfirmed.set(storage, (byId = new Map()));
    if (storage === defaultStorage()) watchOtherTabs(storage);
  }
  let p = byId.get(id);
  if (!p) byId.set(id, (p = { attempted: new Set(), solved: new Set() }));
  return p;
}

/** Merges this page's unconfirmed seeds into the stored document and writes it; the merged store. */
function save(storage: StorageLike, notify: Notify): ProgressStore {
  const doc = readDocument(storage);
  let changed = false;
  for (const [id, p] of unconfirmed.get(storage) ?? []) {
    const entry: Record<string, unknown> = isRecord(doc[id]) ? { ...doc[id] } : {};
    for (const list of ['attempted', 'solved'] as const) {
      const before = seeds(entry[list]);
      const after = withSeeds(before, p[list]);
      if (after !== before || !Array.isArray(entry[list])) changed = true;
      entry[list] = after;
    }
    doc[id] = entry;
  }
  if (changed) write(storage, JSON.stringify(doc), notify);
  return storeOf(doc);
}

function write(storage: StorageLike, value: string, notify: Notify): void {
  try {
    storage.setItem(STORAGE_KEY, value);
  } catch (e) {
    reportUnsaved(e, notify);
  }
}

/**
 * A save failed (full or blocked storage): progress and typed answers last for this page only.
 * Said once per visit, for progress and answers alike (drafts.ts reports here too).
 */
export function reportUnsaved(e: unknown, notify: Notify): void {
  if (warned) return;
  warned = true;
  const full = e instanceof Error && /quota/i.test(`${e.name} ${e.message}`);
  const why = full
    ? tr('브라우저 저장 공간이 가득 찼습니다', "the browser's storage is full")
    : tr('이 브라우저가 저장을 막았습니다', 'this browser blocked storage');
  notify({
    id: 'progress-unsaved',
    text: tr(
      `${PROGRESS_UNSAVED}: ${why}. 이 탭을 닫으면 이번에 푼 기록과 입력한 답은 사라집니다.`,
      `${PROGRESS_UNSAVED}: ${why}. When you close this tab, this session's record and the answers you typed are lost.`,
    ),
  });
}

/**
 * Another tab saved: seeds of ours its save contains are confirmed, those it dropped are saved
 * again (unless its list is full: then the cap, not a race, dropped them).
 */
function onOtherTab(storage: StorageLike, newValue: string | null): void {
  const theirs = storeOf(parseDocument(newValue));
  let missing = false;
  for (const [id, p] of unconfirmed.get(storage) ?? []) {
    const t = progressOf(theirs, id);
    for (const list of ['attempted', 'solved'] as const)
      for (const s of p[list]) {
        if (t[list].includes(s) || t[list].length >= MAX_SEEDS) p[list].delete(s);
        else missing = true;
      }
  }
  if (missing) save(storage, () => {}); // a failure was said when this page first saved
}

function watchOtherTabs(storage: StorageLike): void {
  if (typeof window === 'undefined') return;
  window.addEventListener('storage', (e) => {
    if (e.key === STORAGE_KEY || e.key === null) onOtherTab(storage, e.key === null ? null : e.newValue);
  });
}

/**
 * Records that variant `seed` of `id` was attempted (and solved, if `solved`), merging into what
 * is stored (other exercises, other tabs, unknown data stay). Returns the exercise's new progress.
 * A save that fails (full or blocked storage) is told to `notify`, once per visit.
 */
export function record(
  storage: StorageLike | null,
  id: ExerciseId,
  seed: number,
  solved: boolean,
  notify: Notify = () => {},
): ExerciseProgress {
  if (!storage) return { attempted: [seed], solved: solved ? [seed] : [] };
  const p = pendingOf(storage, id);
  remember(p.attempted, seed);
  if (solved) remember(p.solved, seed);
  return progressOf(save(storage, notify), id);
}

/** Adds `seed` as the newest of `set`, forgetting the oldest beyond the cap. */
function remember(set: Set<number>, seed: number): void {
  set.delete(seed);
  set.add(seed);
  if (set.size > MAX_SEEDS) set.delete(set.values().next().value!);
}
