// Storage fakes for the exercise tests: a Map-backed one that counts its writes, and one that is full.
import type { StorageLike } from '../../src/exercises/progress';

/** localStorage kept in a Map; `writes` counts setItem calls. */
export class MemoryStorage implements StorageLike {
  readonly map = new Map<string, string>();
  writes = 0;
  getItem(k: string): string | null {
    return this.map.get(k) ?? null;
  }
  setItem(k: string, v: string): void {
    this.writes++;
    this.map.set(k, v);
  }
}

/** A storage that refuses every write as a full one does (QuotaExceededError). */
export const FULL_STORAGE: StorageLike = {
  getItem: () => null,
  setItem: () => {
    throw Object.assign(new Error('quota'), { name: 'QuotaExceededError' });
  },
};
