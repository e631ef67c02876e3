// The class poll on the stage (src/shared/stage.ts parsePoll): what a presenter's window writes
// comes back whole; anything else — wrong types, long strings, a tally with too many bins or
// negative counts — is no poll, and never throws.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { parsePoll, type PollState } from '../../src/shared/stage';

const poll: PollState = {
  id: 'P'.repeat(24),
  exercise: 'quat-basics',
  slide: 'quaternion-basics',
  part: 1,
  shown: true,
  result: {
    total: 3,
    bins: [
      { id: 'right', label: '정답', right: true, count: 2 },
      { id: 'other', label: '기타', right: false, count: 1 },
    ],
  },
};

describe('the stage poll', () => {
  it('reads back what a presenter writes', () => {
    expect(parsePoll(poll)).toEqual(poll);
    const { result: _r, ...open } = poll;
    void _r;
    expect(parsePoll(open)).toEqual(open);
  });

  it('is no poll when a field is wrong', () => {
    const bad: unknown[] = [
      null,
      'poll',
      { ...poll, id: '' },
      { ...poll, id: 'x'.repeat(65) },
      { ...poll, part: -1 },
      { ...poll, part: 1.5 },
      { ...poll, shown: 'yes' },
      { ...poll, exercise: 3 },
    ];
    for (const b of bad) expect(parsePoll(b)).toBeNull();
    // A damaged tally is dropped, the poll kept.
    for (const result of [
      { total: -1, bins: [] },
      { total: 1, bins: Array.from({ length: 17 }, () => ({ id: 'x', label: 'x', right: false, count: 0 })) },
      { total: 1, bins: [{ id: 'x', label: 'x'.repeat(41), right: false, count: 1 }] },
      { total: 1, bins: [{ id: 'x', label: '<b>x</b>', right: 'no', count: 1 }] },
    ])
      expect(parsePoll({ ...poll, result })?.result).toBeUndefined();
  });

  it('never throws on anything', () => {
    fc.assert(fc.property(fc.anything(), (x) => void parsePoll(x)));
  });
});
