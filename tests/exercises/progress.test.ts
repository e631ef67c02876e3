import { describe, expect, it, vi } from 'vitest';
import { loadProgress, progressOf, record, STORAGE_KEY, type StorageLike } from '../../src/exercises/progress';
import { FULL_STORAGE, MemoryStorage } from './storage';

describe('progress', () => {
  it('tells the notify function it is given, once per visit, when storage refuses a save', async () => {
    vi.resetModules(); // a fresh module: "once per visit" is module state
    const fresh = await import('../../src/exercises/progress');
    const full = FULL_STORAGE;
    const notify = vi.fn();
    expect(fresh.record(full, 'quat-basics', 1, false, notify)).toEqual({ attempted: [1], solved: [] });
    fresh.record(full, 'quat-basics', 2, true, notify);
    fresh.record(full, 'angle-lerp', 0, false, notify);
    expect(notify).toHaveBeenCalledTimes(1);
    expect(notify.mock.calls[0][0]).toEqual({
      id: 'progress-unsaved',
      text: `${fresh.PROGRESS_UNSAVED}: 브라우저 저장 공간이 가득 찼습니다. 이 탭을 닫으면 이번에 푼 기록과 입력한 답은 사라집니다.`,
    });
  });

  it('records attempted and solved variants once each, under a namespaced key', () => {
    const s = new MemoryStorage();
    record(s, 'quat-basics', 0, false);
    record(s, 'quat-basics', 0, false);
    record(s, 'quat-basics', 0, true);
    const p = record(s, 'quat-basics', 99, false);
    expect(p).toEqual({ attempted: [0, 99], solved: [0] });
    expect(progressOf(loadProgress(s), 'angle-lerp')).toEqual({ attempted: [], solved: [] });
    expect([...s.map.keys()]).toEqual([STORAGE_KEY]);
    expect(STORAGE_KEY.startsWith('orientation:')).toBe(true);
  });

  it('keeps other exercises when one is updated (several cards share the key)', () => {
    const s = new MemoryStorage();
    record(s, 'quat-basics', 1, true);
    record(s, 'angle-lerp', 2, false);
    const all = loadProgress(s);
    expect(progressOf(all, 'quat-basics').solved).toEqual([1]);
    expect(progressOf(all, 'angle-lerp').attempted).toEqual([2]);
  });

  it('survives missing, throwing and corrupted storage', () => {
    expect(record(null, 'quat-basics', 3, true)).toEqual({ attempted: [3], solved: [3] });
    const throwing: StorageLike = {
      getItem: () => {
        throw new Error('SecurityError');
      },
      setItem: () => {
        throw new Error('QuotaExceededError');
      },
    };
    expect(loadProgress(throwing)).toEqual({});
    expect(() => record(throwing, 'quat-basics', 1, false)).not.toThrow();
    for (const junk of [
      '{',
      '[]',
      'null',
      '42',
      '{"quat-basics": 5}',
      '{"__proto__": {"x": 1}}',
      '{"quat-basics": {"attempted": ["a", -1, 2.5, 7], "solved": {}}}',
    ]) {
      const s = new MemoryStorage();
      s.setItem(STORAGE_KEY, junk);
      const p = loadProgress(s);
      expect(({} as Record<string, unknown>).x).toBeUndefined();
      for (const v of Object.values(p)) {
        expect(v.attempted.every((x) => Number.isInteger(x) && x >= 0)).toBe(true);
        expect(Array.isArray(v.solved)).toBe(true);
      }
    }
    const s = new MemoryStorage();
    s.setItem(STORAGE_KEY, '{"quat-basics": {"attempted": ["a", -1, 2.5, 7], "solved": {}}, "nope": {}}');
    expect(loadProgress(s)).toEqual({ 'quat-basics': { attempted: [7], solved: [] } });
  });

  it('caps the remembered seeds', () => {
    const s = new MemoryStorage();
    for (let i = 1; i <= 250; i++) record(s, 'quat-compose', i, false);
    const kept = Array.from({ length: 200 }, (_, i) => i + 51);
    expect(progressOf(loadProgress(s), 'quat-compose').attempted).toEqual(kept); // the newest 200
    record(s, 'quat-compose', 250, true);
    expect(progressOf(loadProgress(s), 'quat-compose')).toEqual({ attempted: kept, solved: [250] });
  });

  it('keeps what it does not understand: unknown exercise ids and unknown fields survive a save', () => {
    const s = new MemoryStorage();
    const stored = {
      'quat-from-the-future': { attempted: [4], solved: [4], streak: 3 },
      'quat-basics': { attempted: [1], solved: [], hintsUsed: 2, lastSeen: '2025-01-01' },
      settings: { theme: 'dark' },
    };
    s.setItem(STORAGE_KEY, JSON.stringify(stored));
    record(s, 'quat-basics', 5, true);
    record(s, 'angle-lerp', 0, false);
    expect(JSON.parse(s.getItem(STORAGE_KEY)!)).toEqual({
      ...stored,
      'quat-basics': { ...stored['quat-basics'], attempted: [1, 5], solved: [5] },
      'angle-lerp': { attempted: [0], solved: [] },
    });
  });

  it('merges into what another writer stored meanwhile', () => {
    const s = new MemoryStorage();
    record(s, 'quat-basics', 1, false);
    // Another tab writes its own answer (it did not know ours yet).
    s.setItem(STORAGE_KEY, JSON.stringify({ 'quat-basics': { attempted: [2], solved: [2] } }));
    expect(record(s, 'quat-compose', 3, false)).toEqual({ attempted: [3], solved: [] });
    expect(loadProgress(s)['quat-basics']).toEqual({ attempted: [2, 1], solved: [2] });
  });
});
