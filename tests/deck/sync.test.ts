import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { LastWriterWins, isNewer, isStamp, type Stamp } from '../../src/deck/sync';

/** A window: its clock, the value it shows, and the stamp it shows it under. */
interface Win {
  lww: LastWriterWins;
  value: number;
}

describe('LastWriterWins', () => {
  it('stamps local changes later than everything seen, even a clock ahead of ours', () => {
    const a = new LastWriterWins('a');
    const s1 = a.stamp();
    const s2 = a.stamp();
    expect(isNewer(s2, s1)).toBe(true);
    const ahead: Stamp = { t: Date.now() + 5000, from: 'b' };
    expect(a.accept(ahead)).toBe(true);
    expect(isNewer(a.stamp(), ahead)).toBe(true);
    expect(a.accept(s1)).toBe(false); // older: dropped
  });

  it('rejects malformed stamps and stamps from far in the future', () => {
    const a = new LastWriterWins('a');
    for (const bad of [null, 5, {}, { t: NaN, from: 'x' }, { t: -1, from: 'x' }, { t: 1, from: 7 }, { t: 1, from: 'x'.repeat(65) }])
      expect(isStamp(bad), JSON.stringify(bad)).toBe(false);
    expect(a.accept({ t: Date.now() + 3_600_000, from: 'z' })).toBe(false);
    expect(a.current).toBeNull();
  });

  it('breaks ties by window id, the same way everywhere', () => {
    expect(isNewer({ t: 5, from: 'b' }, { t: 5, from: 'a' })).toBe(true);
    expect(isNewer({ t: 5, from: 'a' }, { t: 5, from: 'b' })).toBe(false);
  });

  it('converges: windows moving at once and hearing each other in any order end on one value (property)', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 2, max: 4 }),
        fc.array(fc.tuple(fc.nat(3), fc.nat(99)), { minLength: 1, maxLength: 30 }),
        fc.infiniteStream(fc.nat()),
        (n, moves, picks) => {
          const wins: Win[] = Array.from({ length: n }, (_, i) => ({ lww: new LastWriterWins(`w${i}`), value: -1 }));
          const inFlight: { to: number; value: number; stamp: Stamp }[] = [];
          const pick = picks[Symbol.iterator]();
          const deliverOne = () => {
            const m = inFlight.splice(pick.next().value % inFlight.length, 1)[0];
            if (wins[m.to].lww.accept(m.stamp)) wins[m.to].value = m.value;
          };
          for (const [who, value] of moves) {
            const w = wins[who % n];
            w.value = value;
            const stamp = w.lww.stamp();
            wins.forEach((_, to) => to !== who % n && inFlight.push({ to, value, stamp }));
            // Some messages arrive before the next move, others cross it.
            if (inFlight.length && pick.next().value % 2) deliverOne();
          }
          while (inFlight.length) deliverOne();
          return wins.every((w) => w.value === wins[0].value && w.lww.current === wins[0].lww.current);
        },
      ),
    );
  });
});
