// Two relays through one Redis (each with a DATA file of its own): a presenter on A, a student on B.
// The test starts and stops its own redis-server; without one it fails on CI and is skipped elsewhere.
import { existsSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createRelay } from '../../server/relay.mjs';
import { ANSWERS_MAP, DOCS, answerKey, encodeStudentMessage, newId } from '../../src/shared/class-protocol.js';
import { STAGE } from '../../src/shared/stage.ts';
import { connect, newRoom, startRedis, tempData, until, type Client } from './helpers.ts';

const haveRedis =
  spawnSync('sh', ['-c', 'command -v redis-server'], { encoding: 'utf8' }).stdout.trim() !== '' || existsSync('/usr/bin/redis-server');
const onCI = process.env.CI === 'true';
if (!haveRedis && !onCI) console.log('relay-redis: skipped, redis-server is not installed (apt-get install redis-server)');

type Relay = Awaited<ReturnType<typeof createRelay>>;
const clients: Client[] = [];
const track = (c: Client) => (clients.push(c), c);
const position = (index: number) => ({ v: 'test', id: `s${index}`, index, step: 0, q: '' });
const stageIndex = (c: Client) => (c.doc.getMap('stage').get(STAGE.position) as { index: number } | undefined)?.index;

describe.runIf(haveRedis || onCI)('two relays through Redis', () => {
  let redis: Awaited<ReturnType<typeof startRedis>>;
  let a: Relay;
  let b: Relay;
  const ta = tempData();
  const tb = tempData();

  beforeAll(async () => {
    redis = await startRedis();
    if ('reason' in redis) throw new Error(`redis-server is required here (CI=true): ${redis.reason}`);
    const common = { port: 0, quiet: true, throttle: { attempts: 0 }, redisUrl: redis.url, countDelay: 50 };
    a = await createRelay({ ...common, data: ta.data });
    b = await createRelay({ ...common, data: tb.data });
  });

  afterAll(async () => {
    for (const c of clients) c.destroy();
    await Promise.all([a?.close(), b?.close()]);
    if (redis && !('reason' in redis)) await redis.stop();
    ta.remove();
    tb.remove();
  });

  it('a student on B follows the presenter on A; their answer reaches A; a wrong secret on B is refused', async () => {
    const r = newRoom();
    const p = track(connect(a.url, r.room, DOCS.stage, r.presenter));
    const pa = track(connect(a.url, r.room, DOCS.answers, r.presenter));
    await Promise.all([p.synced, pa.synced]);
    p.doc.getMap('stage').set(STAGE.position, position(1));

    // B has never seen the room (its own DATA): Redis tells it the owner.
    const id = newId();
    const s = track(connect(b.url, r.room, DOCS.stage, r.student(id)));
    await s.synced;
    await until(() => stageIndex(s) === 1, 3000, 'the student on B to see slide 1');
    p.doc.getMap('stage').set(STAGE.position, position(2));
    await until(() => stageIndex(s) === 2, 3000, 'the student on B to follow to slide 2');

    const wrong = track(connect(b.url, r.room, DOCS.stage, newRoom().presenter));
    expect(await wrong.denied).toBe('wrong secret');

    const poll = newId();
    s.provider.sendStateless(encodeStudentMessage({ t: 'answer', poll, seed: 1, fields: [['b']] }));
    await until(() => pa.doc.getMap(ANSWERS_MAP).get(answerKey(poll, id)), 5000, 'the answer from B on A');

    // A room claimed on B cannot be claimed again on A with another secret.
    const r2 = newRoom();
    const p2 = track(connect(b.url, r2.room, DOCS.stage, r2.presenter));
    await p2.synced;
    const thief = track(connect(a.url, r2.room, DOCS.stage, newRoom().presenter));
    expect(await thief.denied).toBe('wrong secret');
  });
});
