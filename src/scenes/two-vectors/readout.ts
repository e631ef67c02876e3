// The `two-vectors` readout: the chosen formula with live numbers (basic: r̂ and θ = acos(v1·v2);
// stable: q = (s/2, r/s); robust: quat.fromUnitVectors), q and |q| − 1, how far q v1 q⁻¹ lands
// from v2 for all three formulas, and a note for the special cases.
import { texLines } from '../kit/tex';
import { fmt, fmtShort } from '../kit/format';
import type { TwoVectorsFormula, TwoVectorsModel } from './logic';

const short = (x: number, d = 3): string => fmtShort(x, d);
const SUP: Record<string, string> = {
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

/** Tiny errors in scientific notation (2.2×10⁻¹⁶), exact zeros as 0; `tex` for KaTeX. */
function sci(x: number, tex = false): string {
  if (x === 0 || !Number.isFinite(x)) return fmt(x, 0);
  if (Math.abs(x) >= 1e-3) return fmt(x, 3);
  const [m, e] = x.toExponential(1).split('e');
  const exp = String(Number(e));
  return tex ? `${m} \\times 10^{${exp}}` : `${m}×10${[...exp].map((c) => SUP[c] ?? c).join('')}`;
}

/** For KaTeX: a tuple whose tiny non-zero entries show in scientific notation instead of as 0. */
const tuple = (v: readonly number[], d = 3) =>
  `(${v.map((x) => (x !== 0 && Math.abs(x) < 0.5 * 10 ** -d ? sci(x, true) : short(x, d))).join(',\\ ')})`;

/** v1·v2 with enough digits to see how close to ±1 it is. */
const dotText = (d: number): string => (1 - Math.abs(d) < 1e-3 ? d.toFixed(12).replace(/\.?0+$/, '') : fmt(d, 4));

/** Each formula's caption and its line of numbers. */
const FORMULA_LINES: Readonly<Record<TwoVectorsFormula, { caption: string; tex(m: TwoVectorsModel): string }>> = {
  basic: {
    caption: 'basic (슬라이드, r 정규화): r̂ = (v₁ × v₂)/|v₁ × v₂|, θ = arccos(v₁·v₂), q = (cos θ/2, sin θ/2·r̂)',
    tex: (m) => `v_1\\cdot v_2 = ${dotText(m.dot)},\\ \\hat r = ${tuple(m.rHat)},\\ \\theta = ${short(m.thetaDeg, 4)}^\\circ`,
  },
  stable: {
    caption: 'stable (Special cases, 정정): s = √(2(1 + v₁·v₂)), q = (s/2, r/s), r = v₁ × v₂ (정규화 안 함)',
    tex: (m) => `v_1\\cdot v_2 = ${dotText(m.dot)},\\ s = ${m.s < 1e-3 ? sci(m.s, true) : short(m.s, 4)}`,
  },
  robust: {
    caption: 'robust: quat.fromUnitVectors (cos θ/2 = |v₁ + v₂|/2, sin θ/2 = |v₁ − v₂|/2, 반대 방향이면 직각 축)',
    tex: (m) => `v_1\\cdot v_2 = ${dotText(m.dot)},\\ \\text{축} = ${tuple(m.qAxis)}`,
  },
};

/** The readout in `parent`; returns the function that shows model `m` computed by formula `f`. */
export function twoVectorsReadout(parent: HTMLElement): (m: TwoVectorsModel, f: TwoVectorsFormula) => void {
  const lines = texLines(parent, 2);
  const check = Object.assign(document.createElement('p'), { className: 'readout-caption' });
  lines.note.before(check);
  lines.note.setAttribute('role', 'status');
  for (const el of parent.querySelectorAll<HTMLElement>('.readout-tex')) el.style.fontSize = '0.9em';
  return (m, f) => {
    const q = m.q;
    lines.line(0, FORMULA_LINES[f].caption, FORMULA_LINES[f].tex(m));
    lines.line(1, '', `q = ${tuple([q.w, q.x, q.y, q.z], 4)},\\quad |q| - 1 = ${sci(m.chosen.normError, true)}`);
    const r = m.results;
    check.textContent = `|q v₁ q⁻¹ − v₂|: basic ${sci(r.basic.error)} · stable ${sci(r.stable.error)} · robust ${sci(r.robust.error)}`;
    lines.note.textContent = m.note;
    lines.note.hidden = !m.note;
  };
}
