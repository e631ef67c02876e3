// What the `complex-plane` readouts say, as strings: the product's line of the "곱셈 = 회전" view
// and the lines and note of the "slerp 구성" view. Pure, tested without a browser; every number
// comes from logic.ts (src/math); the digits shown are the ones the equations need.
import { fmt, operand, texAngle } from '../kit/format';
import type { Complex } from '../../math';
import type { ComplexModel } from './logic';

/** "0.766 + 0.643i" (d decimals; no "−0.000"). */
export const cx = (z: Complex, d = 3): string =>
  `${fmt(z.re, d)} ${z.im < 0 && fmt(z.im, d) !== fmt(0, d) ? '−' : '+'} ${fmt(Math.abs(z.im), d)}i`;

/** The "곱셈" view's lines: the product, its length and arg in (−180°, 180°], the dot product. */
export function multiplyLines(m: ComplexModel, theta: number, phi: number): [caption: string, tex: string][] {
  const [a, b] = [m.z1.re, m.z1.im];
  const [c, d] = [m.z2.re, m.z2.im];
  return [
    [
      '곱셈 (a + bi)(c + di) = (ac − bd) + (bc + ad)i',
      `z_1 z_2 = (${fmt(a * c - b * d, 3)}) + (${fmt(b * c + a * d, 3)})i = e^{i(${texAngle(theta)} + ${operand(texAngle(phi))})}`,
    ],
    ['', `|z_1 z_2| = ${fmt(m.prodAbs, 3)},\\quad \\arg(z_1z_2) = ${texAngle(m.prodAngle)}`],
    ['내적은 스칼라 (곱셈이 아님)', `z_1 \\cdot z_2 = ac + bd = ${fmt(m.dot12, 3)}`],
  ];
}

/**
 * cos α with the digits it takes for acos of the number shown to give the α shown (two decimals):
 * at α = 179°, cos α = −0.99985 is "−0.99985", not "−1.000" (whose acos is 180°).
 */
export function cosText(cosAlpha: number, alphaDeg: number): string {
  const shown = texAngle(alphaDeg);
  for (let d = 3; d <= 10; d++) {
    const c = Number(cosAlpha.toFixed(d));
    if (texAngle((Math.acos(Math.max(-1, Math.min(1, c))) * 180) / Math.PI) === shown) return fmt(cosAlpha, d);
  }
  return fmt(cosAlpha, 10);
}

/** The "slerp 구성" view: α, the axis q₁′ ⟂ q₀ (by convention i·q₀ where the formula is 0/0), q_t, and the note. */
export function slerpText(m: ComplexModel): { lines: [caption: string, tex: string][]; note: string } {
  const q1p = m.same
    ? ['q₀ 에 직각인 축: α = 0 이라 식이 0/0, 약속으로 q₀ 를 +90° 돌린 i·q₀', `q_1' = i\\,q_0 = ${cx(m.q1p)}`]
    : m.opposite
      ? ['q₀ 에 직각인 축: α = 180° 이면 (q₁ − cos α q₀)/sin α = 0/0, 약속으로 i·q₀ (+90°)', `q_1' = i\\,q_0 = ${cx(m.q1p)}`]
      : ['q₀ 에 직각인 축 (q₀ 를 ±90° 돌린 것)', `q_1' = \\frac{q_1 - \\cos\\alpha\\, q_0}{\\sin\\alpha} = ${cx(m.q1p)}`];
  const lines: [string, string][] = [
    [
      'α: 두 복소수 사이 각 (내적)',
      `\\alpha = \\operatorname{acos}(q_0 \\cdot q_1) = \\operatorname{acos}(${cosText(m.cosAlpha, m.alpha)}) = ${texAngle(m.alpha)}`,
    ],
    q1p as [string, string],
    ['', `q_t = \\cos(t\\alpha)q_0 + \\sin(t\\alpha)q_1' = ${cx(m.qt)}`],
  ];
  const note = m.same
    ? 'α = 0: sin α 로 나눌 수 없어 q₁′ 는 q₀ 를 +90° 돌린 것으로 정합니다. q_t 는 q₀ 에 머뭅니다.'
    : m.opposite
      ? 'α = 180°: q₁′ 는 약속으로 i·q₀, slerp 는 반시계 방향으로 돕니다. 현이 원점을 지나 정규화한 lerp 는 t = 0.5 에서 정의되지 않습니다 (그래프가 튐).'
      : 'q_t 는 원 위를 일정한 속도로 갑니다 (그래프의 직선). 정규화한 lerp(회색)는 가운데서 빠릅니다. α 가 작으면 sin α 로 나누기가 불안정.';
  return { lines, note };
}
