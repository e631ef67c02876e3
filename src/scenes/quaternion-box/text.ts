// What the `quaternion-box` scene says, as strings: the readout's captions and formulas (q or −q,
// the matrix M, p′) and the labels of the axis arrow and of p′. Pure: tested without a browser.
import { fmtAngle, fmtShort, texAngle, texMatrix } from '../kit/format';
import { BOX_POSITION, type QuaternionBoxModel, type QuaternionBoxState } from './logic';
import { tr } from '../../i18n/text';

export interface BoxLabels {
  readonly axis: string;
  readonly turned: string;
  /** False where p′ = p: one label for both. */
  readonly p: boolean;
}

export interface ReadoutLine {
  readonly caption: string;
  readonly tex: string;
}

/** The caption of a zero axis: no rotation (q is the identity). */
export const noAxis = (): string => tr('회전 없음 (축이 정의되지 않음)', 'No rotation (the axis is undefined)');
/** Closer than this (world units), p and p′ share one label. */
const SAME_SPOT = 0.15;

/** Decimals of the scene's numbers (components, M, p′); angles as fmtAngle, in labels and readout alike. */
export const DIGITS = 3;

const short = (x: number, d = DIGITS): string => fmtShort(x, d);
const list = (v: readonly number[], sep: string) => v.map((x) => short(x)).join(sep);

/** The quaternion's line: its caption (how q or −q is made) and its components. */
function quatLine(m: QuaternionBoxModel, { angle, negate }: QuaternionBoxState): ReadoutLine {
  const q = m.shown;
  const tex = `${negate ? '-q' : 'q'} = (w, x, y, z) = (${list([q.w, q.x, q.y, q.z], ',\\ ')})`;
  if (m.zeroAxis) {
    const caption = negate
      ? tr(`${noAxis()}: $-q = -1$ 도 항등과 같은 회전`, `${noAxis()}: $-q = -1$ is the same rotation as the identity`)
      : tr(`${noAxis()}: 항등 사원수 $q = 1$`, `${noAxis()}: the identity quaternion $q = 1$`);
    return { caption, tex };
  }
  const phi = negate ? `\\phi = ${angle < 0 ? '-2\\pi' : '2\\pi'} - \\theta` : '';
  const caption = negate
    ? `$-q = (\\cos\\frac{\\phi}{2}, \\sin\\frac{\\phi}{2}\\,(-\\hat r))$, $${phi}$: ` +
      tr(`축 $-\\hat r$ 으로 ${fmtAngle(m.negAngle)}, 같은 회전`, `${fmtAngle(m.negAngle)} about $-\\hat r$, the same rotation`)
    : `$q = (\\cos\\frac{\\theta}{2}, \\sin\\frac{\\theta}{2}\\,\\hat r)$, $\\frac{\\theta}{2} = ${texAngle(angle / 2)}$, $\\hat r = (${list(m.rHat, ',\\ ')})$`;
  return { caption, tex };
}

/** The readout's three lines: q (or −q), the matrix M, and p′. */
export function boxLines(m: QuaternionBoxModel, s: QuaternionBoxState): readonly ReadoutLine[] {
  const name = s.negate ? '(-q)' : 'q';
  return [
    quatLine(m, s),
    {
      caption: s.negate
        ? tr(
            `$R(-q) = R(q)$: 최대 차이 ${short(m.negateDifference)} (모든 항이 2차식)`,
            `$R(-q) = R(q)$: largest difference ${short(m.negateDifference)} (every entry is quadratic in q)`,
          )
        : `$M =$ setOrientationAndPos($q$, $(${list(BOX_POSITION, ',\\ ')})$) $= [R_q \\mid \\text{${tr('위치', 'position')}}]$`,
      tex: `M = ${texMatrix(m.m, 4, DIGITS)}`,
    },
    {
      caption: `$p = (${list(m.p, ',\\ ')})$: ${tr('박스와 함께 돎', 'turns with the box')}`,
      tex: `p' = ${name}\\,p\\,${name}^{-1} = (${list(m.pRot, ',\\ ')})`,
    },
  ];
}

/**
 * The labels: the axis arrow (r̂ and θ, or −r̂ and φ for −q) and p′ (turned by q, or by −q);
 * where p′ = p (θ = 0 or 360°, a zero axis) p′'s label says so and p's is not shown (`p` false).
 */
export function boxLabels(m: QuaternionBoxModel, { angle, negate }: QuaternionBoxState): BoxLabels {
  const axis = negate ? `−r̂, ${fmtAngle(m.negAngle)}` : `r̂, ${fmtAngle(angle)}`;
  const turned = negate ? 'p′ = (−q) p (−q)⁻¹' : 'p′ = q p q⁻¹';
  const [x, y, z] = m.pRot;
  const p = Math.hypot(x - m.p[0], y - m.p[1], z - m.p[2]) >= SAME_SPOT;
  return { axis, turned: p ? turned : `${turned} = p`, p };
}
