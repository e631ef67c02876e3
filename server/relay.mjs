// @ts-check
// The class relay: a Hocuspocus server that carries the instructor's deck state (the stage and ink
// documents of a room) to students' devices, and their answers back (src/shared/class-protocol.js
// says what the documents, tokens and messages are).
//
// Who may do what is decided here, not in the deck:
// - the presenter (who holds the room's secret) writes `stage` and `ink` and reads `answers`; the
//   first presenter token on a room without an owner creates the room (sha256 of the secret kept in
//   the room's `owner` document, which no client can open);
// - a student (any random id) reads `stage` and `ink` (read-only connections), sends no awareness
//   and speaks only in stateless `answer` and `follow` messages on `stage`, which the relay checks
//   and turns into entries of `answers`; the relay tells presenters how many students there are.
// Anyone may create a room (up to maxRooms), so a presenter is trusted only with their own room.
// Every socket has a message and byte budget (a student's far smaller), a bounded number of
// documents and of messages before authentication, and a few requests for a whole document a
// minute; ws refuses a frame over the largest presenter message before buffering it.
//
// Run as a script (`npm run class`): HOST (127.0.0.1), PORT (1234), DATA (class-data/rooms.sqlite),
// REDIS_URL (optional: relays sharing one Redis serve the same rooms).

import { createHash, timingSafeEqual } from 'node:crypto';
import { mkdirSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { Server } from '@hocuspocus/server';
import { SQLite, upsertQuery, selectQuery, schema } from '@hocuspocus/extension-sqlite';
import { Redis } from '@hocuspocus/extension-redis';
import { Throttle } from '@hocuspocus/extension-throttle';
import * as decoding from 'lib0/decoding';
import * as Y from 'yjs';
import {
  ANSWERS_MAP,
  DOCS,
  MAX_PRESENTER_MESSAGE,
  MAX_STUDENT_MESSAGE,
  OWNER_DOC,
  answerKey,
  docName,
  parseDocName,
  parseStudentMessage,
  parseToken,
} from '../src/shared/class-protocol.js';

/** Hocuspocus's message types (@hocuspocus/server's MessageType; the enum is not exported as a value we want to depend on). */
const MSG = { Sync: 0, Awareness: 1, Auth: 2, QueryAwareness: 3, SyncReply: 4, Stateless: 5, BroadcastStateless: 6, Close: 7 };
/** What a student may send: sync (its writes are dropped by the read-only connection), auth, awareness queries, stateless, close. */
const STUDENT_TYPES = new Set([MSG.Sync, MSG.SyncReply, MSG.Auth, MSG.QueryAwareness, MSG.Stateless, MSG.Close]);
/** Room of slack over a student's stateless text for the framing (document name, types, lengths). */
const STUDENT_FRAMING = 512;
/** ws frame limit: the largest presenter message plus its framing; a larger frame closes the socket before it is buffered. */
const MAX_FRAME = MAX_PRESENTER_MESSAGE + 64 * 1024;
/** A deck opens three documents of a room on one socket; a few more for reconnects. */
const MAX_DOCS_PER_SOCKET = 6;
/** Messages a socket may send for documents it has not (yet) opened: Hocuspocus queues them until authentication, even after a refusal. */
const MAX_UNOPENED_MESSAGES = 64;
/**
 * Sync step 1 asks the relay for the whole document: a provider sends one per connection (and one
 * per forced sync). More in a minute is an amplification attack (a 3 MB ink document each time).
 */
const MAX_STEP1_PER_MINUTE = 6;
/** A socket whose outgoing buffer grows past this does not read what it asked for: closed. */
const MAX_BUFFERED = 32 * 1024 * 1024;
/** The transaction origin of the relay's own writes (answers): Hocuspocus stores the document, debounced. */
const RELAY_ORIGIN = 'class-relay';

/**
 * @typedef {{ perSecond: number, burst: number, bytesPerSecond: number, byteBurst: number }} Budget
 *   A token bucket of messages and one of bytes.
 * @typedef {object} RelayOptions
 * @property {string} [host] default 127.0.0.1
 * @property {number} [port] default 1234; 0 for any free port
 * @property {string} [data] the SQLite file (its folder is created); default class-data/rooms.sqlite
 * @property {string} [redisUrl] redis://host:port: relays sharing it serve the same rooms
 * @property {boolean} [quiet] no start line, no Hocuspocus banner
 * @property {number} [maxRooms] rooms (owners) the relay accepts; default 1000
 * @property {number} [maxAnswers] answers a room keeps; default 5000
 * @property {{ attempts?: number, seconds?: number, banMinutes?: number }} [throttle]
 *   document connection attempts per IP (Hocuspocus's onConnect runs once per document, and a class
 *   behind one NAT shares an IP): default 300 in 60 s, then a 1 minute ban; attempts 0 turns it off
 * @property {boolean} [trustProxy] take the client's IP from X-Forwarded-For / X-Real-IP (only behind a proxy that sets them)
 * @property {Partial<Budget>} [studentBudget] per socket until it holds a presenter document
 * @property {Partial<Budget>} [presenterBudget] per socket once it holds a presenter document
 * @property {number} [debounce] ms before a changed document is stored (default 1000; at most 5× that)
 * @property {number} [countDelay] ms the count waits for more changes (default 200)
 * @typedef {{ role: 'presenter' | 'student', id: string, room: string }} ClassContext  A connection's context.
 * @typedef {{ url: string, port: number, close: () => Promise<void>, stats: () => RelayStats }} Relay
 * @typedef {{ rooms: number, ignored: number, refusedMessages: number, terminated: number }} RelayStats
 * @typedef {import('@hocuspocus/server').Document} HDocument
 * @typedef {import('@hocuspocus/server').Connection} HConnection
 * @typedef {import('node:http').IncomingMessage} Request
 * @typedef {Awaited<ReturnType<import('@hocuspocus/server').Hocuspocus['openDirectConnection']>>} DirectConnection
 */

const STUDENT_BUDGET = { perSecond: 30, burst: 120, bytesPerSecond: 64 * 1024, byteBurst: 256 * 1024 };
const PRESENTER_BUDGET = { perSecond: 400, burst: 1500, bytesPerSecond: 2 * 1024 * 1024, byteBurst: 8 * 1024 * 1024 };

/** A refusal Hocuspocus passes on to the client (no `message`: it is not logged as an error). */
class Refusal {
  /** @param {string} reason plain text of our own, never the client's */
  constructor(reason) {
    this.reason = reason;
    this.code = 4403;
  }
}

/** @param {string} secret */
function hashSecret(secret) {
  return createHash('sha256').update(secret).digest('hex');
}

/**
 * @param {string} a
 * @param {string} b
 */
function sameHash(a, b) {
  const x = Buffer.from(a);
  const y = Buffer.from(b);
  return x.length === y.length && timingSafeEqual(x, y);
}

/** @param {Y.Doc} doc */
function readOwner(doc) {
  const h = doc.getMap('owner').get('hash');
  return typeof h === 'string' ? h : null;
}

/**
 * The document name and message type of a Hocuspocus message, or null when it does not parse.
 * @param {Uint8Array} data
 */
function peek(data) {
  try {
    const d = decoding.createDecoder(data);
    const name = decoding.readVarString(d);
    const type = decoding.readVarUint(d);
    const sub = type === MSG.Sync || type === MSG.SyncReply ? decoding.readVarUint(d) : -1;
    return { name, type, sub };
  } catch {
    return null;
  }
}

/**
 * Starts a relay; resolves once it listens.
 * @param {RelayOptions} [options]
 * @returns {Promise<Relay>}
 */
export async function createRelay(options = {}) {
  const host = options.host ?? '127.0.0.1';
  const data = options.data ?? 'class-data/rooms.sqlite';
  const maxRooms = options.maxRooms ?? 1000;
  const maxAnswers = options.maxAnswers ?? 5000;
  const countDelay = options.countDelay ?? 200;
  const debounce = options.debounce ?? 1000;
  const studentBudget = { ...STUDENT_BUDGET, ...options.studentBudget };
  const presenterBudget = { ...PRESENTER_BUDGET, ...options.presenterBudget };
  if (data !== ':memory:' && data !== '') mkdirSync(dirname(resolve(data)), { recursive: true });

  const stats = { ignored: 0, refusedMessages: 0, terminated: 0 };

  /** @type {SQLite} */
  const sqlite = new SQLite({
    database: data,
    // Awaited (the extension's own store is fire-and-forget): a shutdown waits for the write.
    store: ({ documentName, state }) =>
      new Promise((ok, fail) => {
        if (!sqlite.db) return fail(new Error('database closed'));
        sqlite.db.run(upsertQuery, { $name: documentName, $data: state }, (err) => (err ? fail(err) : ok()));
      }),
  });

  /** @type {Redis | null} */
  let redis = null;
  const redisPrefix = 'class';
  if (options.redisUrl) {
    const u = new URL(options.redisUrl);
    redis = new Redis({
      host: u.hostname || '127.0.0.1',
      port: Number(u.port) || 6379,
      prefix: redisPrefix,
      // Hocuspocus waits this long before unloading a document (so last updates cross Redis); 1 s by default.
      disconnectDelay: 300,
      ...(u.password ? { options: { password: decodeURIComponent(u.password) } } : {}),
    });
  }
  const ownersKey = `${redisPrefix}:owners`;

  const t = options.throttle ?? {};
  const throttle = new Throttle({
    throttle: t.attempts === 0 ? false : (t.attempts ?? 300),
    consideredSeconds: t.seconds ?? 60,
    banTime: t.banMinutes ?? 1,
  });

  /** Owners' hashes by room, as far as this relay knows them. */
  /** @type {Map<string, string>} */
  const owners = new Map();
  /** Room creations under way (serialized per room). */
  /** @type {Map<string, Promise<boolean>>} */
  const claims = new Map();
  let roomCount = 0;

  /**
   * Per socket: its budgets, the documents it named and opened (keyed by the upgrade request, which
   * Hocuspocus hands to the hooks).
   * @typedef {{ role: 'student' | 'presenter', tokens: number, bytes: number, at: number, names: Set<string>, open: Set<string>, unopened: number, ws: import('ws').WebSocket }} Guard
   */
  /** @type {WeakMap<Request, Guard>} */
  const guards = new WeakMap();

  /**
   * Students on each room's stage, per socket, and whether they follow.
   * @type {Map<string, { students: Map<string, { id: string, follow: boolean }>, timer: NodeJS.Timeout | null }>}
   */
  const rooms = new Map();
  /** Recent sync step 1 times per connection. */
  /** @type {WeakMap<HConnection, number[]>} */
  const step1s = new WeakMap();
  /** @type {Map<string, { dc: DirectConnection | null, ready: Promise<DirectConnection>, idle: NodeJS.Timeout | null }>} */
  const answerDocs = new Map();

  /** @param {string} sql @param {unknown[]} [params] @returns {Promise<any>} */
  const dbGet = (sql, params = []) =>
    new Promise((ok, fail) => {
      if (!sqlite.db) return fail(new Error('database closed'));
      sqlite.db.get(sql, params, (err, row) => (err ? fail(err) : ok(row)));
    });
  /** @param {string} sql @returns {Promise<void>} */
  const dbRun = (sql) =>
    new Promise((ok, fail) => {
      if (!sqlite.db) return fail(new Error('database closed'));
      sqlite.db.run(sql, (err) => (err ? fail(err) : ok()));
    });

  /**
   * The hash of a room's owner, or null when the room has none.
   * @param {string} room
   */
  async function ownerOf(room) {
    const known = owners.get(room);
    if (known) return known;
    let hash = null;
    if (redis) hash = await redis.pub.hget(ownersKey, room);
    if (!hash) {
      const name = docName(room, OWNER_DOC);
      const loaded = server.hocuspocus.documents.get(name);
      if (loaded) hash = readOwner(loaded);
      else {
        // Read the stored state, not a document: opening one for an unknown room would store an empty one.
        const row = await dbGet(selectQuery, [name]);
        if (row?.data) {
          const doc = new Y.Doc();
          Y.applyUpdate(doc, row.data);
          hash = readOwner(doc);
          doc.destroy();
        }
      }
      if (hash && redis) await redis.pub.hsetnx(ownersKey, room, hash);
    }
    if (hash) owners.set(room, hash);
    return hash;
  }

  /**
   * True if `hash` owns `room`, creating the room when it has no owner yet.
   * @param {string} room
   * @param {string} hash
   */
  async function claim(room, hash) {
    const existing = await ownerOf(room);
    if (existing) return sameHash(existing, hash);
    // Reserve the room before any await: rooms of different names are claimed concurrently.
    if (roomCount >= maxRooms) throw new Refusal('room limit reached');
    roomCount += 1;
    let kept = false;
    try {
      if (redis) {
        if ((await redis.pub.hlen(ownersKey)) >= maxRooms) throw new Refusal('room limit reached');
        // Across relays, Redis decides who was first.
        const set = await redis.pub.hsetnx(ownersKey, room, hash);
        if (!set) {
          const theirs = await redis.pub.hget(ownersKey, room);
          if (theirs) owners.set(room, theirs);
          return theirs != null && sameHash(theirs, hash);
        }
      }
      const dc = await server.hocuspocus.openDirectConnection(docName(room, OWNER_DOC), { role: 'relay' });
      await dc.transact((doc) => doc.getMap('owner').set('hash', hash));
      owners.set(room, hash);
      kept = true;
      // Storing again and unloading may wait on Redis's delay: not the presenter's business.
      dc.disconnect().catch((e) => console.error('relay: owner document', e));
    } finally {
      if (!kept) roomCount -= 1;
    }
    return true;
  }

  /** @param {string} room @param {string} hash */
  function claimSerialized(room, hash) {
    const before = claims.get(room) ?? Promise.resolve(true);
    const next = before.catch(() => false).then(() => claim(room, hash));
    claims.set(room, next);
    const clear = () => {
      if (claims.get(room) === next) claims.delete(room);
    };
    next.then(clear, clear);
    return next;
  }

  /** @param {string} room */
  function scheduleCount(room) {
    let r = rooms.get(room);
    if (!r) {
      r = { students: new Map(), timer: null };
      rooms.set(room, r);
    }
    if (r.timer) return;
    r.timer = setTimeout(() => sendCount(room), countDelay);
  }

  // With Redis, each relay counts its own students: a presenter on relay A does not hear of students on relay B.
  /** @param {string} room */
  function sendCount(room) {
    const r = rooms.get(room);
    if (!r) return;
    r.timer = null;
    /** @type {Map<string, boolean>} */
    const byId = new Map();
    for (const s of r.students.values()) byId.set(s.id, (byId.get(s.id) ?? false) || s.follow);
    const following = [...byId.values()].filter(Boolean).length;
    const doc = server.hocuspocus.documents.get(docName(room, DOCS.stage));
    const message = JSON.stringify({ t: 'count', students: byId.size, following });
    for (const c of doc?.getConnections() ?? []) if (c.context?.role === 'presenter') c.sendStateless(message);
    if (r.students.size === 0) rooms.delete(room);
  }

  /**
   * The room's answers document, kept open while answers come (closed after a minute without one).
   * @param {string} room
   */
  async function answersDoc(room) {
    let a = answerDocs.get(room);
    if (!a) {
      const entry = {
        dc: /** @type {DirectConnection | null} */ (null),
        ready: server.hocuspocus.openDirectConnection(docName(room, DOCS.answers), { role: 'relay' }),
        idle: /** @type {NodeJS.Timeout | null} */ (null),
      };
      a = entry;
      answerDocs.set(room, entry);
      entry.ready.then(
        (dc) => (entry.dc = dc),
        () => answerDocs.delete(room),
      );
    }
    const dc = await a.ready;
    if (a.idle) clearTimeout(a.idle);
    const entry = a;
    a.idle = setTimeout(() => {
      answerDocs.delete(room);
      entry.dc?.disconnect().catch((e) => console.error('relay: answers document', e));
    }, 60_000);
    a.idle.unref();
    return dc;
  }

  /**
   * @param {string} room
   * @param {string} student
   * @param {import('../src/shared/class-protocol.js').AnswerMessage} m
   */
  async function storeAnswer(room, student, m) {
    const dc = await answersDoc(room);
    const doc = dc.document;
    if (!doc) return;
    const map = doc.getMap(ANSWERS_MAP);
    const key = answerKey(m.poll, student);
    if (!map.has(key) && map.size >= maxAnswers) {
      stats.ignored += 1;
      return;
    }
    /** @type {import('../src/shared/class-protocol.js').StoredAnswer} */
    const entry = { poll: m.poll, seed: m.seed, fields: m.fields, at: Date.now() };
    // A truthy origin other than a connection: Hocuspocus broadcasts the update and stores the document (debounced).
    doc.transact(() => map.set(key, entry), RELAY_ORIGIN);
  }

  /** @type {import('@hocuspocus/server').Extension} */
  const classRules = {
    extensionName: 'class-rules',

    async onUpgrade({ request }) {
      // The throttle reads these headers first: a client must not choose its own IP.
      if (!options.trustProxy) {
        delete request.headers['x-forwarded-for'];
        delete request.headers['x-real-ip'];
      }
    },

    async onAuthenticate({ documentName, token, connectionConfig, request }) {
      const name = parseDocName(documentName);
      if (!name) throw new Refusal('bad document name');
      if (name.doc === OWNER_DOC) throw new Refusal('forbidden document');
      const who = parseToken(token);
      if (!who) throw new Refusal('bad token');
      const guard = guards.get(request);
      if (who.role === 'presenter') {
        const ok = await claimSerialized(name.room, hashSecret(who.secret));
        if (!ok) throw new Refusal('wrong secret');
        if (guard) {
          // A presenter's first sync may carry up to a whole message of ink made offline.
          if (guard.role !== 'presenter')
            Object.assign(guard, { role: 'presenter', tokens: presenterBudget.burst, bytes: presenterBudget.byteBurst });
          guard.open.add(documentName);
        }
        /** @type {ClassContext} */
        const context = { role: 'presenter', id: 'presenter', room: name.room };
        return context;
      }
      if (name.doc === DOCS.answers) throw new Refusal('forbidden document');
      if (!(await ownerOf(name.room))) throw new Refusal('unknown room');
      connectionConfig.readOnly = true;
      guard?.open.add(documentName);
      /** @type {ClassContext} */
      const context = { role: 'student', id: who.id, room: name.room };
      return context;
    },

    async connected({ documentName, context, connection }) {
      const name = parseDocName(documentName);
      if (!name || name.doc !== DOCS.stage) return;
      if (context?.role === 'student') {
        scheduleCount(name.room);
        rooms.get(name.room)?.students.set(connection.socketId, { id: context.id, follow: true });
      } else if (context?.role === 'presenter') scheduleCount(name.room);
    },

    async onDisconnect({ documentName, context, socketId }) {
      const name = parseDocName(documentName);
      if (!name) return;
      if (name.doc === DOCS.stage && context?.role === 'student') {
        rooms.get(name.room)?.students.delete(socketId);
        scheduleCount(name.room);
      }
    },

    async beforeHandleMessage({ context, update, connection }) {
      /** @type {ClassContext | undefined} */
      const who = context;
      const size = update.byteLength;
      const m = peek(update);
      if (!m) throw refuseMessage('malformed');
      if (m.sub === 0) {
        const now = Date.now();
        const seen = (step1s.get(connection) ?? []).filter((at) => now - at < 60_000);
        seen.push(now);
        step1s.set(connection, seen);
        if (seen.length > MAX_STEP1_PER_MINUTE) throw refuseMessage('too many sync requests');
      }
      if (who?.role === 'presenter') {
        if (size > MAX_PRESENTER_MESSAGE) throw refuseMessage('message too large');
        return;
      }
      if (size > MAX_STUDENT_MESSAGE + STUDENT_FRAMING) throw refuseMessage('message too large');
      if (!STUDENT_TYPES.has(m.type)) throw refuseMessage('not allowed');
    },

    async onStateless({ connection, documentName, payload }) {
      /** @type {ClassContext | undefined} */
      const who = connection.context;
      const name = parseDocName(documentName);
      if (!who || who.role !== 'student' || !name || name.doc !== DOCS.stage) {
        stats.ignored += 1;
        return;
      }
      const m = parseStudentMessage(payload);
      if (!m) {
        stats.ignored += 1;
        return;
      }
      if (m.t === 'follow') {
        const s = rooms.get(name.room)?.students.get(connection.socketId);
        if (s && s.follow !== m.on) {
          s.follow = m.on;
          scheduleCount(name.room);
        }
        return;
      }
      await storeAnswer(name.room, who.id, m);
    },
  };

  /** @param {string} reason */
  function refuseMessage(reason) {
    stats.refusedMessages += 1;
    return new Refusal(reason);
  }

  const server = new Server(
    {
      name: 'class-relay',
      address: host,
      port: options.port ?? 1234,
      quiet: true,
      // Our own signal handling (below) closes the database after the last store.
      stopOnSignals: false,
      debounce,
      maxDebounce: debounce * 5,
      extensions: [throttle, sqlite, ...(redis ? [redis] : []), classRules],
    },
    { maxPayload: MAX_FRAME },
  );

  // Per-socket budgets, before Hocuspocus reads a message (a listener put in front of its own).
  server.webSocketServer.on('connection', (/** @type {import('ws').WebSocket} */ ws, /** @type {Request} */ request) => {
    /** @type {Guard} */
    const g = {
      role: 'student',
      tokens: studentBudget.burst,
      bytes: studentBudget.byteBurst,
      at: Date.now(),
      names: new Set(),
      open: new Set(),
      unopened: 0,
      ws,
    };
    guards.set(request, g);
    ws.prependListener('message', (/** @type {Buffer} */ raw) => {
      const b = g.role === 'presenter' ? presenterBudget : studentBudget;
      const now = Date.now();
      const dt = (now - g.at) / 1000;
      g.at = now;
      g.tokens = Math.min(b.burst, g.tokens + dt * b.perSecond) - 1;
      g.bytes = Math.min(b.byteBurst, g.bytes + dt * b.bytesPerSecond) - raw.byteLength;
      const m = peek(raw);
      let bad = g.tokens < 0 || g.bytes < 0 || !m || ws.bufferedAmount > MAX_BUFFERED;
      if (m && !g.names.has(m.name)) {
        if (g.names.size >= MAX_DOCS_PER_SOCKET) bad = true;
        else g.names.add(m.name);
      }
      if (m && !g.open.has(m.name) && ++g.unopened > MAX_UNOPENED_MESSAGES) bad = true;
      if (bad && ws.readyState === ws.OPEN) {
        stats.terminated += 1;
        ws.terminate();
      }
    });
  });

  await server.listen();
  // The extension opened the database in onConfigure; its schema run may still be queued.
  await dbRun(schema);
  roomCount = (await dbGet(`SELECT COUNT(*) AS n FROM documents WHERE name LIKE '%/${OWNER_DOC}'`))?.n ?? 0;

  const port = server.address.port;
  const url = `ws://${host.includes(':') ? `[${host}]` : host}:${port}`;

  let closing = /** @type {Promise<void> | null} */ (null);
  async function close() {
    closing ??= (async () => {
      for (const r of rooms.values()) if (r.timer) clearTimeout(r.timer);
      rooms.clear();
      const open = [...answerDocs.values()];
      answerDocs.clear();
      await Promise.all(
        open.map(async (a) => {
          if (a.idle) clearTimeout(a.idle);
          const dc = await a.ready.catch(() => null);
          await dc?.disconnect();
        }),
      );
      await Promise.race([server.destroy(), new Promise((r) => setTimeout(r, 5000).unref())]);
      await new Promise((ok) => (sqlite.db ? sqlite.db.close(() => ok(undefined)) : ok(undefined)));
      sqlite.db = undefined;
    })();
    return closing;
  }

  if (!options.quiet) console.log(`class relay listening on ${url}`);
  return { url, port, close, stats: () => ({ rooms: roomCount, ...stats }) };
}

// As a script: one relay from the environment, closed cleanly on SIGINT / SIGTERM.
if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const env = process.env;
  const relay = await createRelay({
    host: env.HOST || '127.0.0.1',
    port: env.PORT ? Number(env.PORT) : 1234,
    data: env.DATA || 'class-data/rooms.sqlite',
    redisUrl: env.REDIS_URL || undefined,
    ...(env.RELAY_THROTTLE ? { throttle: { attempts: Number(env.RELAY_THROTTLE) } } : {}),
    ...(env.RELAY_DEBOUNCE ? { debounce: Number(env.RELAY_DEBOUNCE) } : {}),
  });
  const stop = () => {
    relay.close().then(
      () => process.exit(0),
      () => process.exit(1),
    );
  };
  process.once('SIGINT', stop);
  process.once('SIGTERM', stop);
}
