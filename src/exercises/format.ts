// Number formatting for the worked solutions (KaTeX source): exact forms such as 2/3 or √2/2 when
// a value is one, otherwise a short decimal.
import type { Quat, Vec3 } from '../math';

const RADICANDS = [1, 2, 3, 5, 6, 7, 10, 11, 13, 14, 15, 17, 19, 21, 22, 23, 26, 29, 30];
const MAX_DEN = 50;
const MAX_NUM = 99;

/** x = sign · p·√k / q with small integers, when it is one (to 1e-10); null otherwise. */
export function exactForm(x: number): { p: number; k: number; q: number } | null {
  if (!Number.isFinite(x)) return null;
  if (x === 0) return { p: 0, k: 1, q: 1 };
  for (const k of RADICANDS) {
    const r = x / Math.sqrt(k);
    for (let q = 1; q <= MAX_DEN; q++) {
      const p = Math.round(r * q);
      if (p !== 0 && Math.abs(p) <= MAX_NUM && Math.abs(r * q - p) < 1e-10 * q * Math.max(1, Math.abs(r))) return { p, k, q };
    }
  }
  return null;
}

/** A decimal with at most `digits` places, trailing zeros trimmed, no "-0". */
export function decimal(x: number, digits = 4): string {
  let s = x.toFixed(digits);
  if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  if (s === '-0') s = '0';
  return s;
}

/** KaTeX source for x: the exact form if there is one, else a decimal. */
export function tex(x: number): string {
  const e = exactForm(x);
  if (!e) return decimal(x);
  const sign = e.p < 0 ? '-' : '';
  const a = Math.abs(e.p);
  if (e.k === 1) return e.q === 1 ? `${sign}${a}` : `${sign}\\tfrac{${a}}{${e.q}}`;
  const num = `${a === 1 ? '' : a}\\sqrt{${e.k}}`;
  return e.q === 1 ? `${sign}${num}` : `${sign}\\tfrac{${num}}{${e.q}}`;
}

/** "(a, b, c)" in KaTeX. */
export function texTuple(values: readonly number[], f: (x: number) => string = tex): string {
  return `\\left(${values.map(f).join(',\\ ')}\\right)`;
}

/**
 * "= exact ≈ decimals" for a value with an exact form (the "≈" part only when it adds something),
 * "≈ decimals" for one without: the relation sign is part of the result, so it is never "=" for a
 * rounded number.
 */
export function eq(x: number): string {
  if (!exactForm(x)) return `\\approx ${decimal(x, 4)}`;
  const t = tex(x);
  const d = decimal(x, 4);
  return t === d ? `= ${t}` : `= ${t} \\approx ${d}`;
}

/** `eq` for a tuple. */
export function eqTuple(values: readonly number[]): string {
  const dec = texTuple(values, (x) => decimal(x, 3));
  if (!values.every((x) => exactForm(x))) return `\\approx ${texTuple(values, (x) => decimal(x, 4))}`;
  const exact = texTuple(values);
  return exact === dec ? `= ${exact}` : `= ${exact} \\approx ${dec}`;
}

export const quatValues = (q: Quat): number[] => [q.w, q.x, q.y, q.z];
export const eqQuat = (q: Quat): string => eqTuple(quatValues(q));
export const eqVec = (v: Vec3): string => eqTuple(v);

/** A linear combination "a\,p + b\,v − c\,(v×p)" with the signs folded in. */
export function texLinear(terms: readonly (readonly [number, string])[]): string {
  let out = '';
  for (const [c, sym] of terms) {
    const t = tex(Math.abs(c));
    const coef = t === '1' ? '' : `${t}\\,`;
    if (out === '') out = `${c < 0 ? '-' : ''}${coef}${sym}`;
    else out += ` ${c < 0 ? '-' : '+'} ${coef}${sym}`;
  }
  return out || '0';
}

/** Plain-text tuple for prompts and labels: "(1, 0, −1)". */
export function plainTuple(values: readonly number[]): string {
  return `(${values.map((x) => decimal(x).replace('-', '−')).join(', ')})`;
}

/** KaTeX tuple of plain numbers (for the given data, not computed values): "(1, 0, -1)". */
export function texInts(values: readonly number[]): string {
  return `(${values.map((x) => decimal(x)).join(', ')})`;
}
