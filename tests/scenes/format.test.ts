import { describe, expect, it } from 'vitest';
import { fmt, fmtAngle, fmtShort, operand, texAngle } from '../../src/scenes/kit/format';

describe('readout numbers', () => {
  it('write one minus sign (−, U+2212) in text and TeX, never "-0" and never NaN', () => {
    expect(fmt(-1.5, 2)).toBe('−1.50');
    expect(fmt(-0.0001, 3)).toBe('0.000');
    expect(fmt(Number.NaN)).toBe('—');
    expect(fmtShort(-0.5)).toBe('−0.5');
    expect(fmtAngle(-90)).toBe('−90°');
    expect(fmtAngle(-0.001)).toBe('0°');
    expect(texAngle(-22.5)).toBe('−22.5^\\circ');
  });

  it('put a negative operand in parentheses: "30° + (−90°)", never "+ −90°"', () => {
    expect(`30° + ${operand(fmtAngle(-90))}`).toBe('30° + (−90°)');
    expect(`30° + ${operand(fmtAngle(90))}`).toBe('30° + 90°');
  });
});
