// Number formatting for readouts: fixed digits, no "-0.000", never "NaN" on screen, and one minus
// sign everywhere: U+2212 (−), in plain text and in TeX alike (KaTeX draws "−" exactly as "-").
import type { Quat, Vec3 } from '../../math';

/** `x` with `digits` decimals and a true minus sign; −0 shows as 0 and a non-finite value as "—". */
export function fmt(x: number, digits = 3): string {
  if (!Number.isFinite(x)) return '—';
  const s = x.toFixed(digits);
  return /^-0\.?0*$/.test(s) ? s.slice(1) : s.replace('-', '−');
}

/** Up to `digits` decimals without trailing zeros (0.500 → 0.5, 1.000 → 1); same guarantees as fmt. */
export function fmtShort(x: number, digits = 3): string {
  const s = fmt(x, digits);
  return s.includes('.') ? s.replace(/\.?0+$/, '') : s;
}

/** Degrees with one decimal and a degree sign. */
export const fmtDeg = (deg: number, digits = 1): string => `${fmt(deg, digits)}°`;

/** "(x, y, z)". */
export const fmtVec = (v: Vec3 | readonly number[], digits = 3): string => `(${v.map((c) => fmt(c, digits)).join(', ')})`;

/** "(w, x, y, z)". */
export const fmtQuat = (q: Quat, digits = 3): string => `(${[q.w, q.x, q.y, q.z].map((c) => fmt(c, digits)).join(', ')})`;

/** A row-major n×n matrix as a KaTeX bmatrix. */
export function texMatrix(m: readonly number[], n: number, digits = 3): string {
  const rows: string[] = [];
  for (let r = 0; r < n; r++) rows.push(Array.from({ length: n }, (_, c) => fmt(m[r * n + c], digits)).join(' & '));
  return `\\begin{bmatrix} ${rows.join(' \\\\ ')} \\end{bmatrix}`;
}
/** An angle in degrees for labels: "30°", "22.5°", "33.75°" (at most two decimals, no trailing zeros; never "-0°"). */
export function fmtAngle(deg: number): string {
  if (!Number.isFinite(deg)) return '—';
  const d = Math.round(deg * 100) / 100;
  const s = String(d === 0 ? 0 : d).replace('-', '−');
  return `${s}°`;
}

/** The same for TeX: "30^\circ". */
export const texAngle = (deg: number): string => fmtAngle(deg).replace('°', '^\\circ');

/** A formatted number written after an operator: a negative one in parentheses ("30° + (−90°)", never "+ −90°"). */
export const operand = (s: string): string => (s.startsWith('−') ? `(${s})` : s);

/** Superscript digits and minus, for a power of ten written in text. */
export const SUPERSCRIPT: Readonly<Record<string, string>> = {
  '-': '⁻',
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
};

/** Small numbers in scientific notation (1.7×10⁻⁶; `tex`: 1.7 \times 10^{-6}), from 10⁻³ up with three decimals, exact zeros as 0. */
export function fmtSci(x: number, tex = false): string {
  if (x === 0 || !Number.isFinite(x)) return fmt(x, 0);
  if (Math.abs(x) >= 1e-3) return fmt(x, 3);
  const [m, e] = x.toExponential(1).split('e');
  const exp = String(Number(e));
  const mantissa = m.replace('-', '−');
  return tex ? `${mantissa} \\times 10^{${exp}}` : `${mantissa}×10${[...exp].map((c) => SUPERSCRIPT[c] ?? c).join('')}`;
}
