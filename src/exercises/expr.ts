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
// `{ trigRadians: true }` reads a plain number in a trig argument as radians instead: the checker
// uses it to tell a student who typed cos(0.785) meaning π/4 what the field read.
//
// Implicit multiplication is allowed only where it is unambiguous: before '(', '√', a constant or
// a function (2√3, 2pi, 3(1+1), 2cos(30)); never between two numbers ("2 3" is an error), and not
// right after a division ("1/2√3" could mean either 1/(2√3) or (1/2)√3, so it asks for parentheses).
// A function without parentheses takes one factor (cos 30, sin30°, cos π); when a '/', '*', '^' or
// another factor follows it ("cos π/6": cos(π/6) or cos(π)/6?), it asks for parentheses too.

import { ExprError, MAX_MAGNITUDE, MSG_TOO_LARGE, tokenize, type ExprErrorCode, type Token } from './expr-lex';
import { tr } from '../i18n/text';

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
export const MAX_DEPTH = 40;
const MSG_TOO_DEEP = tr(
  `식이 너무 깊게 중첩되어 있습니다 (괄호, √, 함수는 ${MAX_DEPTH}겹까지 쓸 수 있습니다)`,
  `The expression is nested too deeply (parentheses, √ and functions may be nested ${MAX_DEPTH} deep)`,
);

export interface EvaluateOptions {
  /** Read a plain number in a trig function's argument as radians (default: degrees). */
  readonly trigRadians?: boolean;
}

/** Value with the angle-unit hints of the sub-expression it came from. */
interface Val {
  readonly v: number;
  readonly pi: boolean;
  readonly deg: boolean;
}

const DEG = Math.PI / 180;

type Fn = (arg: Val, pos: number, radians: boolean) => number;

/** Argument of a direct trig function, in radians (`radians`: a plain number is radians already). */
const trigArg = (a: Val, radians: boolean): number => (a.deg ? a.v * DEG : a.pi || radians ? a.v : a.v * DEG);

function inverseTrig(name: string, f: (x: number) => number): Fn {
  return (a, pos) => {
    if (name !== 'atan' && (a.v < -1 - 1e-12 || a.v > 1 + 1e-12)) {
      throw new ExprError('domain', tr(`${name} 의 값은 −1 과 1 사이여야 합니다`, `The value of ${name} must be between −1 and 1`), pos);
    }
    const x = name === 'atan' ? a.v : Math.min(1, Math.max(-1, a.v));
    return f(x) / DEG;
  };
}

function snapTiny(x: number): number {
  return Math.abs(x) < 1e-15 ? 0 : x;
}

const FUNCTIONS: ReadonlyMap<string, Fn> = new Map<string, Fn>([
  ['sin', (a, _pos, radians) => snapTiny(Math.sin(trigArg(a, radians)))],
  ['cos', (a, _pos, radians) => snapTiny(Math.cos(trigArg(a, radians)))],
  [
    'tan',
    (a, pos, radians) => {
      const r = trigArg(a, radians);
      if (Math.abs(Math.cos(r)) < 1e-12)
        throw new ExprError(
          'domain',
          tr('tan 이 정의되지 않는 각입니다 (90° + 180°·n)', 'tan is undefined at this angle (90° + 180°·n)'),
          pos,
        );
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
      if (a.v < 0) throw new ExprError('domain', tr('음수의 제곱근은 구할 수 없습니다', 'A negative number has no square root'), pos);
      return Math.sqrt(a.v);
    },
  ],
  ['abs', (a) => Math.abs(a.v)],
]);
/** Functions whose result is an angle in degrees. */
const RETURNS_DEGREES: ReadonlySet<string> = new Set(['asin', 'acos', 'atan', 'arcsin', 'arccos', 'arctan']);

/** The error for a token where an expression has ended: a number needs an operator before it, anything else cannot come there. */
function unexpected(t: Token): ExprError {
  if (t.kind === 'num')
    return new ExprError(
      'syntax',
      tr('숫자 사이에 연산자가 필요합니다 (예: 2*3)', 'An operator is needed between numbers (e.g. 2*3)'),
      t.pos,
    );
  return new ExprError('syntax', tr(`여기서 '${t.text}' 는 올 수 없습니다`, `'${t.text}' cannot come here`), t.pos);
}

class Parser {
  private i = 0;
  private depth = 0;

  constructor(
    private readonly toks: readonly Token[],
    private readonly src: string,
    private readonly trigRadians: boolean,
  ) {}

  /** The typed text from token index `from` up to (not including) token index `to`, trimmed. */
  private text(from: number, to: number): string {
    const end = this.toks[to]?.pos ?? this.src.length;
    return this.src.slice(this.toks[from].pos, end).trim();
  }

  private peek(): Token {
    return this.toks[this.i];
  }

  private next(): Token {
    return this.toks[this.i++];
  }

  private enter(pos: number): void {
    if (++this.depth > MAX_DEPTH) throw new ExprError('too-deep', MSG_TOO_DEEP, pos);
  }

  private leave(): void {
    this.depth--;
  }

  parseAll(): Val {
    const first = this.peek();
    if (first.kind === 'end') throw new ExprError('empty', tr('값을 입력하세요', 'Enter a value'), 0);
    const v = this.expr();
    const t = this.peek();
    if (t.kind === 'rparen') throw new ExprError('parens', tr("여는 괄호 '(' 없이 ')' 가 있습니다", "')' without an opening '('"), t.pos);
    if (t.kind !== 'end') throw unexpected(t);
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
    const start = this.i;
    let left = this.unary();
    /** Token index of the last '/' when nothing but its divisor came after it, else -1. */
    let division = -1;
    for (;;) {
      const t = this.peek();
      if (t.kind === 'op' && (t.text === '*' || t.text === '/')) {
        const at = this.i;
        this.next();
        const right = this.unary();
        if (t.text === '/') {
          if (right.v === 0) throw new ExprError('div-zero', tr('0으로 나눌 수 없습니다', 'Cannot divide by 0'), t.pos);
          left = combine(left.v / right.v, left, right);
          division = at;
        } else {
          left = combine(left.v * right.v, left, right);
          division = -1;
        }
        continue;
      }
      if (t.kind === 'lparen' || t.kind === 'sqrt' || t.kind === 'pi' || t.kind === 'name') {
        if (division >= 0) {
          const factor = this.i;
          this.pow();
          const [a, b, c] = [this.text(start, division), this.text(division + 1, factor), this.text(factor, this.i)];
          throw new ExprError('ambiguous', ambiguous(`${a}/(${b}${c})`, `(${a}/${b})${c}`, ['1/(2√3)', '(1/2)√3']), t.pos);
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
      if (Number.isNaN(v))
        throw new ExprError('domain', tr('음수의 분수 거듭제곱은 구할 수 없습니다', 'A negative number has no fractional power'), t.pos);
      if (!Number.isFinite(v) || Math.abs(v) > MAX_MAGNITUDE) throw new ExprError('overflow', MSG_TOO_LARGE, t.pos);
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
      if (arg.v < 0) throw new ExprError('domain', tr('음수의 제곱근은 구할 수 없습니다', 'A negative number has no square root'), t.pos);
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
        if (this.peek().kind === 'rparen')
          throw new ExprError('syntax', tr('괄호 안이 비어 있습니다', 'The parentheses are empty'), this.peek().pos);
        const v = this.expr();
        this.leave();
        const close = this.next();
        if (close.kind !== 'rparen') {
          if (close.kind === 'end') throw new ExprError('parens', tr("닫는 괄호 ')' 가 없습니다", "The closing ')' is missing"), t.pos);
          throw unexpected(close);
        }
        return v;
      }
      case 'name': {
        const fn = FUNCTIONS.get(t.text) as Fn;
        this.enter(t.pos);
        let arg: Val;
        const bare = this.peek().kind !== 'lparen';
        const argStart = this.i;
        if (!bare) {
          arg = this.primary();
          // A degree mark right after the closing parenthesis belongs to the argument: cos(30)°.
        } else if (this.peek().kind === 'end') {
          throw new ExprError(
            'syntax',
            tr(`${t.text} 뒤에 값이 필요합니다 (예: ${t.text}(30))`, `${t.text} needs a value after it (e.g. ${t.text}(30))`),
            t.pos,
          );
        } else {
          arg = this.root();
        }
        if (this.peek().kind === 'deg') {
          this.next();
          arg = { ...arg, deg: true };
        }
        if (bare) this.bareArgument(t.text, argStart);
        this.leave();
        const v = fn(arg, t.pos, this.trigRadians);
        return { v, pi: false, deg: RETURNS_DEGREES.has(t.text) };
      }
      case 'end':
        throw new ExprError(
          'syntax',
          tr('식이 끝나지 않았습니다: 마지막에 값이 필요합니다', 'The expression is unfinished: a value is needed at the end'),
          t.pos,
        );
      case 'rparen':
        throw new ExprError('syntax', tr("')' 앞에 값이 필요합니다", "A value is needed before ')'"), t.pos);
      case 'op':
        throw new ExprError('syntax', tr(`'${t.text}' 앞에 값이 필요합니다`, `A value is needed before '${t.text}'`), t.pos);
      case 'deg':
        throw new ExprError('syntax', tr("'°' 앞에 각도 값이 필요합니다", "An angle is needed before '°'"), t.pos);
      case 'sqrt':
        // unreachable: root() consumes '√'
        throw new ExprError('syntax', tr("'√' 뒤에 값이 필요합니다", "A value is needed after '√'"), t.pos);
    }
  }

  /**
   * After a function's argument written without parentheses (token `argStart` on): a '/', '*', '^'
   * or another factor next makes the reading ambiguous ("cos π/6"), so it asks for parentheses.
   */
  private bareArgument(name: string, argStart: number): void {
    const n = this.peek();
    const op = n.kind === 'op' && (n.text === '/' || n.text === '*' || n.text === '^');
    const factor = n.kind === 'lparen' || n.kind === 'sqrt' || n.kind === 'pi' || n.kind === 'name';
    if (!op && !factor) return;
    const arg = this.text(argStart, this.i);
    const after = op ? this.toks[this.i + 1] : n;
    const operand = after && (after.kind === 'num' || after.kind === 'pi') ? after.text : '…';
    const rest = `${op ? n.text : ''}${operand}`;
    throw new ExprError(
      'ambiguous',
      ambiguous(`${name}(${arg}${rest})`, `${name}(${arg})${rest}`, [`${name}(π/6)`, `${name}(π)/6`]),
      n.pos,
    );
  }
}

/** "모호한 식입니다: A 인지 B 인지 …" with the student's own pieces, or `example` when they are too long to quote. */
function ambiguous(a: string, b: string, example: readonly [string, string]): string {
  const [x, y] = a.length + b.length > 40 ? example : [a, b];
  return tr(
    `모호한 식입니다: ${x} 인지 ${y} 인지 괄호로 밝혀 쓰세요`,
    `Ambiguous expression: add parentheses to say whether you mean ${x} or ${y}`,
  );
}

function combine(v: number, a: Val, b: Val): Val {
  return { v, pi: a.pi || b.pi, deg: a.deg || b.deg };
}

/**
 * Evaluates a student's answer. Never throws; never evaluates code.
 * Errors carry a Korean message and the 0-based position (in UTF-16 code units) where it went wrong.
 */
export function evaluate(input: string, options: EvaluateOptions = {}): ExprResult {
  if (typeof input !== 'string') return fail('syntax', tr('값을 입력하세요', 'Enter a value'), 0);
  if (input.length > MAX_INPUT_LENGTH) {
    return fail(
      'too-long',
      tr(
        `식이 너무 깁니다: ${MAX_INPUT_LENGTH}자까지 입력할 수 있습니다 (지금 ${input.length}자)`,
        `The expression is too long: up to ${MAX_INPUT_LENGTH} characters (now ${input.length})`,
      ),
      MAX_INPUT_LENGTH,
    );
  }
  try {
    const toks = tokenize(input, (name) => FUNCTIONS.has(name));
    const v = new Parser(toks, input, options.trigRadians === true).parseAll();
    if (Number.isNaN(v.v)) return fail('domain', tr('값을 계산할 수 없습니다', 'The value cannot be computed'), 0);
    if (!Number.isFinite(v.v) || Math.abs(v.v) > MAX_MAGNITUDE) return fail('overflow', MSG_TOO_LARGE, 0);
    const value = v.v === 0 ? 0 : v.v; // no −0
    return { ok: true, value, angleUnit: v.deg ? 'deg' : v.pi ? 'rad' : 'none' };
  } catch (e) {
    if (e instanceof ExprError) return fail(e.code, e.message, e.position);
    if (e instanceof RangeError) return fail('too-deep', MSG_TOO_DEEP, 0);
    throw e;
  }
}

function fail(code: ExprErrorCode, message: string, position: number): ExprResult {
  return { ok: false, code, message, position };
}
