// @ts-check
// The class link's protocol: what the deck (src/class/) and the relay (server/relay.mjs) say to
// each other over Hocuspocus. Plain JavaScript so that the relay, which Node runs as it is, and the
// deck, which Vite bundles, share one copy of the names, shapes and limits.
//
// A room is a lecture given once: its id is 128 random bits or more (base64url). It has three
// Yjs documents, named `${room}/${doc}`:
// - `stage`: the deck's stage map (src/shared/stage.ts: position, focus, black, poll). The
//   presenter writes; students read. Its awareness carries the presenter's laser and live stroke.
// - `ink`: every slide's strokes (src/deck/ink/doc.ts). The presenter writes; students read.
// - `answers`: the students' answers, one per student and poll; only the relay writes it (from a
//   student's `answer` message) and only the presenter reads it.
// and one the relay keeps to itself, `owner`: a hash of the presenter's secret.
//
// Tokens (Hocuspocus's `token`): the presenter's secret, which never leaves the presenter's
// browser but for the relay; or a student's own random id (the key of their answers).
// Students speak only in stateless messages on the stage document (`answer`, `follow`); the relay
// tells presenter connections how many students there are (`count`).

/** The documents of a room. */
export const DOCS = /** @type {const} */ ({ stage: 'stage', ink: 'ink', answers: 'answers' });
/** The relay's own document of a room (no client may open it). */
export const OWNER_DOC = 'owner';

/** A room id, a presenter secret or a student id: base64url, 128 bits (22 characters) or more. */
const ID = /^[A-Za-z0-9_-]{22,64}$/;

/** The largest stateless message a student may send (an answer of every field of a card). */
export const MAX_STUDENT_MESSAGE = 4096;
/** The largest message a presenter may send: the first sync of a whole lecture's ink (300 strokes are 3.4 MB). */
export const MAX_PRESENTER_MESSAGE = 8 * 1024 * 1024;
/** Per answer: groups (a card's parts), fields per group, characters per field. */
export const MAX_PARTS = 8;
export const MAX_FIELDS = 4;
export const MAX_FIELD_CHARS = 64;

/**
 * True if `s` can be a room id, a secret or a student id.
 * @param {unknown} s
 * @returns {s is string}
 */
export function isId(s) {
  return typeof s === 'string' && ID.test(s);
}

/** A new id of 144 random bits (24 base64url characters). */
export function newId() {
  const bytes = new Uint8Array(18);
  globalThis.crypto.getRandomValues(bytes);
  let s = '';
  for (const b of bytes) s += String.fromCharCode(b);
  return btoa(s).replaceAll('+', '-').replaceAll('/', '_');
}

/**
 * The name of a room's document.
 * @param {string} room
 * @param {string} doc
 */
export function docName(room, doc) {
  return `${room}/${doc}`;
}

/**
 * A document's room and kind, or null when the name is not one of a room's documents.
 * @param {unknown} name
 * @returns {{ room: string, doc: 'stage' | 'ink' | 'answers' | 'owner' } | null}
 */
export function parseDocName(name) {
  if (typeof name !== 'string') return null;
  const slash = name.indexOf('/');
  const room = name.slice(0, slash);
  const doc = name.slice(slash + 1);
  if (slash < 0 || !isId(room)) return null;
  if (doc === DOCS.stage || doc === DOCS.ink || doc === DOCS.answers || doc === OWNER_DOC) return { room, doc };
  return null;
}

/** @param {string} secret */
export function presenterToken(secret) {
  return JSON.stringify({ role: 'presenter', secret });
}

/** @param {string} id */
export function studentToken(id) {
  return JSON.stringify({ role: 'student', id });
}

/**
 * Who a token says its holder is, or null when it is not a token.
 * @param {unknown} token
 * @returns {{ role: 'presenter', secret: string } | { role: 'student', id: string } | null}
 */
export function parseToken(token) {
  if (typeof token !== 'string' || token.length > 256) return null;
  let o;
  try {
    o = JSON.parse(token);
  } catch {
    return null;
  }
  if (!o || typeof o !== 'object') return null;
  if (o.role === 'presenter' && isId(o.secret)) return { role: 'presenter', secret: o.secret };
  if (o.role === 'student' && isId(o.id)) return { role: 'student', id: o.id };
  return null;
}

/**
 * @typedef {{ t: 'answer', poll: string, seed: number, fields: string[][] }} AnswerMessage
 *   A student's answer to the open poll: the card's fields as typed, per part, and the problem's seed.
 * @typedef {{ t: 'follow', on: boolean }} FollowMessage  Whether the student follows the presenter now.
 * @typedef {{ t: 'count', students: number, following: number }} CountMessage  The relay's count, for presenters.
 */

/** @param {AnswerMessage | FollowMessage} m */
export function encodeStudentMessage(m) {
  return JSON.stringify(m);
}

/**
 * A student's stateless message, or null when it is not one (bounded sizes, known shapes).
 * @param {unknown} s
 * @returns {AnswerMessage | FollowMessage | null}
 */
export function parseStudentMessage(s) {
  if (typeof s !== 'string' || s.length > MAX_STUDENT_MESSAGE) return null;
  let o;
  try {
    o = JSON.parse(s);
  } catch {
    return null;
  }
  if (!o || typeof o !== 'object') return null;
  if (o.t === 'follow' && typeof o.on === 'boolean') return { t: 'follow', on: o.on };
  if (o.t !== 'answer' || !isId(o.poll) || !Number.isSafeInteger(o.seed) || o.seed < 0) return null;
  const f = o.fields;
  if (!Array.isArray(f) || f.length === 0 || f.length > MAX_PARTS) return null;
  for (const part of f) {
    if (!Array.isArray(part) || part.length > MAX_FIELDS) return null;
    if (!part.every((x) => typeof x === 'string' && x.length <= MAX_FIELD_CHARS)) return null;
  }
  return { t: 'answer', poll: o.poll, seed: o.seed, fields: f.map((/** @type {string[]} */ p) => [...p]) };
}

/**
 * The relay's count, or null when it is not one.
 * @param {unknown} s
 * @returns {CountMessage | null}
 */
export function parseCount(s) {
  if (typeof s !== 'string' || s.length > 256) return null;
  try {
    const o = JSON.parse(s);
    const ok = (/** @type {unknown} */ n) => Number.isSafeInteger(n) && /** @type {number} */ (n) >= 0;
    if (o && o.t === 'count' && ok(o.students) && ok(o.following)) return { t: 'count', students: o.students, following: o.following };
  } catch {
    /* not JSON: not a count */
  }
  return null;
}

/** The answers document's map, and an entry's key: one per poll and student (a new answer replaces the old). */
export const ANSWERS_MAP = 'answers';

/**
 * @param {string} poll
 * @param {string} student
 */
export function answerKey(poll, student) {
  return `${poll}/${student}`;
}

/**
 * @typedef {{ poll: string, seed: number, fields: string[][], at: number }} StoredAnswer
 *   An entry of the answers map, as the relay writes it (`at`: epoch ms).
 */
