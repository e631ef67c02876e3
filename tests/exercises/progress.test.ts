import { describe, expect, it } from 'vitest';
import { loadProgress, progressOf, record, STORAGE_KEY, type StorageLike } from '../../src/exercises/progress';

class MemoryStorage implements StorageLike {
  readonly map = new Map<string, string>();
  getItem(k: string): string | null {
    return this.map.get(k) ?? null;
  }
  setItem(k: string, v: string): void {
    this.map.set(k, v);
  }
}

describe('progress', () => {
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
    expect(progressOf(loadProgress(s), 'quat-compose').attempted).toHaveLength(200);
  });
});
