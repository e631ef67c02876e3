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

/** The stage's keys. */
export const STAGE = { position: 'position', focus: 'focus', black: 'black' } as const;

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
