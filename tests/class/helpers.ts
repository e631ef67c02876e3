// Shared by the relay tests and the class bench: real relays (in this process or as child
// processes), real HocuspocusProviders over `ws`, a raw socket for what no provider would send,
// and a redis-server of the test's own.
import { spawn, spawnSync, type ChildProcess } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { HocuspocusProvider, HocuspocusProviderWebsocket } from '@hocuspocus/provider';
import * as encoding from 'lib0/encoding';
import * as decoding from 'lib0/decoding';
import WebSocket from 'ws';
import * as Y from 'yjs';
import { docName, newId, presenterToken, studentToken } from '../../src/shared/class-protocol.js';

export const ROOT = new URL('../../', import.meta.url).pathname;

/** A free loopback port (closed again at once; a small race the tests accept). */
export function freePort(): Promise<number> {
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

/** A temporary folder with a DATA file path in it. */
export function tempData(): { dir: string; data: string; remove: () => void } {
  const dir = mkdtempSync(join(tmpdir(), 'class-relay-'));
  return { dir, data: join(dir, 'rooms.sqlite'), remove: () => rmSync(dir, { recursive: true, force: true }) };
}

export const sleep = (ms: number) => new Promise((r) => setTimeout(r, ms));

/** Polls `f` until it is truthy (or throws after `ms`). */
export async function until<T>(f: () => T | Promise<T>, ms = 5000, what = 'condition'): Promise<T> {
  const end = Date.now() + ms;
  for (;;) {
    const v = await f();
    if (v) return v;
    if (Date.now() > end) throw new Error(`timed out waiting for ${what}`);
    await sleep(10);
  }
}

export interface ChildRelay {
  url: string;
  port: number;
  proc: ChildProcess;
  /** Resident set size of the relay process, MB (from /proc). */
  rssMB(): number;
  alive(): boolean;
  output(): string;
  stop(signal?: NodeJS.Signals): Promise<void>;
}

/** Starts `node server/relay.mjs` with the given environment; resolves once it prints its address. */
export async function spawnRelay(env: Record<string, string>): Promise<ChildRelay> {
  const port = env.PORT ? Number(env.PORT) : await freePort();
  const proc = spawn(process.execPath, ['server/relay.mjs'], {
    cwd: ROOT,
    env: { ...process.env, HOST: '127.0.0.1', RELAY_THROTTLE: '0', ...env, PORT: String(port) },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let out = '';
  proc.stdout!.on('data', (d) => (out += d));
  proc.stderr!.on('data', (d) => (out += d));
  let exited = false;
  const exit = new Promise<void>((r) => proc.once('exit', () => ((exited = true), r())));
  await until(() => exited || /ws:\/\/\S+/.test(out), 15_000, 'the relay to listen');
  if (exited) throw new Error(`relay exited: ${out}`);
  const url = /ws:\/\/\S+/.exec(out)![0];
  return {
    url,
    port,
    proc,
    rssMB() {
      const status = readFileSync(`/proc/${proc.pid}/status`, 'utf8');
      return Number(/VmRSS:\s+(\d+)/.exec(status)![1]) / 1024;
    },
    alive: () => !exited,
    output: () => out,
    async stop(signal: NodeJS.Signals = 'SIGTERM') {
      if (exited) return;
      proc.kill(signal);
      await exit;
    },
  };
}

export interface Client {
  provider: HocuspocusProvider;
  doc: Y.Doc;
  synced: Promise<void>;
  /** Resolves with the refusal's reason if authentication fails. */
  denied: Promise<string>;
  stateless: string[];
  destroy(): void;
}

/** A HocuspocusProvider on one document of a room, over `ws`. Students carry no awareness. */
export function connect(
  url: string,
  room: string,
  doc: string,
  token: string,
  opts: { awareness?: boolean; document?: Y.Doc; name?: string } = {},
): Client {
  const document = opts.document ?? new Y.Doc();
  let synced!: () => void;
  let denied!: (r: string) => void;
  const c: Client = {
    doc: document,
    synced: new Promise((r) => (synced = r)),
    denied: new Promise((r) => (denied = r)),
    stateless: [],
    provider: null as unknown as HocuspocusProvider,
    destroy: () => {
      c.provider.destroy();
      socket.destroy();
    },
  };
  // Node 20 has no global WebSocket: the provider's socket gets ws's.
  const socket = new HocuspocusProviderWebsocket({ url, WebSocketPolyfill: WebSocket });
  c.provider = new HocuspocusProvider({
    websocketProvider: socket,
    name: opts.name ?? docName(room, doc),
    token,
    document,
    ...(opts.awareness ? {} : { awareness: null }),
    onSynced: () => synced(),
    onAuthenticationFailed: ({ reason }) => denied(reason),
    onStateless: ({ payload }) => void c.stateless.push(payload),
  });
  c.provider.attach();
  return c;
}

/** A room of its own: ids and tokens. */
export function newRoom() {
  const room = newId();
  const secret = newId();
  return { room, secret, presenter: presenterToken(secret), student: (id = newId()) => studentToken(id) };
}

// Hocuspocus's wire format, for a raw client: varString document name, varUint type, then the body.
export const MSG = { Sync: 0, Awareness: 1, Auth: 2, Stateless: 5, BroadcastStateless: 6 };

export function encodeAuth(name: string, token: string): Uint8Array {
  const e = encoding.createEncoder();
  encoding.writeVarString(e, name);
  encoding.writeVarUint(e, MSG.Auth);
  encoding.writeVarUint(e, 0); // AuthMessageType.Token
  encoding.writeVarString(e, token);
  return encoding.toUint8Array(e);
}

/** A sync message: subtype 0 step 1 (state vector), 1 step 2, 2 update. */
export function encodeSync(name: string, sub: 0 | 1 | 2, payload: Uint8Array, type = MSG.Sync): Uint8Array {
  const e = encoding.createEncoder();
  encoding.writeVarString(e, name);
  encoding.writeVarUint(e, type);
  encoding.writeVarUint(e, sub);
  encoding.writeVarUint8Array(e, payload);
  return encoding.toUint8Array(e);
}

export function encodeAwareness(name: string, clientID: number, state: object): Uint8Array {
  const body = encoding.createEncoder();
  encoding.writeVarUint(body, 1);
  encoding.writeVarUint(body, clientID);
  encoding.writeVarUint(body, 1);
  encoding.writeVarString(body, JSON.stringify(state));
  const e = encoding.createEncoder();
  encoding.writeVarString(e, name);
  encoding.writeVarUint(e, MSG.Awareness);
  encoding.writeVarUint8Array(e, encoding.toUint8Array(body));
  return encoding.toUint8Array(e);
}

export function encodeStateless(name: string, payload: string, type = MSG.Stateless): Uint8Array {
  const e = encoding.createEncoder();
  encoding.writeVarString(e, name);
  encoding.writeVarUint(e, type);
  encoding.writeVarString(e, payload);
  return encoding.toUint8Array(e);
}

/** A raw socket: sends what it is told, keeps what it receives (document name and type of each). */
export async function rawSocket(url: string) {
  const ws = new WebSocket(url);
  ws.binaryType = 'nodebuffer';
  const received: { name: string; type: number; data: Uint8Array }[] = [];
  let closed = false;
  ws.on('message', (data: Buffer) => {
    try {
      const d = decoding.createDecoder(new Uint8Array(data));
      received.push({ name: decoding.readVarString(d), type: decoding.readVarUint(d), data: new Uint8Array(data) });
    } catch {
      /* not ours to parse */
    }
  });
  ws.on('close', () => (closed = true));
  ws.on('error', () => (closed = true));
  await new Promise<void>((ok, fail) => {
    ws.once('open', () => ok());
    ws.once('error', fail);
  });
  return {
    ws,
    received,
    isClosed: () => closed,
    send: (m: Uint8Array | string) => {
      if (ws.readyState === ws.OPEN) ws.send(m);
    },
    close: () => ws.terminate(),
  };
}

/** Authenticated type 2 / subtype 2 (Authenticated) for `name` among what a raw socket received. */
export function authReply(received: { name: string; type: number; data: Uint8Array }[], name: string): 'ok' | 'denied' | null {
  for (const m of received) {
    if (m.name !== name || m.type !== MSG.Auth) continue;
    const d = decoding.createDecoder(m.data);
    decoding.readVarString(d);
    decoding.readVarUint(d);
    const sub = decoding.readVarUint(d);
    return sub === 2 ? 'ok' : 'denied';
  }
  return null;
}

/** A redis-server on a free port (no persistence), or null with the reason it could not start. */
export async function startRedis(): Promise<{ url: string; stop: () => Promise<void> } | { reason: string }> {
  const which = spawnSync('sh', ['-c', 'command -v redis-server'], { encoding: 'utf8' });
  const bin = which.stdout.trim() || (spawnSync('test', ['-x', '/usr/bin/redis-server']).status === 0 ? '/usr/bin/redis-server' : '');
  if (!bin) return { reason: 'redis-server is not installed' };
  const port = await freePort();
  const proc = spawn(bin, ['--port', String(port), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'], {
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let out = '';
  proc.stdout!.on('data', (d) => (out += d));
  let exited = false;
  const exit = new Promise<void>((r) => proc.once('exit', () => ((exited = true), r())));
  try {
    await until(() => exited || /Ready to accept connections/i.test(out), 10_000, 'redis-server');
  } catch {
    proc.kill('SIGKILL');
    return { reason: `redis-server did not start: ${out.slice(-300)}` };
  }
  if (exited) return { reason: `redis-server exited: ${out.slice(-300)}` };
  return {
    url: `redis://127.0.0.1:${port}`,
    stop: async () => {
      if (exited) return;
      proc.kill('SIGTERM');
      await exit;
    },
  };
}
