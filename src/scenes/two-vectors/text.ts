// What the `two-vectors` readout says, as strings: the chosen formula with live numbers (basic: r̂
// and θ = acos(v1·v2); stable: q = (s/2, r/s); robust: quat.fromUnitVectors), q and |q| − 1, how
// far q v1 q⁻¹ lands from v2 for all three formulas, and a note for the special cases. Pure.
import { fmt, fmtSci, fmtShort } from '../kit/format';
import type { TwoVectorsFormula, TwoVectorsModel } from './logic';
import { tr } from '../../i18n/text';

export interface ReadoutLine {
  readonly caption: string;
  readonly tex: string;
}

export interface TwoVectorsText {
  /** The formula's line, then q. */
  readonly lines: readonly [ReadoutLine, ReadoutLine];
  /** |q v₁ q⁻¹ − v₂| for the three formulas ('' when there is nothing to land on). */
  readonly check: string;
  readonly note: string;
}

const short = (x: number, d = 3): string => fmtShort(x, d);
/** For KaTeX: a tuple whose tiny non-zero entries show in scientific notation instead of as 0. */
const tuple = (v: readonly number[], d = 3) =>
  `(${v.map((x) => (x !== 0 && Math.abs(x) < 0.5 * 10 ** -d ? fmtSci(x, true) : short(x, d))).join(',\\ ')})`;

/** v1·v2 with enough digits to see how close to ±1 it is. */
const dotText = (d: number): string => (1 - Math.abs(d) < 1e-3 ? d.toFixed(12).replace(/\.?0+$/, '') : fmt(d, 4));

/** Each formula's caption and its line of numbers. */
const FORMULA_LINES: Readonly<Record<TwoVectorsFormula, { caption: string; tex(m: TwoVectorsModel): string }>> = {
  basic: {
    caption:
      tr('basic (슬라이드, $r$ 정규화)', 'basic (the slide, $r$ normalized)') +
      ': $\\hat r = \\frac{v_1 \\times v_2}{|v_1 \\times v_2|}$, $\\theta = \\arccos(v_1 \\cdot v_2)$, $q = (\\cos(\\theta/2), \\sin(\\theta/2)\\,\\hat r)$',
    // r̂ = r/|r| has no value when r = v₁ × v₂ = 0 (parallel or opposite): 0/0, not (0, 0, 0).
    tex: (m) =>
      `v_1\\cdot v_2 = ${dotText(m.dot)},\\ \\hat r = ${m.crossLength === 0 ? '\\mathbf 0/0' : tuple(m.rHat)},\\ \\theta = ${short(m.thetaDeg, 4)}^\\circ`,
  },
  stable: {
    caption: tr(
      'stable (Special cases, 정정): $s = \\sqrt{2(1 + v_1 \\cdot v_2)}$, $q = (s/2, r/s)$, $r = v_1 \\times v_2$ (정규화 안 함)',
      'stable (Special cases, corrected): $s = \\sqrt{2(1 + v_1 \\cdot v_2)}$, $q = (s/2, r/s)$, $r = v_1 \\times v_2$ (not normalized)',
    ),
    tex: (m) => `v_1\\cdot v_2 = ${dotText(m.dot)},\\ s = ${m.s < 1e-3 ? fmtSci(m.s, true) : short(m.s, 4)}`,
  },
  robust: {
    caption: tr(
      'robust: quat.fromUnitVectors ($\\cos(\\theta/2) = |v_1 + v_2|/2$, $\\sin(\\theta/2) = |v_1 - v_2|/2$, 반대 방향이면 직각 축)',
      'robust: quat.fromUnitVectors ($\\cos(\\theta/2) = |v_1 + v_2|/2$, $\\sin(\\theta/2) = |v_1 - v_2|/2$, a perpendicular axis when opposite)',
    ),
    tex: (m) => `v_1\\cdot v_2 = ${dotText(m.dot)},\\ \\text{${tr('축', 'axis')}} = ${tuple(m.qAxis)}`,
  },
};

/** The readout for model `m` computed by formula `f`. */
export function twoVectorsText(m: TwoVectorsModel, f: TwoVectorsFormula): TwoVectorsText {
  const q = m.q;
  // Two rows: on one, the quaternion and its norm error do not fit the panel at a size read from the back row.
  const qLine = {
    caption: '',
    tex: `\\begin{aligned} q &= ${tuple([q.w, q.x, q.y, q.z], 4)} \\\\ |q| - 1 &= ${fmtSci(m.chosen.normError, true)} \\end{aligned}`,
  };
  if (m.case === 'zero') {
    // Which inputs have no direction (zero length).
    const zero = [m.u1, m.u2].map((u) => u.every((c) => c === 0));
    const names = ['v_1', 'v_2'].filter((_, i) => zero[i]).join(', ');
    const tex = `${['|v_1|', '|v_2|'].filter((_, i) => zero[i]).join(' = ')} = 0`;
    const caption = tr(
      `회전 없음 ($${names}$ 의 방향이 정의되지 않음)`,
      `No rotation ($${names}$ ${zero[0] && zero[1] ? 'have' : 'has'} no direction)`,
    );
    return { lines: [{ caption, tex }, qLine], check: '', note: m.note };
  }
  const r = m.results;
  return {
    lines: [{ caption: FORMULA_LINES[f].caption, tex: FORMULA_LINES[f].tex(m) }, qLine],
    check: `$|q v_1 q^{-1} - v_2|$: basic $${fmtSci(r.basic.error, true)}$ · stable $${fmtSci(r.stable.error, true)}$ · robust $${fmtSci(r.robust.error, true)}$`,
    note: m.note,
  };
}
