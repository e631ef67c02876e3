// The deck's address: #/N with an optional scene query (src/url/hash.ts).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { MAX_VALUE_LENGTH, formatHash, parseHash } from '../../src/url/hash';

describe('parseHash', () => {
  it('reads #/N (1-based) and its scene query', () => {
    expect(parseHash('#/3', 10)).toEqual({ index: 2, query: {}, valid: true });
    expect(parseHash('#/3?t=0.5&mode=slerp', 10)).toEqual({ index: 2, query: { t: '0.5', mode: 'slerp' }, valid: true });
    expect(parseHash('#/3?axis=1%2C0%2C0', 10).query).toEqual({ axis: '1,0,0' });
  });
  it('lands anything invalid on the nearest valid slide', () => {
    expect(parseHash('#/0', 10)).toMatchObject({ index: 0, valid: false });
    expect(parseHash('#/-4', 10)).toMatchObject({ index: 0, valid: false });
    expect(parseHash('#/9999', 10)).toMatchObject({ index: 9, valid: false });
    // Any number of digits clamps the same way (13 digits used to open slide 1 while 12 clamped).
    for (const digits of [12, 13, 16, 20, 400]) {
      expect(parseHash(`#/${'9'.repeat(digits)}`, 10), `${digits} digits`).toMatchObject({ index: 9, valid: false });
      expect(parseHash(`#/-${'9'.repeat(digits)}`, 10), `-${digits} digits`).toMatchObject({ index: 0, valid: false });
    }
    expect(parseHash('#/0000000000000000003', 10)).toMatchObject({ index: 2, valid: true });
    expect(parseHash('#/abc', 10)).toMatchObject({ index: 0, valid: false });
    expect(parseHash('#/%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E', 10)).toMatchObject({ index: 0, valid: false });
    expect(parseHash('#/<script>alert(1)</script>', 10)).toMatchObject({ index: 0, valid: false });
    expect(parseHash('#/%E0%A4%A', 10)).toMatchObject({ index: 0, valid: false });
    expect(parseHash('', 10)).toEqual({ index: 0, query: {}, valid: true });
    expect(parseHash('#/2.5', 10)).toMatchObject({ index: 0, valid: false });
  });
  it('drops malformed or hostile query pieces', () => {
    const q = parseHash('#/2?__proto__=1&constructor=2&t=%ZZ&ok=1&=3&x', 10).query;
    expect(Object.keys(q)).toEqual(['constructor', 'ok']);
    expect(Object.getPrototypeOf(q)).toBeNull();
    // Values are bounded: the longest a scene takes (the converter's field, MAX_VALUE_LENGTH) is kept, a longer one dropped.
    expect(parseHash(`#/2?t=${'9'.repeat(MAX_VALUE_LENGTH + 1)}`, 10).query).toEqual({});
    expect(parseHash(`#/2?t=${'9'.repeat(MAX_VALUE_LENGTH)}`, 10).query).toEqual({ t: '9'.repeat(MAX_VALUE_LENGTH) });
  });
  it('keeps every value of a repeated key, in order (the scene picks the last valid one)', () => {
    expect(parseHash('#/2?t=0.5&t=abc', 10).query).toEqual({ t: ['0.5', 'abc'] });
    expect(parseHash('#/2?t=1&mode=x&t=2&t=3', 10).query).toEqual({ t: ['1', '2', '3'], mode: 'x' });
    expect(formatHash(1, parseHash('#/2?t=0.5&t=abc&m=1', 10).query)).toBe('#/2?t=0.5&t=abc&m=1');
  });
  it('round-trips formatHash', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 49 }),
        fc.dictionary(fc.stringMatching(/^[a-z][a-z0-9]{0,6}$/), fc.string({ maxLength: 20 }), { maxKeys: 5 }),
        (i, q) => {
          const p = parseHash(formatHash(i, q), 50);
          return p.index === i && p.valid && JSON.stringify({ ...p.query }) === JSON.stringify(q);
        },
      ),
    );
  });
});
