import { describe, expect, it } from 'vitest';
import { decimal, eq, eqTuple, exactForm, tex, texLinear } from '../../src/exercises/format';
import { freshSeed, int, mulberry32, pick } from '../../src/exercises/rng';

describe('format: exact forms for the worked solutions', () => {
  it('recognises fractions and simple roots', () => {
    expect(tex(2 / 3)).toBe('\\tfrac{2}{3}');
    expect(tex(-1 / 3)).toBe('-\\tfrac{1}{3}');
    expect(tex(Math.SQRT1_2)).toBe('\\tfrac{\\sqrt{2}}{2}');
    expect(tex(Math.sqrt(3) / 2)).toBe('\\tfrac{\\sqrt{3}}{2}');
    expect(tex(Math.sqrt(2) / 4)).toBe('\\tfrac{\\sqrt{2}}{4}');
    expect(tex(Math.sqrt(3))).toBe('\\sqrt{3}');
    expect(tex(3)).toBe('3');
    expect(tex(0)).toBe('0');
    expect(tex(1 / 25)).toBe('\\tfrac{1}{25}');
  });

  it('falls back to a decimal for anything else', () => {
    expect(exactForm(Math.cos(Math.PI / 8))).toBeNull();
    expect(tex(Math.cos(Math.PI / 8))).toBe('0.9239');
    expect(decimal(-0.00001)).toBe('0');
    expect(decimal(1.5)).toBe('1.5');
  });

  it('never writes "=" before a rounded number', () => {
    expect(eq(Math.cos(Math.PI / 8))).toBe('\\approx 0.9239');
    expect(eq(0.5)).toBe('= \\tfrac{1}{2} \\approx 0.5');
    expect(eq(3)).toBe('= 3');
    expect(eqTuple([1, 0, 0])).toBe('= \\left(1,\\ 0,\\ 0\\right)');
    expect(eqTuple([0.5, Math.cos(1)])).toMatch(/^\\approx /);
  });

  it('folds signs into linear combinations', () => {
    expect(
      texLinear([
        [0.5, 'p'],
        [-1, 'v'],
        [Math.sqrt(3), 'w'],
      ]),
    ).toBe('\\tfrac{1}{2}\\,p - v + \\sqrt{3}\\,w');
    expect(texLinear([[-2, 'p']])).toBe('-2\\,p');
    expect(texLinear([])).toBe('0');
  });
});

describe('rng', () => {
  it('is deterministic per seed and spread over [0, 1)', () => {
    const a = mulberry32(42),
      b = mulberry32(42);
    const xs = Array.from({ length: 1000 }, () => a());
    expect(Array.from({ length: 1000 }, () => b())).toEqual(xs);
    expect(Math.min(...xs)).toBeGreaterThanOrEqual(0);
    expect(Math.max(...xs)).toBeLessThan(1);
    const mean = xs.reduce((s, x) => s + x, 0) / xs.length;
    expect(Math.abs(mean - 0.5)).toBeLessThan(0.05);
  });

  it('pick and int stay in range', () => {
    const r = mulberry32(7);
    for (let i = 0; i < 500; i++) {
      expect([1, 2, 3]).toContain(pick(r, [1, 2, 3]));
      const k = int(r, -2, 2);
      expect(k).toBeGreaterThanOrEqual(-2);
      expect(k).toBeLessThanOrEqual(2);
    }
    expect(pick(() => 0.9999999999, ['a', 'b'])).toBe('b');
  });

  it('freshSeed is non-zero, differs from the current one and cannot loop forever', () => {
    expect(freshSeed(5, () => 0.5)).not.toBe(5);
    expect(freshSeed(0, () => 0)).not.toBe(0);
    const stuck = Math.floor(0.5 * 0xffffffff) + 1;
    expect(freshSeed(stuck, () => 0.5)).not.toBe(stuck);
  });
});
