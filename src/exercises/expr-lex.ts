// The lexer of the answer evaluator (expr.ts): normalizes full-width and Unicode operator
// characters and cuts the input into tokens, reporting errors with their position.
import { tr } from '../i18n/text';

export type ExprErrorCode =
  | 'empty'
  | 'too-long'
  | 'syntax'
  | 'unknown-name'
  | 'unknown-char'
  | 'parens'
  | 'div-zero'
  | 'domain'
  | 'overflow'
  | 'ambiguous'
  | 'too-deep';

/** Results beyond this magnitude are reported as too large (a hand calculation never needs them). */
export const MAX_MAGNITUDE = 1e12;
/** What an answer beyond MAX_MAGNITUDE is told. */
export const MSG_TOO_LARGE = tr(
  '값이 너무 큽니다 (절댓값 10¹² 이하만 받습니다)',
  'The value is too large (only absolute values up to 10¹² are accepted)',
);

export type TokKind = 'num' | 'name' | 'op' | 'lparen' | 'rparen' | 'sqrt' | 'deg' | 'pi' | 'end';
export interface Token {
  readonly kind: TokKind;
  readonly text: string;
  readonly pos: number;
  readonly value?: number;
}

export class ExprError extends Error {
  constructor(
    readonly code: ExprErrorCode,
    message: string,
    readonly position: number,
  ) {
    super(message);
  }
}

/** Maps one input character to the character the lexer reads (full-width forms, Unicode operators). */
function normChar(c: string): string {
  switch (c) {
    case '−': // minus sign
    case '–': // en dash
    case '－':
      return '-';
    case '×':
    case '·':
    case '⋅':
    case '∙':
    case '＊':
      return '*';
    case '÷':
    case '∕':
      return '/';
    case '\u3000':
    case '\u00a0':
    case '\t':
    case '\n':
    case '\r':
      return ' ';
    case '\u200b': // zero-width space, joiners and other invisible marks a paste brings along
    case '\u200c':
    case '\u200d':
    case '\u2060':
    case '\ufeff':
    case '\u00ad':
    case '\u200e':
    case '\u200f':
    case '\u061c':
      return ' ';
    case 'º': // masculine ordinal, often typed for °
    case '˚':
      return '°';
    case '²':
    case '³':
      return c;
    case 'Π':
      return 'π';
  }
  const code = c.charCodeAt(0);
  // Other spaces (U+2000..U+200A, U+202F, U+205F) and bidirectional controls (U+202A..U+202E, U+2066..U+2069).
  if ((code >= 0x2000 && code <= 0x200a) || code === 0x202f || code === 0x205f || (code >= 0x202a && code <= 0x202e)) return ' ';
  if (code >= 0x2066 && code <= 0x2069) return ' ';
  // Full-width ASCII (U+FF01..U+FF5E) → ASCII.
  if (code >= 0xff01 && code <= 0xff5e) return String.fromCharCode(code - 0xfee0);
  return c;
}

const isDigit = (c: string): boolean => c >= '0' && c <= '9';
const isLetter = (c: string): boolean => (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');

const CONSTANTS: ReadonlySet<string> = new Set(['pi', 'π']);

/** Reads the number at `i`: digits, one decimal point, an exponent only when digits follow. */
function readNumber(s: readonly string[], i: number): { tok: Token; end: number } {
  const start = i;
  while (isDigit(s[i] ?? '')) i++;
  if (s[i] === '.') {
    i++;
    while (isDigit(s[i] ?? '')) i++;
  }
  if (s[i] === '.') throw new ExprError('syntax', tr('소수점이 두 번 있습니다', 'Two decimal points'), i);
  // Exponent: only when digits follow, so "2e" stays a (bad) name rather than a half number.
  if ((s[i] === 'e' || s[i] === 'E') && (isDigit(s[i + 1] ?? '') || ((s[i + 1] === '+' || s[i + 1] === '-') && isDigit(s[i + 2] ?? '')))) {
    i += 2;
    while (isDigit(s[i] ?? '')) i++;
  }
  const text = s.slice(start, i).join('');
  const value = Number(text);
  if (!Number.isFinite(value) || Math.abs(value) > MAX_MAGNITUDE) throw new ExprError('overflow', MSG_TOO_LARGE, start);
  return { tok: { kind: 'num', text, pos: start, value }, end: i };
}

/** Whether token `t` ends a value, so that a value may follow it only through an operator. */
const endsValue = (t: Token | undefined): boolean =>
  t !== undefined && (t.kind === 'num' || t.kind === 'rparen' || t.kind === 'pi' || t.kind === 'deg');

/** Whether the first character at or after `i` that is not a space starts a value. */
function startsValue(s: readonly string[], i: number): boolean {
  while (s[i] === ' ') i++;
  const c = s[i] ?? '';
  return isDigit(c) || c === '.' || c === '(' || c === '[' || c === '√' || c === 'π' || isLetter(c);
}

/**
 * Reads the name (or π) at `i`: a constant, `deg`, or a function `isFunction` knows. `prev` is the
 * token before it: an "x" between two values is a multiplication sign, a lone one is not.
 */
function readName(s: readonly string[], i: number, isFunction: (name: string) => boolean, prev?: Token): { tok: Token; end: number } {
  const start = i;
  if (s[i] === 'π') i++;
  else while (isLetter(s[i] ?? '')) i++;
  const text = s.slice(start, i).join('');
  const lower = text.toLowerCase();
  if (CONSTANTS.has(lower)) return { tok: { kind: 'pi', text, pos: start }, end: i };
  if (lower === 'deg') return { tok: { kind: 'deg', text, pos: start }, end: i };
  if (isFunction(lower)) return { tok: { kind: 'name', text: lower, pos: start }, end: i };
  if (lower === 'x') {
    if (endsValue(prev) && startsValue(s, i))
      throw new ExprError('syntax', tr('곱하기는 * 또는 × 로 쓰세요', 'Write multiplication as * or ×'), start);
    throw new ExprError(
      'unknown-name',
      tr(
        `${text} 는 값이 아닙니다: 이 칸의 값을 숫자나 식으로 입력하세요 (예: 0.5, √2/2)`,
        `${text} is not a value: enter this field's value as a number or an expression (e.g. 0.5, √2/2)`,
      ),
      start,
    );
  }
  const shown = text.length > 12 ? `${text.slice(0, 12)}…` : text;
  throw new ExprError(
    'unknown-name',
    tr(
      `알 수 없는 이름: ${shown} (쓸 수 있는 것: sqrt, cos, sin, tan, acos, pi 등)`,
      `Unknown name: ${shown} (you can use sqrt, cos, sin, tan, acos, pi, …)`,
    ),
    start,
  );
}

/** The tokens of one operator or bracket character at `pos` (², ³ become ^2, ^3); null if none. */
function symbolTokens(c: string, pos: number): Token[] | null {
  switch (c) {
    case '+':
    case '-':
    case '*':
    case '/':
    case '^':
      return [{ kind: 'op', text: c, pos }];
    case '²':
    case '³':
      return [
        { kind: 'op', text: '^', pos },
        { kind: 'num', text: c, pos, value: c === '²' ? 2 : 3 },
      ];
    case '(':
    case '[':
      return [{ kind: 'lparen', text: '(', pos }];
    case ')':
    case ']':
      return [{ kind: 'rparen', text: ')', pos }];
    case '√':
      return [{ kind: 'sqrt', text: c, pos }];
    case '°':
      return [{ kind: 'deg', text: c, pos }];
    case ',':
      throw new ExprError(
        'syntax',
        tr(
          '쉼표는 쓸 수 없습니다: 소수점은 . 을 쓰고, 성분은 칸마다 따로 입력하세요',
          'No commas: write the decimal point as . and enter each component in its own field',
        ),
        pos,
      );
  }
  return null;
}

/** A character for a message: itself, or its code (U+0007) when it would not show (a control or format character). */
function shownChar(code: number): string {
  const c = String.fromCodePoint(code);
  if (!/[\p{C}\p{Z}]/u.test(c)) return c;
  const hex = code.toString(16).toUpperCase().padStart(4, '0');
  return tr(`보이지 않는 문자 U+${hex}`, `an invisible character U+${hex}`);
}

/** Cuts `src` into tokens, ending with an `end` token. */
export function tokenize(src: string, isFunction: (name: string) => boolean): Token[] {
  // UTF-16 code units, so positions match the input's indices; anything outside the BMP is an unknown char.
  const s = src.split('').map(normChar);
  const toks: Token[] = [];
  let i = 0;
  while (i < s.length) {
    const c = s[i];
    if (c === ' ') {
      i++;
      continue;
    }
    const read =
      isDigit(c) || (c === '.' && isDigit(s[i + 1] ?? ''))
        ? readNumber(s, i)
        : isLetter(c) || c === 'π'
          ? readName(s, i, isFunction, toks[toks.length - 1])
          : null;
    if (read) {
      toks.push(read.tok);
      i = read.end;
      continue;
    }
    if (c === '.') throw new ExprError('syntax', tr("'.' 뒤에 숫자가 있어야 합니다", "A digit must follow '.'"), i);
    const sym = symbolTokens(c, i);
    if (!sym) {
      const shown = shownChar(src.codePointAt(i) ?? 0xfffd);
      throw new ExprError('unknown-char', tr(`쓸 수 없는 문자: ${shown}`, `Character not allowed: ${shown}`), i);
    }
    toks.push(...sym);
    i++;
  }
  toks.push({ kind: 'end', text: '', pos: s.length });
  return toks;
}
