// @ts-check
// The class link's benchmark (`npm run bench:class`): a relay process, one presenter and 300
// students (real HocuspocusProviders over loopback, in this process), then two relays through a
// redis-server of its own. Prints a table of figures beside their goals; it is not a test.
//
// Latencies are measured in this process, from the presenter's write to the moment the last student's
// document holds it, so they include the 300 clients' own decoding on this (2-core) machine.
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { HocuspocusProvider, HocuspocusProviderWebsocket } from '@hocuspocus/provider';
import WebSocket from 'ws';
import * as Y from 'yjs';
import { DOCS, docName, newId, presenterToken, studentToken } from '../src/shared/class-protocol.js';

const STUDENTS = Number(process.env.STUDENTS ?? 300);
const CHANGES = 30;
const STROKES = 30;
const FILL = 300;
const LATE = 10;
const ROOT = new URL('../', import.meta.url).pathname;

const sleep = (/** @type {number} */ ms) => new Promise((r) => setTimeout(r, ms));

/** @returns {Promise<number>} */
function freePort() {
  return new Promise((ok, fail) => {
    const s = createServer();
    s.once('error', fail);
    s.listen(0, '127.0.0.1', () => {
      const a = s.address();
      const port = typeof a === 'object' && a ? a.port : 0;
      s.close(() => ok(port));
    });
  });
}

/**
 * @template T
 * @param {() => T} f
 * @param {number} ms
 * @param {string} what
 * @returns {Promise<T>}
 */
async function until(f, ms, what) {
  const end = Date.now() + ms;
  for (;;) {
    const v = f();
    if (v) return v;
    if (Date.now() > end) throw new Error(`timed out waiting for ${what}`);
    await sleep(2);
  }
}

/**
 * A relay process; resolves once it listens.
 * @param {Record<string, string>} env
 */
async function spawnRelay(env) {
  const port = await freePort();
  const proc = spawn(process.execPath, ['server/relay.mjs'], {
    cwd: ROOT,
    env: { ...process.env, HOST: '127.0.0.1', PORT: String(port), RELAY_THROTTLE: '0', ...env },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let out = '';
  proc.stdout?.on('data', (d) => (out += d));
  proc.stderr?.on('data', (d) => (out += d));
  await until(() => /ws:\/\/\S+/.test(out) || proc.exitCode != null, 15_000, 'the relay');
  if (proc.exitCode != null) throw new Error(out);
  return {
    url: `ws://127.0.0.1:${port}`,
    rssMB: () => Number(/VmRSS:\s+(\d+)/.exec(readFileSync(`/proc/${proc.pid}/status`, 'utf8'))?.[1]) / 1024,
    stop: () =>
      new Promise((r) => {
        if (proc.exitCode != null) return r(undefined);
        proc.once('exit', r);
        proc.kill('SIGTERM');
      }),
  };
}

async function startRedis() {
  const bin =
    spawnSync('sh', ['-c', 'command -v redis-server'], { encoding: 'utf8' }).stdout.trim() ||
    (existsSync('/usr/bin/redis-server') ? '/usr/bin/redis-server' : '');
  if (!bin) return null;
  const port = await freePort();
  const proc = spawn(bin, ['--port', String(port), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'], {
    stdio: ['ignore', 'pipe', 'ignore'],
  });
  let out = '';
  proc.stdout?.on('data', (d) => (out += d));
  await until(() => /ready to accept connections/i.test(out) || proc.exitCode != null, 10_000, 'redis-server');
  if (proc.exitCode != null) return null;
  return {
    url: `redis://127.0.0.1:${port}`,
    stop: () =>
      new Promise((r) => {
        if (proc.exitCode != null) return r(undefined);
        proc.once('exit', r);
        proc.kill('SIGTERM');
      }),
  };
}

/**
 * One device: a socket and a provider per document, all synced.
 * @param {string} url
 * @param {string} room
 * @param {string[]} docs
 * @param {string} token
 */
async function device(url, room, docs, token) {
  const socket = new HocuspocusProviderWebsocket({ url, WebSocketPolyfill: WebSocket });
  /** @type {Record<string, Y.Doc>} */
  const byDoc = {};
  const providers = await Promise.all(
    docs.map(
      (doc) =>
        new Promise((ok, fail) => {
          const document = new Y.Doc();
          byDoc[doc] = document;
          const p = new HocuspocusProvider({
            websocketProvider: socket,
            name: docName(room, doc),
            token,
            document,
            awareness: null,
            onSynced: () => ok(p),
            onAuthenticationFailed: ({ reason }) => fail(new Error(reason)),
          });
          p.attach();
        }),
    ),
  );
  return {
    docs: byDoc,
    destroy() {
      for (const p of providers) /** @type {HocuspocusProvider} */ (p).destroy();
      socket.destroy();
    },
  };
}

/** @param {number[]} xs @param {number} q */
function quantile(xs, q) {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.max(0, Math.ceil(q * s.length) - 1))];
}

/** @param {number} kb */
function stroke(kb) {
  // Points as a string of numbers, like a serialized stroke: ~kb KB.
  let s = '';
  while (s.length < kb * 1024) s += `${(Math.random() * 1000).toFixed(2)},`;
  return { slide: 's1', color: '#e33', width: 3, points: s };
}

/**
 * Connects `n` students in batches.
 * @param {string} url
 * @param {string} room
 * @param {string[]} docs
 * @param {number} n
 */
async function students(url, room, docs, n) {
  const all = [];
  for (let i = 0; i < n; i += 25) {
    const batch = [];
    for (let k = i; k < Math.min(n, i + 25); k++) batch.push(device(url, room, docs, studentToken(newId())));
    all.push(...(await Promise.all(batch)));
  }
  return all;
}

/**
 * The time from a write until every student holds it.
 * @param {() => void} write
 * @param {() => boolean} everyone
 */
async function fanOut(write, everyone) {
  const t0 = performance.now();
  write();
  await until(everyone, 10_000, 'every student');
  return performance.now() - t0;
}

/** @type {{ name: string, value: string, goal: string, ok: boolean }[]} */
const rows = [];
/**
 * @param {string} name
 * @param {number} value
 * @param {string} unit
 * @param {number} goal
 */
const row = (name, value, unit, goal) =>
  rows.push({ name, value: `${value.toFixed(1)} ${unit}`, goal: `≤ ${goal} ${unit}`, ok: value <= goal });
/** @param {string} name @param {number} value @param {string} unit */
const info = (name, value, unit) => rows.push({ name, value: `${value.toFixed(1)} ${unit}`, goal: '', ok: true });

const tmp = mkdtempSync(join(tmpdir(), 'class-bench-'));
try {
  // One relay, one presenter, STUDENTS students on stage and ink.
  const relay = await spawnRelay({ DATA: join(tmp, 'a.sqlite') });
  const room = newId();
  const secret = newId();
  const presenter = await device(relay.url, room, [DOCS.stage, DOCS.ink], presenterToken(secret));
  const stage = presenter.docs[DOCS.stage].getMap('stage');
  const ink = presenter.docs[DOCS.ink].getMap('strokes');
  stage.set('position', { v: 'bench', id: 's0', index: 0, step: 0, q: '' });
  const t0 = performance.now();
  const crowd = await students(relay.url, room, [DOCS.stage, DOCS.ink], STUDENTS);
  info(`${STUDENTS} students connected and synced`, (performance.now() - t0) / 1000, 's');

  const changes = [];
  for (let i = 1; i <= CHANGES; i++) {
    changes.push(
      await fanOut(
        () => stage.set('position', { v: 'bench', id: `s${i}`, index: i, step: 0, q: '' }),
        () =>
          crowd.every(
            (s) => /** @type {{ index: number } | undefined} */ (s.docs[DOCS.stage].getMap('stage').get('position'))?.index === i,
          ),
      ),
    );
    await sleep(50);
  }
  info('slide change → all students, p50', quantile(changes, 0.5), 'ms');
  row('slide change → all students, p95', quantile(changes, 0.95), 'ms', 100);
  info('slide change → all students, max', Math.max(...changes), 'ms');

  const strokes = [];
  for (let i = 0; i < STROKES; i++) {
    const id = `b${i}`;
    const kb = 2 + Math.random() * 18;
    strokes.push(
      await fanOut(
        () => ink.set(id, stroke(kb)),
        () => crowd.every((s) => s.docs[DOCS.ink].getMap('strokes').has(id)),
      ),
    );
    await sleep(50);
  }
  info('ink stroke (2–20 KB) → all students, p50', quantile(strokes, 0.5), 'ms');
  row('ink stroke (2–20 KB) → all students, p95', quantile(strokes, 0.95), 'ms', 150);
  row(`relay RSS with ${STUDENTS} students`, relay.rssMB(), 'MB', 200);

  // A late joiner into a room of FILL strokes (the crowd gone, so the fill does not fan out to it).
  for (const s of crowd) s.destroy();
  for (let i = STROKES; i < FILL; i++) ink.set(`b${i}`, stroke(2 + Math.random() * 18));
  await sleep(1000);
  const inkBytes = Y.encodeStateAsUpdate(presenter.docs[DOCS.ink]).byteLength;
  const late = [];
  for (let i = 0; i < LATE; i++) {
    const t = performance.now();
    const d = await device(relay.url, room, [DOCS.stage, DOCS.ink], studentToken(newId()));
    late.push(performance.now() - t);
    if (d.docs[DOCS.ink].getMap('strokes').size !== FILL) throw new Error('late joiner without every stroke');
    d.destroy();
  }
  info(`late joiner: connect → synced (stage + ${FILL} strokes, ${(inkBytes / 1e6).toFixed(1)} MB), median`, quantile(late, 0.5), 'ms');
  row(`late joiner, max of ${LATE}`, Math.max(...late), 'ms', 300);
  presenter.destroy();
  await relay.stop();

  // Two relays through Redis: the presenter on A, the students on B.
  const redis = await startRedis();
  if (!redis) rows.push({ name: 'slide change across two relays (Redis)', value: 'skipped', goal: 'redis-server not installed', ok: true });
  else {
    const a = await spawnRelay({ DATA: join(tmp, 'ra.sqlite'), REDIS_URL: redis.url });
    const b = await spawnRelay({ DATA: join(tmp, 'rb.sqlite'), REDIS_URL: redis.url });
    const room2 = newId();
    const p2 = await device(a.url, room2, [DOCS.stage], presenterToken(newId()));
    const stage2 = p2.docs[DOCS.stage].getMap('stage');
    stage2.set('position', { v: 'bench', id: 's0', index: 0, step: 0, q: '' });
    const crowd2 = await students(b.url, room2, [DOCS.stage], STUDENTS);
    const across = [];
    for (let i = 1; i <= CHANGES; i++) {
      across.push(
        await fanOut(
          () => stage2.set('position', { v: 'bench', id: `s${i}`, index: i, step: 0, q: '' }),
          () =>
            crowd2.every(
              (s) => /** @type {{ index: number } | undefined} */ (s.docs[DOCS.stage].getMap('stage').get('position'))?.index === i,
            ),
        ),
      );
      await sleep(50);
    }
    row(`slide change A → ${STUDENTS} students on B (Redis), p95`, quantile(across, 0.95), 'ms', 150);
    info('slide change through Redis, p50', quantile(across, 0.5), 'ms');
    for (const s of crowd2) s.destroy();
    p2.destroy();
    await Promise.all([a.stop(), b.stop()]);
    await redis.stop();
  }
} finally {
  rmSync(tmp, { recursive: true, force: true });
}

const w = Math.max(...rows.map((r) => r.name.length));
const v = Math.max(...rows.map((r) => r.value.length));
console.log(`\nclass relay bench (${STUDENTS} students, node ${process.version})\n`);
console.log(`${'measure'.padEnd(w)}  ${'value'.padStart(v)}  goal`);
for (const r of rows) console.log(`${r.name.padEnd(w)}  ${r.value.padStart(v)}  ${r.goal}${r.goal && !r.ok ? '  ✗ over' : ''}`);
process.exit(0);
