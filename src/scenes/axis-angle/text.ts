// What the `axis-angle` readout says, as strings (KaTeX, and prose with inline KaTeX): Rodrigues' three terms
// with numbers, θ with a and b, and a note for degenerate cases. Pure: tested without a browser.
import { fmt, fmtShort } from '../kit/format';
import type { Vec3 } from '../../math';
import type { AxisAngleModel } from './logic';
import { tr } from '../../i18n/text';

/** One readout line: a caption (prose, `$…$` inline TeX) and a KaTeX formula. */
export interface ReadoutLine {
  readonly caption: string;
  readonly tex: string;
}

export interface AxisAngleText {
  /** Rodrigues' terms, the result p′ on a line of its own (never cut off), then a and b (null: hidden). */
  readonly lines: readonly [ReadoutLine, ReadoutLine | null, ReadoutLine | null];
  readonly note: string;
}

/** The caption of a zero axis: nothing turns, and there is no formula to fill in. */
export const NO_AXIS = tr('회전 없음 (축이 정의되지 않음)', 'No rotation (the axis is undefined)');
// One line each at the panel's 16 px (the formula under the first names R).
const RODRIGUES = '$\\cos\\theta\\,p + (1 - \\cos\\theta)(p \\cdot \\hat r)\\,\\hat r + \\sin\\theta\\,(\\hat r \\times p)$';
const PARTS = tr(
  '$a = (p \\cdot \\hat r)\\,\\hat r$ 는 그대로, $b = p - a$ 는 $\\theta$ 회전',
  '$a = (p \\cdot \\hat r)\\,\\hat r$ stays, $b = p - a$ turns by $\\theta$',
);

/** Decimals of the scene's numbers (readout, labels and description alike). */
export const DIGITS = 2;

const short = (x: number, d = DIGITS): string => fmtShort(x, d);
const col = (v: Vec3, d = DIGITS) => `\\begin{bmatrix}${v.map((x) => short(x, d)).join('\\\\')}\\end{bmatrix}`;
const sign = (x: number) => (fmt(x, DIGITS).startsWith('−') ? '−' : '+');
const tuple = (v: Vec3, d = DIGITS) => `(${v.map((x) => short(x, d)).join(',\\,')})`;

export function axisAngleText(m: AxisAngleModel, thetaDeg: number): AxisAngleText {
  if (m.zeroAxis) return { lines: [{ caption: NO_AXIS, tex: `p' = p = ${tuple(m.p)}` }, null, null], note: m.note };
  const coef2 = (1 - m.cos) * m.pDotR;
  // Two rows each for the terms and for a, b: on one row they do not fit the panel at a size read from the back row.
  const terms = `${short(m.cos)}${col(m.p)} ${sign(coef2)} ${short(Math.abs(coef2))}${col(m.r)} \\\\ &${sign(m.sin)} ${short(Math.abs(m.sin))}${col(m.rxp)}`;
  return {
    lines: [
      { caption: RODRIGUES, tex: `\\begin{aligned} R = {} & ${terms} \\end{aligned}` },
      { caption: '', tex: `\\theta = ${fmt(thetaDeg, 0)}^\\circ:\\quad p' = ${tuple(m.pRot)}` },
      { caption: PARTS, tex: `\\begin{aligned} a &= ${tuple(m.a)} \\\\ b &= ${tuple(m.b)} \\end{aligned}` },
    ],
    note: m.note,
  };
}
