// The window provider: any interleaving of edits and message deliveries among N windows ends with
// the same documents in every window, and messages from a hostile page are refused whole.
import { afterEach, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as Y from 'yjs';
import { MAX_UPDATE_BYTES, WindowProvider, type YMessage } from '../../src/shared/provider';

/** One window: its documents, its provider, and the messages posted to it, not yet delivered. */
interface Win {
  stage: Y.Doc;
  ink: Y.Doc;
  provider: WindowProvider;
  inbox: YMessage[];
}

const open: Win[] = [];
afterEach(() => open.splice(0).forEach((w) => w.provider.destroy()));

/** `n` windows on one in-memory channel: a post lands in every other window's inbox, delivered when the test says. */
function windows(n: number): Win[] {
  const all: Win[] = [];
  for (let i = 0; i < n; i++) {
    const stage = new Y.Doc();
    const ink = new Y.Doc();
    const w = { stage, ink, inbox: [] } as unknown as Win;
    w.provider = new WindowProvider({ post: (m) => all.forEach((o) => o !== w && o.inbox.push(m)) }, { stage, ink }, stage);
    all.push(w);
  }
  open.push(...all);
  return all;
}

/** Delivers every waiting message until the channel is quiet. */
function drain(all: Win[]): void {
  for (let guard = 0; guard < 10_000 && all.some((w) => w.inbox.length); guard++)
    for (const w of all) if (w.inbox.length) w.provider.receive(w.inbox.shift());
}

const op = fc.oneof(
  fc.record({ kind: fc.constant('move' as const), win: fc.nat(3), slide: fc.constantFrom('a', 'b', 'c'), step: fc.nat(3) }),
  fc.record({ kind: fc.constant('stroke' as const), win: fc.nat(3), slide: fc.constantFrom('a', 'b'), n: fc.nat(1000) }),
  fc.record({ kind: fc.constant('erase' as const), win: fc.nat(3), slide: fc.constantFrom('a', 'b') }),
  fc.record({ kind: fc.constant('deliver' as const), win: fc.nat(3), pick: fc.nat(20) }),
);

describe('WindowProvider', () => {
  it('any interleaving of edits and deliveries among 2–4 windows converges to one document', () => {
    fc.assert(
      fc.property(fc.integer({ min: 2, max: 4 }), fc.array(op, { maxLength: 60 }), (n, ops) => {
        const all = windows(n);
        for (const o of ops) {
          const w = all[o.win % n];
          if (o.kind === 'move') w.stage.getMap('stage').set('position', { id: o.slide, step: o.step });
          else if (o.kind === 'stroke') w.ink.getArray(`slide:${o.slide}`).push([{ id: `${o.win}-${o.n}`, pts: [o.n, 1, 0.5] }]);
          else if (o.kind === 'erase') {
            const a = w.ink.getArray(`slide:${o.slide}`);
            if (a.length) a.delete(0, 1);
          } else if (w.inbox.length) {
            // Out of order on purpose: Yjs must not care which message comes first.
            const [m] = w.inbox.splice(o.pick % w.inbox.length, 1);
            w.provider.receive(m);
          }
        }
        drain(all);
        const json = (w: Win) =>
          JSON.stringify([w.stage.getMap('stage').toJSON(), w.ink.getArray('slide:a').toJSON(), w.ink.getArray('slide:b').toJSON()]);
        for (const w of all) expect(json(w)).toBe(json(all[0]));
        // Every stroke pushed and not erased is there: concurrent strokes are never lost.
        const pushed = ops.filter((o) => o.kind === 'stroke').length;
        const erased = ops.filter((o) => o.kind === 'erase').length;
        const kept = all[0].ink.getArray('slide:a').length + all[0].ink.getArray('slide:b').length;
        expect(kept).toBeGreaterThanOrEqual(pushed - erased);
        all.forEach((w) => w.provider.destroy());
        open.length = 0;
      }),
      { numRuns: 150 },
    );
  });

  it('60 strokes ended at the same moment in two windows all survive in both', () => {
    const [a, b] = windows(2);
    drain([a, b]);
    for (let i = 0; i < 30; i++) {
      a.ink.getArray('slide:x').push([{ id: `a-${i}` }]);
      b.ink.getArray('slide:x').push([{ id: `b-${i}` }]);
    }
    drain([a, b]);
    expect(a.ink.getArray('slide:x').length).toBe(60);
    expect(b.ink.getArray('slide:x').toJSON()).toEqual(a.ink.getArray('slide:x').toJSON());
  });

  it('refuses hostile messages whole: too large, not an update, a forged sender, an unknown document', () => {
    const [a] = windows(1);
    a.ink.getArray('slide:x').push([{ id: 'mine' }]);
    const before = Y.encodeStateAsUpdate(a.ink);
    const hostile: unknown[] = [
      { y: 'update', from: 'evil', doc: 'ink', data: new Uint8Array(MAX_UPDATE_BYTES + 1) },
      { y: 'update', from: 'evil', doc: 'ink', data: new Uint8Array([255, 255, 255, 255, 1, 2, 3]) },
      { y: 'update', from: 'evil', doc: 'ink', data: 'not bytes' },
      { y: 'update', from: 'x'.repeat(65), doc: 'ink', data: new Uint8Array([0, 0]) },
      { y: 'update', from: 'evil', doc: '__proto__', data: new Uint8Array([0, 0]) },
      { y: 'awareness', from: 'evil', data: new Uint8Array([9, 9, 9]) },
      { y: 'nonsense', from: 'evil', doc: 'ink', data: new Uint8Array([0, 0]) },
    ];
    for (const m of hostile) expect(a.provider.receive(m)).toBe(true);
    expect(a.provider.refused).toBe(hostile.length);
    expect(Y.encodeStateAsUpdate(a.ink)).toEqual(before);
    expect(a.ink.getArray('slide:x').toJSON()).toEqual([{ id: 'mine' }]);
    // Not the provider's: left for the deck's other messages.
    expect(a.provider.receive({ type: 'snapshot' })).toBe(false);
  });

  it('a window that hears nobody is alone; one that is answered has joined, with the others’ state', async () => {
    const [solo] = windows(1);
    expect(await solo.provider.joined).toBe(false);
    const [a, b] = windows(2);
    a.stage.getMap('stage').set('position', { id: 'q', step: 1 });
    drain([a, b]);
    expect(await b.provider.joined).toBe(true);
    expect(b.stage.getMap('stage').get('position')).toEqual({ id: 'q', step: 1 });
  });
});
