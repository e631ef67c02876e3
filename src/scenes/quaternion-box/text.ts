// What the `quaternion-box` scene says, as strings: the readout's captions and formulas (q or −q,
// the matrix M, p′) and the labels of the axis arrow and of p′. Pure: tested without a browser.
import { fmtDeg, fmtShort, texMatrix } from '../kit/format';
import type { QuaternionBoxModel, QuaternionBoxState } from './logic';

export interface ReadoutLine {
  readonly caption: string;
  readonly tex: string;
}

const short = (x: number, d = 3): string => fmtShort(x, d);
const list = (v: readonly number[], sep: string) => v.map((x) => short(x)).join(sep);

/** The quaternion's line: its caption (how q or −q is made) and its components. */
function quatLine(m: QuaternionBoxModel, { angle, negate }: QuaternionBoxState): ReadoutLine {
  const q = m.shown;
  const tex = `${negate ? '-q' : 'q'} = (w, x, y, z) = (${list([q.w, q.x, q.y, q.z], ',\\ ')})`;
  const phi = negate ? `φ = ${angle < 0 ? '−2π' : '2π'} − θ` : '';
  const caption = negate
    ? `−q = (cos φ/2, sin φ/2·(−r̂)), ${phi}: 축 −r̂ 으로 ${fmtDeg(m.negAngle, 0)}, 같은 회전`
    : `q = (cos θ/2, sin θ/2·r̂), θ/2 = ${fmtDeg(angle / 2)}, r̂ = (${list(m.rHat, ', ')})`;
  return { caption, tex };
}

/** The readout's three lines: q (or −q), the matrix M, and p′. */
export function boxLines(m: QuaternionBoxModel, s: QuaternionBoxState): readonly ReadoutLine[] {
  const name = s.negate ? '(-q)' : 'q';
  return [
    quatLine(m, s),
    {
      caption: s.negate
        ? `R(−q) = R(q): 최대 차이 ${short(m.negateDifference)} (모든 항이 2차식)`
        : 'M = setOrientationAndPos(q, (0, 3, 0)) = [R_q | 위치]',
      tex: `M = ${texMatrix(m.m, 4, 3)}`,
    },
    { caption: 'p = (2.5, 2.5, 0): 박스와 함께 돎', tex: `p' = ${name}\\,p\\,${name}^{-1} = (${list(m.pRot, ',\\ ')})` },
  ];
}

/** The labels: the axis arrow (r̂ and θ, or −r̂ and φ for −q) and p′ (turned by q, or by −q). */
export function boxLabels(
  m: QuaternionBoxModel,
  { angle, negate }: QuaternionBoxState,
): { readonly axis: string; readonly turned: string } {
  return negate
    ? { axis: `−r̂, ${fmtDeg(m.negAngle, 0)}`, turned: 'p′ = (−q) p (−q)⁻¹' }
    : { axis: `r̂, ${fmtDeg(angle, 0)}`, turned: 'p′ = q p q⁻¹' };
}
