// The deck's address: `#/N` for slide N (1-based), with an optional scene state after it,
// `#/N?key=value&…`. Parsing never fails: anything malformed lands on a valid slide with no scene
// state, and only plain strings come out. The deck (src/deck/hash.ts), the scenes
// (src/scenes/url-state.ts) and the converter page all read and write addresses through here.

export interface ParsedHash {
  /** 0-based slide index, always valid for the deck. */
  readonly index: number;
  /** Scene state from `?key=value&…` after the slide number (raw strings; the scene validates them). */
  readonly query: Readonly<SceneQuery>;
  /** False when the hash was not a well-formed `#/N` for this deck (it was corrected). */
  readonly valid: boolean;
}

/**
 * Raw scene state from a URL: one string per key, or every value in order when a key is repeated
 * (as Node's querystring does), so a scene can keep the last value that is valid for it.
 */
export type SceneQuery = Record<string, string | readonly string[]>;

const MAX_QUERY_KEYS = 16;
/** The longest value kept: the longest a scene's text parameter takes (the rotation converter's field, 600 characters). */
export const MAX_VALUE_LENGTH = 600;

/**
 * Parses `#/N` or `#/N?k=v&…` (N 1-based) for a deck of `count` slides. Anything else — empty,
 * `#/0`, `#/9999`, `#/abc`, markup — lands on the nearest valid slide: numbers clamp (at any
 * length of digits), garbage goes to slide 1. Only plain strings come out, so nothing here can execute.
 */
export function parseHash(hash: string, count: number): ParsedHash {
  const last = Math.max(0, count - 1);
  const raw = hash.startsWith('#') ? hash.slice(1) : hash;
  const qAt = raw.indexOf('?');
  let path: string;
  try {
    path = decodeURIComponent(qAt < 0 ? raw : raw.slice(0, qAt));
  } catch {
    return { index: 0, query: {}, valid: false };
  }
  const m = /^\/(-?\d+)$/.exec(path);
  if (!m) return { index: 0, query: {}, valid: path === '' || path === '/' };
  const n = Number(m[1]); // 20 digits are 1e19: still a number, still clamped
  const index = Math.min(last, Math.max(0, n - 1));
  return { index, query: qAt < 0 ? {} : parseQuery(raw.slice(qAt + 1)), valid: n >= 1 && n <= count };
}

/** `a=1&b=x&a=2` → { a: ['1', '2'], b: 'x' }, bounded in size; malformed pieces are dropped. */
export function parseQuery(q: string): SceneQuery {
  const out: SceneQuery = Object.create(null);
  for (const part of q.split('&').slice(0, MAX_QUERY_KEYS)) {
    const eq = part.indexOf('=');
    if (eq <= 0) continue;
    const key = part.slice(0, eq);
    let value: string;
    try {
      value = decodeURIComponent(part.slice(eq + 1));
    } catch {
      continue;
    }
    if (!/^[a-zA-Z][a-zA-Z0-9]{0,31}$/.test(key) || value.length > MAX_VALUE_LENGTH) continue;
    const seen = out[key];
    out[key] = seen === undefined ? value : [...(typeof seen === 'string' ? [seen] : seen), value];
  }
  return out;
}

/** The values of `query[key]` in URL order (none, one, or all of a repeated key). */
export function queryValues(query: Readonly<SceneQuery>, key: string): readonly string[] {
  const v = query[key];
  return v === undefined ? [] : typeof v === 'string' ? [v] : v;
}

/** `#/N` for 0-based `index`, with an optional scene query. */
export function formatHash(index: number, query: Readonly<SceneQuery> = {}): string {
  const q = Object.keys(query)
    .flatMap((k) => queryValues(query, k).map((v) => `${k}=${encodeURIComponent(v)}`))
    .join('&');
  return `#/${index + 1}${q ? `?${q}` : ''}`;
}
