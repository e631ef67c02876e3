// The stage: what every window of a lecture shows, as values of one Y.Map in the stage document
// (src/deck/sync.ts keeps it). Values from another window are checked here before use.

/** Where the lecture is: slide (by id, its number as a hint), step, and the slide's scene state. */
export interface Position {
  /** The deck version of the window that wrote it: windows of other versions do not follow it. */
  readonly v: string;
  /** The slide's stable id. */
  readonly id: string;
  /** Its 0-based index in the writer's deck. */
  readonly index: number;
  readonly step: number;
  /** The scene state in the slide's URL (`a=1&b=2`, '' for the slide's own values). */
  readonly q: string;
}

/** The origin of the changes a class makes to a student's own documents: the lecture's, from the instructor's device. */
export const LECTURE_ORIGIN = Symbol('lecture');

/** The stage's keys. */
export const STAGE = { position: 'position', focus: 'focus', black: 'black', poll: 'poll' } as const;

const MAX_ID = 64;
const MAX_QUERY = 4096;
const MAX_STEPS = 1000;

/** A position from another window, or null when it is not one (bounded strings, integers in range). */
export function parsePosition(x: unknown): Position | null {
  if (!x || typeof x !== 'object') return null;
  const o = x as Record<string, unknown>;
  const okString = (s: unknown, max: number): s is string => typeof s === 'string' && s.length <= max;
  const okInt = (n: unknown, max: number): n is number => Number.isInteger(n) && (n as number) >= 0 && (n as number) <= max;
  if (!okString(o.v, MAX_ID) || !okString(o.id, MAX_ID) || !okString(o.q, MAX_QUERY)) return null;
  if (!okInt(o.index, 100_000) || !okInt(o.step, MAX_STEPS)) return null;
  return { v: o.v, id: o.id, index: o.index, step: o.step, q: o.q };
}

/** The focused slide's id from another window ('' for none), or null when it is not one. */
export function parseSlideId(x: unknown): string | null {
  return typeof x === 'string' && x.length <= MAX_ID ? x : null;
}

/** The class poll on the stage: which exercise (and part) the class answers, and whether the result is shown. */
export interface PollState {
  /** A new id each time a poll opens (students' answers are kept per poll). */
  readonly id: string;
  readonly exercise: string;
  /** The slide's id. */
  readonly slide: string;
  /** Which part of the exercise the histogram counts. */
  readonly part: number;
  /** The result is on the projector (and the students' screens). */
  readonly shown: boolean;
  /** The tally, written by the presenter's windows while shown. */
  readonly result?: PollResult;
}

export interface PollResult {
  readonly total: number;
  readonly bins: readonly { readonly id: string; readonly label: string; readonly right: boolean; readonly count: number }[];
}

const MAX_BINS = 16;

/** A poll from the stage, or null when it is not one. */
export function parsePoll(x: unknown): PollState | null {
  if (!x || typeof x !== 'object') return null;
  const o = x as Record<string, unknown>;
  const okString = (s: unknown): s is string => typeof s === 'string' && s.length > 0 && s.length <= MAX_ID;
  if (!okString(o.id) || !okString(o.exercise) || !okString(o.slide) || typeof o.shown !== 'boolean') return null;
  if (!Number.isInteger(o.part) || (o.part as number) < 0 || (o.part as number) > 16) return null;
  const result = parseResult(o.result);
  return { id: o.id, exercise: o.exercise, slide: o.slide, part: o.part as number, shown: o.shown, ...(result ? { result } : {}) };
}

function parseResult(x: unknown): PollResult | null {
  if (!x || typeof x !== 'object') return null;
  const o = x as Record<string, unknown>;
  const count = (n: unknown): n is number => Number.isSafeInteger(n) && (n as number) >= 0;
  if (!count(o.total) || !Array.isArray(o.bins) || o.bins.length > MAX_BINS) return null;
  const bins: PollResult['bins'][number][] = [];
  for (const b of o.bins as unknown[]) {
    const e = (b ?? {}) as Record<string, unknown>;
    if (typeof e.id !== 'string' || e.id.length > MAX_ID || typeof e.label !== 'string' || e.label.length > 40) return null;
    if (typeof e.right !== 'boolean' || !count(e.count)) return null;
    bins.push({ id: e.id, label: e.label, right: e.right, count: e.count });
  }
  return { total: o.total, bins };
}
