// The class relay as a process (`node server/relay.mjs`): a restart on the same DATA loses no room,
// and abuse (malformed frames, floods, a 10 MB message) is refused while the relay stays up, keeps
// serving other clients and keeps its memory bounded.
import { afterAll, describe, expect, it } from 'vitest';
import * as Y from 'yjs';
import { ANSWERS_MAP, DOCS, answerKey, docName, encodeStudentMessage, newId } from '../../src/shared/class-protocol.js';
import { STAGE } from '../../src/shared/stage.ts';
import {
  authReply,
  connect,
  encodeAuth,
  encodeAwareness,
  encodeStateless,
  encodeSync,
  newRoom,
  rawSocket,
  sleep,
  spawnRelay,
  tempData,
  until,
  type ChildRelay,
  type Client,
} from './helpers.ts';

const clients: Client[] = [];
const relays: ChildRelay[] = [];
const temps: ReturnType<typeof tempData>[] = [];
const track = (c: Client) => (clients.push(c), c);

afterAll(async () => {
  for (const c of clients) c.destroy();
  await Promise.all(relays.map((r) => r.stop('SIGKILL')));
  for (const t of temps) t.remove();
});

const position = (index: number) => ({ v: 'test', id: `s${index}`, index, step: 0, q: '' });
const stageIndex = (c: Client) => (c.doc.getMap('stage').get(STAGE.position) as { index: number } | undefined)?.index;

async function start(env: Record<string, string>) {
  const r = await spawnRelay(env);
  relays.push(r);
  return r;
}

describe('restart', () => {
  it('a relay restarted on the same DATA has the room back: owner, stage, ink and answers (after SIGTERM, and after SIGKILL once stored)', async () => {
    const t = tempData();
    temps.push(t);
    const env = { DATA: t.data, RELAY_DEBOUNCE: '100' };
    const r = newRoom();
    const studentId = newId();
    const poll = newId();

    let relay = await start(env);
    const p = track(connect(relay.url, r.room, DOCS.stage, r.presenter));
    const pi = track(connect(relay.url, r.room, DOCS.ink, r.presenter));
    await Promise.all([p.synced, pi.synced]);
    p.doc.getMap('stage').set(STAGE.position, position(12));
    pi.doc.getArray('strokes').push(['a stroke']);
    const s = track(connect(relay.url, r.room, DOCS.stage, r.student(studentId)));
    await s.synced;
    s.provider.sendStateless(encodeStudentMessage({ t: 'answer', poll, seed: 3, fields: [['42']] }));
    const pa = track(connect(relay.url, r.room, DOCS.answers, r.presenter));
    await pa.synced;
    await until(() => pa.doc.getMap(ANSWERS_MAP).has(answerKey(poll, studentId)), 3000, 'the answer');
    await until(() => !p.provider.hasUnsyncedChanges && !pi.provider.hasUnsyncedChanges, 3000, 'the presenter synced');
    for (const c of [p, pi, s, pa]) c.destroy();

    await relay.stop('SIGTERM');
    relay = await start(env);
    const check = async (url: string, strokes: number, index: number) => {
      const wrong = track(connect(url, r.room, DOCS.stage, newRoom().presenter));
      expect(await wrong.denied).toBe('wrong secret');
      const p2 = track(connect(url, r.room, DOCS.stage, r.presenter));
      const i2 = track(connect(url, r.room, DOCS.ink, r.student()));
      const a2 = track(connect(url, r.room, DOCS.answers, r.presenter));
      await Promise.all([p2.synced, i2.synced, a2.synced]);
      expect(stageIndex(p2)).toBe(index);
      expect(i2.doc.getArray('strokes').length).toBe(strokes);
      expect(a2.doc.getMap(ANSWERS_MAP).get(answerKey(poll, studentId))).toMatchObject({ poll, seed: 3, fields: [['42']] });
      return { p2, i2, a2 };
    };
    const { p2 } = await check(relay.url, 1, 12);

    // A crash: what was stored (debounce 100 ms here) survives SIGKILL.
    p2.doc.getMap('stage').set(STAGE.position, position(13));
    await until(() => !p2.provider.hasUnsyncedChanges, 3000, 'the presenter synced');
    await sleep(800);
    await relay.stop('SIGKILL');
    relay = await start(env);
    await check(relay.url, 1, 13);
    await relay.stop('SIGTERM');
  });
});

describe('abuse', () => {
  it('malformed frames, floods and a 10 MB message are refused; the relay stays up, serves others and its RSS stays bounded', async () => {
    const t = tempData();
    temps.push(t);
    const relay = await start({ DATA: t.data });
    const r = newRoom();
    const p = track(connect(relay.url, r.room, DOCS.stage, r.presenter));
    await p.synced;
    const good = track(connect(relay.url, r.room, DOCS.stage, r.student()));
    await good.synced;
    let slide = 1;
    const stillServes = async () => {
      slide += 1;
      p.doc.getMap('stage').set(STAGE.position, position(slide));
      await until(() => stageIndex(good) === slide, 3000, `slide ${slide} to reach the good student`);
      expect(relay.alive()).toBe(true);
    };
    await stillServes();
    const rss0 = relay.rssMB();
    const stage = docName(r.room, DOCS.stage);

    // Malformed binary: not even a document name; then a real name with garbage after it.
    for (const junk of [new Uint8Array([0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff]), new Uint8Array([250, 1, 2])]) {
      const raw = await rawSocket(relay.url);
      raw.send(junk);
      await until(() => raw.isClosed(), 3000, 'the malformed socket to be closed');
    }
    {
      const raw = await rawSocket(relay.url);
      raw.send(encodeAuth(stage, r.student()));
      await until(() => authReply(raw.received, stage));
      const garbage = [0, 9, 1, 2, 3, 1, 200, 200, 200, 200, 200];
      raw.send(new Uint8Array([...new TextEncoder().encode(String.fromCharCode(stage.length) + stage), ...garbage]));
      raw.send(encodeStateless(stage, '\u0000'.repeat(10)));
      await sleep(200);
      raw.close();
    }
    await stillServes();

    // A flood from one socket, for a student (answers), a presenter (awareness) and a socket that never
    // authenticates: 40 messages every 10 ms, 4,000 a second, and over 1,000 when a busy machine
    // stretches each pause to 30 ms (the presenter's budget, 400 a second after a burst of 1,500,
    // outlasted 10 every 10 ms under load).
    const flood = async (auth: string | null, message: (i: number) => Uint8Array) => {
      const raw = await rawSocket(relay.url);
      if (auth) {
        raw.send(encodeAuth(stage, auth));
        await until(() => authReply(raw.received, stage) === 'ok', 3000, 'auth');
      }
      const started = Date.now();
      let i = 0;
      while (!raw.isClosed() && Date.now() - started < 4000) {
        for (let k = 0; k < 40; k++) raw.send(message(i++));
        await sleep(10);
      }
      const closed = raw.isClosed();
      raw.close();
      return { closed, sent: i, ms: Date.now() - started };
    };
    const poll = newId();
    const student = await flood(r.student(), (i) =>
      encodeStateless(stage, encodeStudentMessage({ t: 'answer', poll, seed: i, fields: [['x']] })),
    );
    expect(student.closed).toBe(true);
    const presenter = await flood(r.presenter, (i) => encodeAwareness(stage, 777, { laser: { x: i, y: i } }));
    expect(presenter.closed).toBe(true);
    const anonymous = await flood(null, () => encodeSync(stage, 0, new Uint8Array([0])));
    expect(anonymous.closed).toBe(true);
    await stillServes();

    // A presenter's big but allowed message (3 MB of ink at once, a heavily inked lecture's first sync) goes through.
    const pi = track(connect(relay.url, r.room, DOCS.ink, r.presenter));
    pi.doc.getArray('strokes').push(['y'.repeat(3 * 1024 * 1024)]);
    const watcher = track(connect(relay.url, r.room, DOCS.ink, r.student()));
    await until(() => watcher.doc.getArray('strokes').length === 1, 10_000, 'the 3 MB stroke to reach a student');

    // 10 MB in one frame: ws refuses it (1009) before buffering it all; so it does a 9 MB one (over MAX_PRESENTER_MESSAGE).
    for (const mb of [10, 9]) {
      const raw = await rawSocket(relay.url);
      raw.send(encodeAuth(stage, r.presenter));
      await until(() => authReply(raw.received, stage) === 'ok');
      const big = new Y.Doc();
      big.getArray('strokes').push(['x'.repeat(mb * 1024 * 1024)]);
      raw.send(encodeSync(stage, 2, Y.encodeStateAsUpdate(big)));
      await until(() => raw.isClosed(), 5000, `the ${mb} MB socket to be closed`);
    }
    await stillServes();
    expect(p.doc.getArray('strokes').length).toBe(0);
    expect(watcher.doc.getArray('strokes').length).toBe(1);

    const rss1 = relay.rssMB();
    console.log(
      `relay RSS before the abuse ${rss0.toFixed(0)} MB, after ${rss1.toFixed(0)} MB; floods closed after ${student.sent}, ${presenter.sent}, ${anonymous.sent} messages`,
    );
    // Generous: the relay starts at ~60–80 MB; the floods and frames above must not leave it holding them.
    expect(rss1).toBeLessThan(Math.max(250, rss0 + 150));
    expect(relay.output()).not.toMatch(/FATAL|heap out of memory|Unhandled/i);
  });
});
