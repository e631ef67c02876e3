import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { evaluate, MAX_INPUT_LENGTH } from '../../src/exercises/expr';

const S3 = Math.sqrt(3);

function value(s: string): number {
  const r = evaluate(s);
  if (!r.ok) throw new Error(`"${s}" failed: ${r.message} @${r.position}`);
  return r.value;
}

describe('evaluate: valid input', () => {
  const cases: [string, number][] = [
    ['0.866', 0.866],
    ['√3/2', S3 / 2],
    ['√(3)/2', S3 / 2],
    ['sqrt(3)/2', S3 / 2],
    ['SQRT(3) / 2', S3 / 2],
    ['1/3', 1 / 3],
    ['-2/3', -2 / 3],
    ['−2/3', -2 / 3], // U+2212 minus sign
    ['cos(30)', S3 / 2],
    ['cos(30°)', S3 / 2],
    ['cos 30', S3 / 2],
    ['sin30°', 0.5],
    ['sin(30deg)', 0.5],
    ['cos(pi/6)', S3 / 2], // π in the argument: radians
    ['cos(π/3)', 0.5],
    ['tan(45)', 1],
    ['acos(0.5)', 60],
    ['asin(1)', 90],
    ['atan(1)', 45],
    ['arccos(0)', 90],
    ['pi/3', Math.PI / 3],
    ['π', Math.PI],
    ['.5', 0.5],
    ['1e-3', 0.001],
    ['2.5E+2', 250],
    ['1.', 1],
    ['2√3', 2 * S3],
    ['2 √3', 2 * S3],
    ['2pi', 2 * Math.PI],
    ['3(1+1)', 6],
    ['(1)(2)', 2],
    ['2cos(60)', 1],
    ['√2√2', 2],
    ['√√16', 2],
    ['√2/2', Math.SQRT1_2],
    ['1/√2', Math.SQRT1_2],
    ['-√2/2', -Math.SQRT1_2],
    ['2^3^2', 512],
    ['-2^2', -4],
    ['2^-1', 0.5],
    ['3²', 9],
    ['2³', 8],
    ['2×3', 6],
    ['2·3', 6],
    ['2⋅3', 6],
    ['6÷4', 1.5],
    ['--1', 1],
    ['+1', 1],
    ['１／２', 0.5], // full-width
    ['[1+1]*2', 4],
    ['  0.5  ', 0.5],
    ['abs(-2)', 2],
    ['1/2 + √6/4', 0.5 + Math.sqrt(6) / 4],
    ['(√3/2)^2 - 1/4', 0.5],
    ['60°', 60],
    ['cos(acos(0.25))', 0.25],
    ['0.5\u200b', 0.5], // a zero-width space pasted along is nothing, not an unknown character
    ['\ufeff√2/2', Math.SQRT1_2],
    ['1\u200d/\u200c2', 0.5],
    ['\u200e-0.5\u200f', -0.5],
    ['cos 30 + 1', S3 / 2 + 1], // a function without parentheses takes one factor: cos(30) + 1
    ['2cos 60', 1],
  ];
  it.each(cases)('%s', (s, expected) => {
    expect(value(s)).toBeCloseTo(expected, 12);
  });

  it('reports the angle unit: π without ° is radians, ° or an inverse trig function is degrees', () => {
    const unit = (s: string) => {
      const r = evaluate(s);
      return r.ok ? r.angleUnit : 'error';
    };
    expect(unit('pi/3')).toBe('rad');
    expect(unit('60')).toBe('none');
    expect(unit('60°')).toBe('deg');
    expect(unit('acos(0.5)')).toBe('deg');
    expect(unit('cos(pi/3)')).toBe('none'); // the value of a trig function is a plain number
  });

  it('trigRadians reads a plain number in a trig argument as radians, and nothing else differently', () => {
    const rad = (x: string) => {
      const r = evaluate(x, { trigRadians: true });
      if (!r.ok) throw new Error(r.message);
      return r.value;
    };
    expect(value('cos(0.785)')).toBeCloseTo(Math.cos((0.785 * Math.PI) / 180), 12);
    expect(rad('cos(0.785)')).toBeCloseTo(Math.cos(0.785), 12);
    expect(rad('sin(0.5236)*2')).toBeCloseTo(2 * Math.sin(0.5236), 12);
    expect(rad('cos(30°)')).toBeCloseTo(S3 / 2, 12); // a degree mark still says degrees
    expect(rad('cos(π/6)')).toBeCloseTo(S3 / 2, 12);
    expect(rad('acos(0.5)')).toBeCloseTo(60, 12); // inverse functions still return degrees
    expect(rad('√3/2')).toBeCloseTo(S3 / 2, 12);
  });

  it('never returns −0', () => {
    expect(Object.is(value('-0'), 0)).toBe(true);
    expect(Object.is(value('sin(-180)'), 0)).toBe(true);
  });

  it('round-trips every finite decimal a student could type', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true, noDefaultInfinity: true }), (x) => {
        const s = x.toFixed(6);
        expect(value(s)).toBeCloseTo(Number(s), 9);
      }),
    );
  });

  it('agrees with a direct computation on random fractions and roots', () => {
    fc.assert(
      fc.property(fc.integer({ min: -50, max: 50 }), fc.integer({ min: 1, max: 50 }), fc.integer({ min: 0, max: 30 }), (p, q, k) => {
        expect(value(`${p}/${q}`)).toBeCloseTo(p / q, 12);
        expect(value(`${p}√${k}/${q}`)).toBeCloseTo((p * Math.sqrt(k)) / q, 12);
        expect(value(`${p}*sqrt(${k})/${q}`)).toBeCloseTo((p * Math.sqrt(k)) / q, 12);
      }),
    );
  });
});

describe('evaluate: invalid input gives a Korean message and a position', () => {
  const cases: [string, string, RegExp][] = [
    ['abc', 'unknown-name', /알 수 없는 이름/],
    ['x', 'unknown-name', /x 는 값이 아닙니다/], // a lone x is not a multiplication sign…
    ['2x3', 'syntax', /곱하기는 \* 또는 ×/], // …one between two values is
    ['2 x (1+1)', 'syntax', /곱하기/],
    ['2x', 'unknown-name', /값이 아닙니다/],
    ['cos π/6', 'ambiguous', /cos\(π\/6\) 인지 cos\(π\)\/6 인지 괄호로/],
    ['sin π/3', 'ambiguous', /sin\(π\/3\) 인지 sin\(π\)\/3 인지/],
    ['cos 30*2', 'ambiguous', /cos\(30\*2\) 인지 cos\(30\)\*2 인지/],
    ['cos 2π', 'ambiguous', /cos\(2π\) 인지 cos\(2\)π 인지/],
    ['cos 30°/2', 'ambiguous', /cos\(30°\/2\) 인지 cos\(30°\)\/2 인지/],
    ['sqrt 3/2', 'ambiguous', /sqrt\(3\/2\) 인지 sqrt\(3\)\/2 인지/],
    ['1\u0007', 'unknown-char', /보이지 않는 문자 U\+0007/],
    ['2e', 'unknown-name', /알 수 없는 이름/],
    ['1//2', 'syntax', /앞에 값이 필요/],
    ['', 'empty', /입력/],
    ['   ', 'empty', /입력/],
    ['(1', 'parens', /닫는 괄호/],
    ['((1+2)', 'parens', /닫는 괄호/],
    ['1)', 'parens', /여는 괄호/],
    ['()', 'syntax', /비어/],
    ['1/0', 'div-zero', /0으로 나눌 수 없/],
    ['1/(1-1)', 'div-zero', /0으로 나눌 수 없/],
    ['1 2', 'syntax', /연산자/],
    ['0,5', 'syntax', /쉼표/],
    ['1.2.3', 'syntax', /소수점/],
    ['1+', 'syntax', /값이 필요/],
    ['*2', 'syntax', /앞에 값이 필요/],
    ['√(-1)', 'domain', /음수의 제곱근/],
    ['√-4', 'domain', /음수의 제곱근/],
    ['sqrt(-2)', 'domain', /음수의 제곱근/],
    ['asin(2)', 'domain', /−1 과 1 사이/],
    ['acos(-1.5)', 'domain', /−1 과 1 사이/],
    ['tan(90)', 'domain', /tan/],
    ['(-8)^(1/3)', 'domain', /거듭제곱/],
    ['9^9^9', 'overflow', /너무 큽니다/],
    ['1e999', 'overflow', /너무 큽니다/],
    ['10^13', 'overflow', /너무 큽니다/],
    ['1/2√3', 'ambiguous', /1\/\(2√3\) 인지 \(1\/2\)√3 인지 괄호로/],
    ['1/2pi', 'ambiguous', /1\/\(2pi\) 인지 \(1\/2\)pi 인지/],
    ['-3/2√3', 'ambiguous', /-3\/\(2√3\) 인지 \(-3\/2\)√3 인지/],
    ['cos', 'syntax', /값이 필요/],
    ['°', 'syntax', /각도 값/],
    ['x'.repeat(MAX_INPUT_LENGTH + 1), 'too-long', /너무 깁니다: 200자까지 입력할 수 있습니다 \(지금 201자\)/],
    ['1'.repeat(10_000), 'too-long', /200자까지 입력할 수 있습니다 \(지금 10000자\)/], // a paste, not "too large"
    ['1'.repeat(200), 'overflow', /너무 큽니다 \(절댓값 10¹² 이하만/],
    ['('.repeat(41) + '1' + ')'.repeat(41), 'too-deep', /40겹까지/],
  ];
  it.each(cases)('%s', (s, code, message) => {
    const r = evaluate(s);
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.code).toBe(code);
    expect(r.message).toMatch(message);
    expect(r.position).toBeGreaterThanOrEqual(0);
    expect(r.position).toBeLessThanOrEqual(s.length);
  });

  it('points at the offending character', () => {
    const at = (s: string) => {
      const r = evaluate(s);
      return r.ok ? -1 : r.position;
    };
    expect(at('1//2')).toBe(2);
    expect(at('2 + abc')).toBe(4);
    expect(at('1/0')).toBe(1);
    expect(at('3 * <b>')).toBe(4);
  });

  it('accepts exactly MAX_INPUT_LENGTH characters', () => {
    const s = `1${'+0'.repeat((MAX_INPUT_LENGTH - 1) / 2)}`;
    expect(s.length).toBeLessThanOrEqual(MAX_INPUT_LENGTH);
    expect(value(s)).toBe(1);
  });
});

describe('evaluate: hostile input is only an error', () => {
  const hostile = [
    '<script>alert(1)</script>',
    '"><img src=x onerror=alert(1)>',
    'constructor',
    '__proto__',
    'toString',
    'valueOf',
    'hasOwnProperty',
    'prototype',
    'Function("return 1")()',
    'eval("1")',
    'globalThis',
    'window.location',
    'process.exit()',
    'import("x")',
    '${1}',
    '`1`',
    'alert`1`',
    '1;2',
    '\u0000',
    '😀',
    '\ud800',
    'e',
    'Infinity',
    'NaN',
    '9^9^9^9^9^9^9',
    '2^1e308',
    '(((((((((((((((((((((((((((((((((((((((((((((((((1)))))))))))))))))))))))))))))))))))))))))))))))))',
    '-'.repeat(199) + '1',
    '√'.repeat(199) + '2',
    '('.repeat(200),
    '2^'.repeat(99) + '2',
  ];
  it.each(hostile)('%s', (s) => {
    const before = Object.getOwnPropertyNames(Object.prototype).length;
    const r = evaluate(s);
    expect(Object.getOwnPropertyNames(Object.prototype).length).toBe(before);
    if (r.ok) {
      expect(Number.isFinite(r.value)).toBe(true);
    } else {
      expect(typeof r.message).toBe('string');
      expect(r.message.length).toBeGreaterThan(0);
    }
  });

  it('names are looked up without the prototype chain', () => {
    for (const name of ['constructor', 'toString', 'valueOf', 'isPrototypeOf', 'propertyIsEnumerable', 'toLocaleString']) {
      const r = evaluate(`${name}(1)`);
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.code).toBe('unknown-name');
    }
  });

  // "Never hangs" is the test's timeout: a wall-clock bound per input would fail on a busy machine.
  it('never throws, never hangs and never returns a non-finite value on arbitrary strings', () => {
    const alphabet = '0123456789.+-*/^()√π°eE abcdegiloqrstnpx²,[]−×·÷'.split('');
    fc.assert(
      fc.property(
        fc.oneof(
          fc.string({ maxLength: 260 }),
          fc.array(fc.constantFrom(...alphabet), { maxLength: 220 }).map((a) => a.join('')),
        ),
        (s) => {
          const r = evaluate(s);
          if (r.ok) expect(Number.isFinite(r.value)).toBe(true);
          else {
            expect(r.message.length).toBeGreaterThan(0);
            expect(r.position).toBeGreaterThanOrEqual(0);
            expect(r.position).toBeLessThanOrEqual(Math.max(s.length, MAX_INPUT_LENGTH));
          }
        },
      ),
      { numRuns: 3000 },
    );
  });
});
