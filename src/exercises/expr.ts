// A small, safe arithmetic expression evaluator for the students' answers.
//
// Recursive descent over a fixed grammar; it never calls eval/Function and looks names up in a
// Map (no prototype chain), so hostile input is only ever a parse error.
//
//   expr    := term (('+' | '-') term)*
//   term    := unary (('*' | '/') unary | <implicit ×> pow)*
//   unary   := ('-' | '+') unary | pow       -- unary minus binds looser than '^': -2^2 = -4
//   pow     := root ('^' unary)?             -- right-associative: 2^3^2 = 2^9, 2^-1 = 0.5
//   root    := '√' root | postfix
//   postfix := primary ('°' | 'deg')?
//   primary := number | '(' expr ')' | constant | function ( '(' expr ')' | root )
//
// Angles: trig functions take DEGREES (cos(30) = √3/2) unless their argument contains π and no
// degree mark, in which case it is read in radians (cos(π/6) = √3/2). acos/asin/atan return
// degrees. The result carries the same hint (`angleUnit`) so an angle field can read `pi/3` as 60°.
//
// Implicit multiplication is allowed only where it is unambiguous: before '(', '√', a constant or
// a function (2√3, 2pi, 3(1+1), 2cos(30)); never between two numbers ("2 3" is an error), and not
// right after a division ("1/2√3" could mean either 1/(2√3) or (1/2)√3, so it asks for parentheses).

import { ExprError, MAX_MAGNITUDE, tokenize, type ExprErrorCode, type Token } from './expr-lex';

export type { ExprErrorCode } from './expr-lex';

export type ExprResult =
  | {
      readonly ok: true;
      readonly value: number;
      /** 'deg' if a degree mark or an inverse trig function appears, 'rad' if π appears without one. */
      readonly angleUnit: 'deg' | 'rad' | 'none';
    }
  | { readonly ok: false; readonly code: ExprErrorCode; readonly message: string; readonly position: number };

/** Longest input accepted, in UTF-16 code units. */
export const MAX_INPUT_LENGTH = 200;
/** Deepest nesting of parentheses, roots and function calls. */
const MAX_DEPTH = 40;

/** Value with the angle-unit hints of the sub-expression it came from. */
interface Val {
  readonly v: number;
  readonly pi: boolean;
  readonly deg: boolean;
}

const DEG = Math.PI / 180;

type Fn = (arg: Val, pos: number) => number;

/** Argument of a direct trig function, in radians. */
const trigArg = (a: Val): number => (a.pi && !a.deg ? a.v : a.v * DEG);

function inverseTrig(name: string, f: (x: number) => number): Fn {
  return (a, pos) => {
    if (name !== 'atan' && (a.v < -1 - 1e-12 || a.v > 1 + 1e-12)) {
      throw new ExprError('domain', `${name} 의 값은 −1 과 1 사이여야 합니다`, pos);
    }
    const x = name === 'atan' ? a.v : Math.min(1, Math.max(-1, a.v));
    return f(x) / DEG;
  };
}

function snapTiny(x: number): number {
  return Math.abs(x) < 1e-15 ? 0 : x;
}

const FUNCTIONS: ReadonlyMap<string, Fn> = new Map<string, Fn>([
  ['sin', (a) => snapTiny(Math.sin(trigArg(a)))],
  ['cos', (a) => snapTiny(Math.cos(trigArg(a)))],
  [
    'tan',
    (a, pos) => {
      const r = trigArg(a);
      if (Math.abs(Math.cos(r)) < 1e-12) throw new ExprError('domain', 'tan 이 정의되지 않는 각입니다 (90° + 180°·n)', pos);
      return snapTiny(Math.tan(r));
    },
  ],
  ['asin', inverseTrig('asin', Math.asin)],
  ['acos', inverseTrig('acos', Math.acos)],
  ['atan', inverseTrig('atan', Math.atan)],
  ['arcsin', inverseTrig('asin', Math.asin)],
  ['arccos', inverseTrig('acos', Math.acos)],
  ['arctan', inverseTrig('atan', Math.atan)],
  [
    'sqrt',
    (a, pos) => {
      if (a.v < 0) throw new ExprError('domain', '음수의 제곱근은 구할 수 없습니다', pos);
      return Math.sqrt(a.v);
    },
  ],
  ['abs', (a) => Math.abs(a.v)],
]);
/** Functions whose result is an angle in degrees. */
const RETURNS_DEGREES: ReadonlySet<string> = new Set(['asin', 'acos', 'atan', 'arcsin', 'arccos', 'arctan']);

class Parser {
  private i = 0;
  private depth = 0;

  constructor(private readonly toks: readonly Token[]) {}

  private peek(): Token {
    return this.toks[this.i];
  }

  private next(): Token {
    return this.toks[this.i++];
  }

  private enter(pos: number): void {
    if (++this.depth > MAX_DEPTH) throw new ExprError('too-deep', '식이 너무 깊게 중첩되어 있습니다', pos);
  }

  private leave(): void {
    this.depth--;
  }

  parseAll(): Val {
    const first = this.peek();
    if (first.kind === 'end') throw new ExprError('empty', '값을 입력하세요', 0);
    const v = this.expr();
    const t = this.peek();
    if (t.kind === 'rparen') throw new ExprError('parens', "여는 괄호 '(' 없이 ')' 가 있습니다", t.pos);
    if (t.kind !== 'end') {
      if (t.kind === 'num') throw new ExprError('syntax', '숫자 사이에 연산자가 필요합니다 (예: 2*3)', t.pos);
      throw new ExprError('syntax', `여기서 '${t.text}' 는 올 수 없습니다`, t.pos);
    }
    return v;
  }

  private expr(): Val {
    let left = this.term();
    for (;;) {
      const t = this.peek();
      if (t.kind !== 'op' || (t.text !== '+' && t.text !== '-')) return left;
      this.next();
      const right = this.term();
      left = combine(t.text === '+' ? left.v + right.v : left.v - right.v, left, right);
    }
  }

  private term(): Val {
    let left = this.unary();
    let afterDivision = false;
    for (;;) {
      const t = this.peek();
      if (t.kind === 'op' && (t.text === '*' || t.text === '/')) {
        this.next();
        const right = this.unary();
        if (t.text === '/') {
          if (right.v === 0) throw new ExprError('div-zero', '0으로 나눌 수 없습니다', t.pos);
          left = combine(left.v / right.v, left, right);
          afterDivision = true;
        } else {
          left = combine(left.v * right.v, left, right);
          afterDivision = false;
        }
        continue;
      }
      if (t.kind === 'lparen' || t.kind === 'sqrt' || t.kind === 'pi' || t.kind === 'name') {
        if (afterDivision) {
          throw new ExprError('ambiguous', '나눗셈 뒤의 곱셈이 모호합니다: 1/(2√3) 처럼 괄호를 쓰세요', t.pos);
        }
        const right = this.pow();
        left = combine(left.v * right.v, left, right);
        continue;
      }
      return left;
    }
  }

  private unary(): Val {
    const t = this.peek();
    if (t.kind === 'op' && (t.text === '-' || t.text === '+')) {
      this.next();
      this.enter(t.pos);
      const v = this.unary();
      this.leave();
      return t.text === '-' ? { ...v, v: -v.v } : v;
    }
    return this.pow();
  }

  private pow(): Val {
    const base = this.root();
    const t = this.peek();
    if (t.kind === 'op' && t.text === '^') {
      this.next();
      this.enter(t.pos);
      const exp = this.unary();
      this.leave();
      const v = Math.pow(base.v, exp.v);
      if (Number.isNaN(v)) throw new ExprError('domain', '음수의 분수 거듭제곱은 구할 수 없습니다', t.pos);
      if (!Number.isFinite(v) || Math.abs(v) > MAX_MAGNITUDE) throw new ExprError('overflow', '값이 너무 큽니다', t.pos);
      return combine(v, base, exp);
    }
    return base;
  }

  private root(): Val {
    const t = this.peek();
    if (t.kind === 'sqrt') {
      this.next();
      this.enter(t.pos);
      // '√-4' parses (and is then a domain error) so the student sees the real problem.
      const n = this.peek();
      const arg = n.kind === 'op' && (n.text === '-' || n.text === '+') ? this.unary() : this.root();
      this.leave();
      if (arg.v < 0) throw new ExprError('domain', '음수의 제곱근은 구할 수 없습니다', t.pos);
      return { ...arg, v: Math.sqrt(arg.v) };
    }
    return this.postfix();
  }

  private postfix(): Val {
    const v = this.primary();
    const t = this.peek();
    if (t.kind === 'deg') {
      this.next();
      return { ...v, deg: true };
    }
    return v;
  }

  private primary(): Val {
    const t = this.next();
    switch (t.kind) {
      case 'num':
        return { v: t.value as number, pi: false, deg: false };
      case 'pi':
        return { v: Math.PI, pi: true, deg: false };
      case 'lparen': {
        this.enter(t.pos);
        if (this.peek().kind === 'rparen') throw new ExprError('syntax', '괄호 안이 비어 있습니다', this.peek().pos);
        const v = this.expr();
        this.leave();
        const close = this.next();
        if (close.kind !== 'rparen') {
          if (close.kind === 'end') throw new ExprError('parens', "닫는 괄호 ')' 가 없습니다", t.pos);
          if (close.kind === 'num') throw new ExprError('syntax', '숫자 사이에 연산자가 필요합니다 (예: 2*3)', close.pos);
          throw new ExprError('syntax', `여기서 '${close.text}' 는 올 수 없습니다`, close.pos);
        }
        return v;
      }
      case 'name': {
        const fn = FUNCTIONS.get(t.text) as Fn;
        this.enter(t.pos);
        let arg: Val;
        if (this.peek().kind === 'lparen') {
          arg = this.primary();
          // A degree mark right after the closing parenthesis belongs to the argument: cos(30)°.
        } else if (this.peek().kind === 'end') {
          throw new ExprError('syntax', `${t.text} 뒤에 값이 필요합니다 (예: ${t.text}(30))`, t.pos);
        } else {
          arg = this.root();
        }
        if (this.peek().kind === 'deg') {
          this.next();
          arg = { ...arg, deg: true };
        }
        this.leave();
        const v = fn(arg, t.pos);
        return { v, pi: false, deg: RETURNS_DEGREES.has(t.text) };
      }
      case 'end':
        throw new ExprError('syntax', '식이 끝나지 않았습니다: 마지막에 값이 필요합니다', t.pos);
      case 'rparen':
        throw new ExprError('syntax', "')' 앞에 값이 필요합니다", t.pos);
      case 'op':
        throw new ExprError('syntax', `'${t.text}' 앞에 값이 필요합니다`, t.pos);
      case 'deg':
        throw new ExprError('syntax', "'°' 앞에 각도 값이 필요합니다", t.pos);
      case 'sqrt':
        // unreachable: root() consumes '√'
        throw new ExprError('syntax', "'√' 뒤에 값이 필요합니다", t.pos);
    }
  }
}

function combine(v: number, a: Val, b: Val): Val {
  return { v, pi: a.pi || b.pi, deg: a.deg || b.deg };
}

/**
 * Evaluates a student's answer. Never throws; never evaluates code.
 * Errors carry a Korean message and the 0-based position (in UTF-16 code units) where it went wrong.
 */
export function evaluate(input: string): ExprResult {
  if (typeof input !== 'string') return fail('syntax', '값을 입력하세요', 0);
  if (input.length > MAX_INPUT_LENGTH) {
    return fail('too-long', `식이 너무 깁니다 (최대 ${MAX_INPUT_LENGTH}자)`, MAX_INPUT_LENGTH);
  }
  try {
    const toks = tokenize(input, (name) => FUNCTIONS.has(name));
    const v = new Parser(toks).parseAll();
    if (Number.isNaN(v.v)) return fail('domain', '값을 계산할 수 없습니다', 0);
    if (!Number.isFinite(v.v) || Math.abs(v.v) > MAX_MAGNITUDE) return fail('overflow', '값이 너무 큽니다', 0);
    const value = v.v === 0 ? 0 : v.v; // no −0
    return { ok: true, value, angleUnit: v.deg ? 'deg' : v.pi ? 'rad' : 'none' };
  } catch (e) {
    if (e instanceof ExprError) return fail(e.code, e.message, e.position);
    if (e instanceof RangeError) return fail('too-deep', '식이 너무 깁니다', 0);
    throw e;
  }
}

function fail(code: ExprErrorCode, message: string, position: number): ExprResult {
  return { ok: false, code, message, position };
}
