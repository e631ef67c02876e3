// The class relay in this process: rooms, who may read and write what, answers and the count.
// (Restarts, abuse with RSS and Redis run real relay processes: relay-process.test.ts.)
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import * as Y from 'yjs';
import { createRelay } from '../../server/relay.mjs';
import { ANSWERS_MAP, DOCS, answerKey, docName, encodeStudentMessage, newId, parseCount } from '../../src/shared/class-protocol.js';
import { STAGE } from '../../src/shared/stage.ts';
import {
  MSG,
  authReply,
  connect,
  encodeAuth,
  encodeAwareness,
  encodeStateless,
  encodeSync,
  newRoom,
  rawSocket,
  sleep,
  tempData,
  until,
  type Client,
} from './helpers.ts';

type Relay = Awaited<ReturnType<typeof createRelay>>;

let relay: Relay;
const tmp = tempData();
const clients: Client[] = [];
const track = (c: Client) => (clients.push(c), c);

beforeAll(async () => {
  relay = await createRelay({ port: 0, data: tmp.data, quiet: true, throttle: { attempts: 0 }, countDelay: 50, maxAnswers: 3 });
});

afterAll(async () => {
  for (const c of clients) c.destroy();
  await relay.close();
  tmp.remove();
});

const position = (index: number) => ({ v: 'test', id: `s${index}`, index, step: 0, q: '' });
const stageIndex = (c: Client) => (c.doc.getMap('stage').get(STAGE.position) as { index: number } | undefined)?.index;

/** A room whose presenter has written slide `index` to the stage; the presenter's stage client. */
async function roomWithStage(index = 3) {
  const r = newRoom();
  const p = track(connect(relay.url, r.room, DOCS.stage, r.presenter));
  await p.synced;
  p.doc.getMap('stage').set(STAGE.position, position(index));
  return { ...r, p };
}

describe('rooms and reading', () => {
  it('a presenter creates a room and writes the stage; a student reads it; a late student gets all of it at once', async () => {
    const { room, p, student } = await roomWithStage(3);
    const s = track(connect(relay.url, room, DOCS.stage, student()));
    await s.synced;
    await until(() => stageIndex(s) === 3, 3000, 'the student to see slide 3');
    p.doc.getMap('stage').set(STAGE.position, position(4));
    await until(() => stageIndex(s) === 4, 3000, 'the student to follow to slide 4');

    // ink: many strokes, then a late student: synced means it has every one.
    const ink = track(connect(relay.url, room, DOCS.ink, newRoom().presenter));
    expect(await ink.denied).toBe('wrong secret');
    const pi = track(connect(relay.url, room, DOCS.ink, p.provider.configuration.token as string));
    await pi.synced;
    const strokes = pi.doc.getArray<string>('strokes');
    for (let i = 0; i < 200; i++) strokes.push([`stroke ${i} `.repeat(20)]);
    await until(() => !pi.provider.hasUnsyncedChanges, 3000, 'the presenter to be synced');
    const late = track(connect(relay.url, room, DOCS.ink, student()));
    await late.synced;
    expect(late.doc.getArray('strokes').length).toBe(200);
  });

  it('refuses a wrong secret, an unknown room, a bad document name, the owner document and a student on answers', async () => {
    const { room, student } = await roomWithStage();
    const wrong = track(connect(relay.url, room, DOCS.stage, newRoom().presenter));
    const unknown = track(connect(relay.url, newId(), DOCS.stage, student()));
    const badName = track(connect(relay.url, room, DOCS.stage, student(), { name: `${room}/slides` }));
    const badRoom = track(connect(relay.url, room, DOCS.stage, student(), { name: 'short/stage' }));
    const owner = track(connect(relay.url, room, 'owner', student()));
    const ownerP = track(connect(relay.url, room, 'owner', newRoom().presenter));
    const answers = track(connect(relay.url, room, DOCS.answers, student()));
    const badToken = track(connect(relay.url, room, DOCS.stage, '{"role":"student","id":"x"}'));
    expect(await wrong.denied).toBe('wrong secret');
    expect(await unknown.denied).toBe('unknown room');
    expect(await badName.denied).toBe('bad document name');
    expect(await badRoom.denied).toBe('bad document name');
    expect(await owner.denied).toBe('forbidden document');
    expect(await ownerP.denied).toBe('forbidden document');
    expect(await answers.denied).toBe('forbidden document');
    expect(await badToken.denied).toBe('bad token');
    // A student on an unknown room did not create it: a presenter can still claim it.
    const later = newRoom();
    const s = track(connect(relay.url, later.room, DOCS.stage, later.student()));
    expect(await s.denied).toBe('unknown room');
    const p = track(connect(relay.url, later.room, DOCS.stage, later.presenter));
    await p.synced;
  });

  it('two of the presenter’s documents connecting at once create one room, and a second secret is refused after', async () => {
    const r = newRoom();
    const a = track(connect(relay.url, r.room, DOCS.stage, r.presenter));
    const b = track(connect(relay.url, r.room, DOCS.ink, r.presenter));
    const c = track(connect(relay.url, r.room, DOCS.answers, r.presenter));
    await Promise.all([a.synced, b.synced, c.synced]);
    const other = track(connect(relay.url, r.room, DOCS.ink, newRoom().presenter));
    expect(await other.denied).toBe('wrong secret');
  });

  it('refuses new rooms beyond maxRooms', async () => {
    const t = tempData();
    const small = await createRelay({ port: 0, data: t.data, quiet: true, throttle: { attempts: 0 }, maxRooms: 2 });
    try {
      // One after another: connected at once, which of the three arrives last (and is refused) is the network's choice.
      const made = [];
      for (const r of [newRoom(), newRoom()]) {
        made.push(connect(small.url, r.room, DOCS.stage, r.presenter));
        await made.at(-1)!.synced;
      }
      const third = newRoom();
      made.push(connect(small.url, third.room, DOCS.stage, third.presenter));
      expect(await made[2].denied).toBe('room limit reached');
      for (const c of made) c.destroy();
    } finally {
      await small.close();
      t.remove();
    }
  });
});

describe('students write nothing', () => {
  it('a student’s own edits (provider updates) never reach the room', async () => {
    const { room, p, student } = await roomWithStage(5);
    const s = track(connect(relay.url, room, DOCS.stage, student()));
    const s2 = track(connect(relay.url, room, DOCS.stage, student()));
    await Promise.all([s.synced, s2.synced]);
    await until(() => stageIndex(s) === 5 && stageIndex(s2) === 5);
    s.doc.getMap('stage').set(STAGE.position, position(66));
    s.doc.getMap('stage').set('forged', 'x');
    await sleep(300);
    expect(stageIndex(p)).toBe(5);
    expect(p.doc.getMap('stage').has('forged')).toBe(false);
    expect(stageIndex(s2)).toBe(5);
    const fresh = track(connect(relay.url, room, DOCS.stage, student()));
    await fresh.synced;
    expect(stageIndex(fresh)).toBe(5);
    expect(fresh.doc.getMap('stage').has('forged')).toBe(false);
  });

  it('forged sync messages on stage and ink (update, step 2, sync reply) from a raw student socket are dropped', async () => {
    const { room, p, student } = await roomWithStage(7);
    const pi = track(connect(relay.url, room, DOCS.ink, p.provider.configuration.token as string));
    await pi.synced;
    pi.doc.getArray('strokes').push(['presenter stroke']);
    const watcher = track(connect(relay.url, room, DOCS.ink, student()));
    await watcher.synced;
    await until(() => watcher.doc.getArray('strokes').length === 1);

    const raw = await rawSocket(relay.url);
    const token = student();
    for (const doc of [DOCS.stage, DOCS.ink]) {
      const name = docName(room, doc);
      raw.send(encodeAuth(name, token));
      await until(() => authReply(raw.received, name), 3000, 'auth');
      expect(authReply(raw.received, name)).toBe('ok');
      const forged = new Y.Doc();
      forged.getMap('stage').set(STAGE.position, position(99));
      forged.getArray('strokes').push(['forged stroke']);
      const update = Y.encodeStateAsUpdate(forged);
      raw.send(encodeSync(name, 2, update));
      raw.send(encodeSync(name, 1, update));
      raw.send(encodeSync(name, 1, update, 4 /* SyncReply */));
    }
    // Sent before authentication completes: Hocuspocus queues it and replays it on the read-only connection.
    const eager = await rawSocket(relay.url);
    const eagerDoc = new Y.Doc();
    eagerDoc.getMap('stage').set(STAGE.position, position(98));
    eager.send(encodeAuth(docName(room, DOCS.stage), student()));
    eager.send(encodeSync(docName(room, DOCS.stage), 2, Y.encodeStateAsUpdate(eagerDoc)));
    await sleep(300);
    expect(stageIndex(p)).toBe(7);
    eager.close();
    expect(pi.doc.getArray('strokes').toArray()).toEqual(['presenter stroke']);
    expect(watcher.doc.getArray('strokes').toArray()).toEqual(['presenter stroke']);
    // The relay answered each forged write with "not synced" (SyncStatus false), not an error that closed the socket.
    expect(raw.isClosed()).toBe(false);
    const fresh = track(connect(relay.url, room, DOCS.ink, student()));
    const freshStage = track(connect(relay.url, room, DOCS.stage, student()));
    await Promise.all([fresh.synced, freshStage.synced]);
    expect(fresh.doc.getArray('strokes').toArray()).toEqual(['presenter stroke']);
    expect(stageIndex(freshStage)).toBe(7);
    raw.close();
  });

  it('refuses a student’s awareness and broadcast: the presenter sees neither, and the student’s connection is closed', async () => {
    const { room, p, student } = await roomWithStage();
    const pa = track(connect(relay.url, room, DOCS.ink, p.provider.configuration.token as string, { awareness: true }));
    await pa.synced;
    const other = track(connect(relay.url, room, DOCS.stage, student()));
    await other.synced;
    // A student provider with awareness (the deck's has none): its state must not reach the presenter.
    const s = track(connect(relay.url, room, DOCS.ink, student(), { awareness: true }));
    s.provider.setAwarenessField('laser', { x: 1, y: 2 });
    const raw = await rawSocket(relay.url);
    const name = docName(room, DOCS.stage);
    raw.send(encodeAuth(name, student()));
    await until(() => authReply(raw.received, name));
    const before = relay.stats().refusedMessages;
    raw.send(encodeAwareness(name, 4242, { laser: { x: 5, y: 5 } }));
    raw.send(encodeStateless(name, '<img src=x onerror=alert(1)>', MSG.BroadcastStateless));
    await sleep(400);
    expect(relay.stats().refusedMessages).toBeGreaterThanOrEqual(before + 1);
    expect(raw.received.some((m) => m.name === name && m.type === 7 /* Close */)).toBe(true);
    const states = [...(pa.provider.awareness?.getStates().values() ?? [])];
    expect(states.some((x) => 'laser' in x)).toBe(false);
    expect(other.stateless).toEqual([]);
    expect(p.stateless.every((m) => parseCount(m))).toBe(true);
    raw.close();
  });
});

describe('amplification', () => {
  it('a socket asking again and again for the whole document (sync step 1) is cut off after a few', async () => {
    const { room, p } = await roomWithStage();
    const pi = track(connect(relay.url, room, DOCS.ink, p.provider.configuration.token as string));
    await pi.synced;
    pi.doc.getArray('strokes').push(['z'.repeat(50_000)]);
    await until(() => !pi.provider.hasUnsyncedChanges);
    const raw = await rawSocket(relay.url);
    const name = docName(room, DOCS.ink);
    raw.send(encodeAuth(name, newRoom().student()));
    await until(() => authReply(raw.received, name));
    // A different student token is a fine student of this room: rooms check only their owner.
    expect(authReply(raw.received, name)).toBe('ok');
    for (let i = 0; i < 30; i++) raw.send(encodeSync(name, 0, new Uint8Array([0])));
    await until(() => raw.received.some((m) => m.name === name && m.type === 7 /* Close */), 3000, 'the connection to be closed');
    const fullStates = raw.received.filter((m) => m.name === name && m.type === MSG.Sync && m.data.byteLength > 50_000).length;
    expect(fullStates).toBeLessThanOrEqual(6);
    raw.close();
  });
});

describe('answers', () => {
  it('a student’s answer lands in answers for the presenter; a second replaces the first; a malformed one is ignored; the room holds a bounded number', async () => {
    const { room, p, student } = await roomWithStage();
    const pa = track(connect(relay.url, room, DOCS.answers, p.provider.configuration.token as string));
    await pa.synced;
    const id = newId();
    const s = track(connect(relay.url, room, DOCS.stage, student(id)));
    await s.synced;
    const poll = newId();
    const map = pa.doc.getMap(ANSWERS_MAP);
    s.provider.sendStateless(encodeStudentMessage({ t: 'answer', poll, seed: 7, fields: [['1', '2']] }));
    await until(() => map.get(answerKey(poll, id)), 3000, 'the answer');
    expect(map.get(answerKey(poll, id))).toMatchObject({ poll, seed: 7, fields: [['1', '2']] });
    expect(typeof (map.get(answerKey(poll, id)) as { at: number }).at).toBe('number');
    s.provider.sendStateless(encodeStudentMessage({ t: 'answer', poll, seed: 7, fields: [['3']] }));
    await until(() => (map.get(answerKey(poll, id)) as { fields: string[][] }).fields[0][0] === '3', 3000, 'the second answer');
    expect(map.size).toBe(1);

    const ignored = relay.stats().ignored;
    s.provider.sendStateless('not json');
    s.provider.sendStateless(JSON.stringify({ t: 'answer', poll: 'short', seed: 1, fields: [['x']] }));
    s.provider.sendStateless(JSON.stringify({ t: 'answer', poll, seed: -1, fields: [['x']] }));
    s.provider.sendStateless(JSON.stringify({ t: 'answer', poll, seed: 1, fields: [['x'.repeat(65)]] }));
    s.provider.sendStateless(JSON.stringify({ t: 'count', students: 99, following: 99 }));
    await until(() => relay.stats().ignored >= ignored + 5, 3000, 'the malformed messages to be ignored');
    expect(map.size).toBe(1);
    // A presenter's stateless message is not an answer either.
    p.provider.sendStateless(encodeStudentMessage({ t: 'answer', poll, seed: 1, fields: [['p']] }));
    await until(() => relay.stats().ignored >= ignored + 6);

    // maxAnswers is 3 in this relay: two more students fit, the fourth entry is refused.
    for (const n of [1, 2, 3]) {
      const other = track(connect(relay.url, room, DOCS.stage, student(`student-number-${n}-xxxxxxxxx`)));
      await other.synced;
      other.provider.sendStateless(encodeStudentMessage({ t: 'answer', poll, seed: n, fields: [[String(n)]] }));
    }
    await until(() => map.size === 3 && relay.stats().ignored >= ignored + 7, 3000, 'the cap');
    await sleep(100);
    expect(map.size).toBe(3);
    // Students never see answers: their stage carries none, and nothing was sent to them.
    expect(s.doc.share.has(ANSWERS_MAP)).toBe(false);
    expect(s.stateless).toEqual([]);
  });
});

describe('count', () => {
  it('reaches the presenter and follows connects, disconnects and follow changes', async () => {
    const { room, p, student } = await roomWithStage();
    const last = () => {
      const counts = p.stateless.map(parseCount).filter((c) => c);
      return counts[counts.length - 1];
    };
    await until(() => last(), 3000, 'a first count');
    expect(last()).toEqual({ t: 'count', students: 0, following: 0 });
    const a = track(connect(relay.url, room, DOCS.stage, student()));
    const bId = newId();
    const b = track(connect(relay.url, room, DOCS.stage, student(bId)));
    // The same student on two devices counts once.
    const b2 = track(connect(relay.url, room, DOCS.stage, student(bId)));
    // Ink connections are not the stage: they do not count.
    const inkOnly = track(connect(relay.url, room, DOCS.ink, student()));
    await Promise.all([a.synced, b.synced, b2.synced, inkOnly.synced]);
    await until(() => last()?.students === 2, 3000, 'two students');
    expect(last()).toEqual({ t: 'count', students: 2, following: 2 });
    a.provider.sendStateless(encodeStudentMessage({ t: 'follow', on: false }));
    await until(() => last()?.following === 1, 3000, 'one following');
    a.provider.sendStateless(encodeStudentMessage({ t: 'follow', on: true }));
    await until(() => last()?.following === 2, 3000, 'two following');
    b.destroy();
    await sleep(200);
    expect(last()).toEqual({ t: 'count', students: 2, following: 2 });
    b2.destroy();
    await until(() => last()?.students === 1, 3000, 'one student');
    a.destroy();
    await until(() => last()?.students === 0, 3000, 'no student');
    // Students hear no count.
    expect(inkOnly.stateless).toEqual([]);
  });
});
