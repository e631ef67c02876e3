// A small seeded random number generator for the exercise variants (mulberry32), and helpers.

export type Rng = () => number;

/** mulberry32: a fast 32-bit generator; the same seed always gives the same sequence in [0, 1). */
export function mulberry32(seed: number): Rng {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** One element of a non-empty list. */
export function pick<T>(rng: Rng, items: readonly T[]): T {
  return items[Math.min(items.length - 1, Math.floor(rng() * items.length))];
}

/** An integer in [lo, hi]. */
export function int(rng: Rng, lo: number, hi: number): number {
  return lo + Math.min(hi - lo, Math.floor(rng() * (hi - lo + 1)));
}

/** A fresh non-zero 32-bit seed, different from `avoid`. */
export function freshSeed(avoid = 0, source: () => number = Math.random): number {
  for (let i = 0; i < 8; i++) {
    const s = (Math.floor(source() * 0xffffffff) + 1) >>> 0;
    if (s !== 0 && s !== avoid) return s;
  }
  return (avoid + 1) >>> 0 || 1;
}
