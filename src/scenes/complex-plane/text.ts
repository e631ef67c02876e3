// What the `complex-plane` readouts say, as strings: the product's line of the "곱셈 = 회전" view
// and the lines and note of the "slerp 구성" view. Pure, tested without a browser; every number
// comes from logic.ts (src/math); the digits shown are the ones the equations need.
import { fmt, operand, texAngle } from '../kit/format';
import type { Complex } from '../../math';
import type { ComplexModel } from './logic';
import { tr } from '../../i18n/text';

/** Decimals of every complex number the scene shows: its labels and readouts alike. */
export const DIGITS = 3;

/** "0.766 + 0.643i" (d decimals; no "−0.000"). */
export const cx = (z: Complex, d = DIGITS): string =>
  `${fmt(z.re, d)} ${z.im < 0 && fmt(z.im, d) !== fmt(0, d) ? '−' : '+'} ${fmt(Math.abs(z.im), d)}i`;

/** The "곱셈" view's lines: the product, its length and arg in (−180°, 180°], the dot product. */
export function multiplyLines(m: ComplexModel, theta: number, phi: number): [caption: string, tex: string][] {
  const [a, b] = [m.z1.re, m.z1.im];
  const [c, d] = [m.z2.re, m.z2.im];
  return [
    [
      tr('곱셈 $(a + bi)(c + di) = (ac - bd) + (bc + ad)i$', 'Product $(a + bi)(c + di) = (ac - bd) + (bc + ad)i$'),
      `z_1 z_2 = (${fmt(a * c - b * d, DIGITS)}) + (${fmt(b * c + a * d, DIGITS)})i = e^{i(${texAngle(theta)} + ${operand(texAngle(phi))})}`,
    ],
    ['', `|z_1 z_2| = ${fmt(m.prodAbs, DIGITS)},\\quad \\arg(z_1z_2) = ${texAngle(m.prodAngle)}`],
    [
      tr('내적은 스칼라 (곱셈이 아님)', 'The dot product is a scalar (not the product)'),
      `z_1 \\cdot z_2 = ac + bd = ${fmt(m.dot12, DIGITS)}`,
    ],
  ];
}

/**
 * cos α with the digits it takes for acos of the number shown to give the α shown (two decimals):
 * at α = 179°, cos α = −0.99985 is "−0.99985", not "−1.000" (whose acos is 180°).
 */
export function cosText(cosAlpha: number, alphaDeg: number): string {
  const shown = texAngle(alphaDeg);
  for (let d = DIGITS; d <= 10; d++) {
    const c = Number(cosAlpha.toFixed(d));
    if (texAngle((Math.acos(Math.max(-1, Math.min(1, c))) * 180) / Math.PI) === shown) return fmt(cosAlpha, d);
  }
  return fmt(cosAlpha, 10);
}

/** The "slerp 구성" view: α, the axis q₁′ ⟂ q₀ (by convention i·q₀ where the formula is 0/0), q_t, and the note. */
export function slerpText(m: ComplexModel): { lines: [caption: string, tex: string][]; note: string } {
  const q1p = m.same
    ? [
        tr(
          '$q_0$ 에 직각인 축: $\\alpha = 0$ 이라 식이 $0/0$, 약속으로 $q_0$ 를 $+90^\\circ$ 돌린 $i\\,q_0$',
          'Axis perpendicular to $q_0$: $\\alpha = 0$ makes the formula $0/0$; by convention $i\\,q_0$, $q_0$ turned by $+90^\\circ$',
        ),
        `q_1' = i\\,q_0 = ${cx(m.q1p)}`,
      ]
    : m.opposite
      ? [
          tr(
            '$q_0$ 에 직각인 축: $\\alpha = 180^\\circ$ 이면 $(q_1 - \\cos\\alpha\\, q_0)/\\sin\\alpha = 0/0$, 약속으로 $i\\,q_0$ $(+90^\\circ)$',
            'Axis perpendicular to $q_0$: at $\\alpha = 180^\\circ$, $(q_1 - \\cos\\alpha\\, q_0)/\\sin\\alpha = 0/0$; by convention $i\\,q_0$ $(+90^\\circ)$',
          ),
          `q_1' = i\\,q_0 = ${cx(m.q1p)}`,
        ]
      : [
          tr('$q_0$ 에 직각인 축 ($q_0$ 를 $\\pm 90^\\circ$ 돌린 것)', 'Axis perpendicular to $q_0$ ($q_0$ turned by $\\pm 90^\\circ$)'),
          `q_1' = \\frac{q_1 - \\cos\\alpha\\, q_0}{\\sin\\alpha} = ${cx(m.q1p)}`,
        ];
  const lines: [string, string][] = [
    [
      tr('$\\alpha$: 두 복소수 사이 각 (내적)', '$\\alpha$: the angle between the two complex numbers (dot product)'),
      `\\alpha = \\operatorname{acos}(q_0 \\cdot q_1) = \\operatorname{acos}(${cosText(m.cosAlpha, m.alpha)}) = ${texAngle(m.alpha)}`,
    ],
    q1p as [string, string],
    ['', `q_t = \\cos(t\\alpha)q_0 + \\sin(t\\alpha)q_1' = ${cx(m.qt)}`],
  ];
  const note = m.same
    ? tr(
        "$\\alpha = 0$: $\\sin\\alpha$ 로 나눌 수 없어 $q_1'$ 는 $q_0$ 를 $+90^\\circ$ 돌린 것으로 정합니다. $q_t$ 는 $q_0$ 에 머뭅니다.",
        "$\\alpha = 0$: we cannot divide by $\\sin\\alpha$, so $q_1'$ is taken as $q_0$ turned by $+90^\\circ$. $q_t$ stays at $q_0$.",
      )
    : m.opposite
      ? tr(
          "$\\alpha = 180^\\circ$: $q_1'$ 는 약속으로 $i\\,q_0$, slerp 는 반시계 방향으로 돕니다. 현이 원점을 지나 정규화한 lerp 는 $t = 0.5$ 에서 정의되지 않습니다 (그래프가 튐).",
          "$\\alpha = 180^\\circ$: by convention $q_1' = i\\,q_0$, and slerp turns counterclockwise. The chord passes through the origin, so the normalized lerp is undefined at $t = 0.5$ (the graph jumps).",
        )
      : tr(
          '$q_t$ 는 원 위를 일정한 속도로 갑니다 (그래프의 직선). 정규화한 lerp(회색)는 가운데서 빠릅니다. $\\alpha$ 가 작으면 $\\sin\\alpha$ 로 나누기가 불안정.',
          '$q_t$ moves along the circle at constant speed (the line in the graph). The normalized lerp (grey) is fast in the middle. For small $\\alpha$, dividing by $\\sin\\alpha$ is unstable.',
        );
  return { lines, note };
}

/** The "켤레와 역" view's note: r and 1/r at DIGITS decimals. */
export function conjugateNote(absZ: number): string {
  return Math.abs(absZ - 1) < 1e-9
    ? tr(
        '$r = 1$ 이면 $z^* = z^{-1}$ (역회전). $r$ 을 바꾸면 $z^{-1}$ 은 길이 $1/r$ 로 갈라집니다.',
        'For $r = 1$, $z^* = z^{-1}$ (the inverse rotation). Change $r$ and $z^{-1}$ splits off, with length $1/r$.',
      )
    : tr(
        `$r = ${fmt(absZ, DIGITS)}$: $z^*$ 는 길이 $r$, $z^{-1}$ 은 같은 방향에 길이 $1/r = ${fmt(1 / absZ, DIGITS)}$.`,
        `$r = ${fmt(absZ, DIGITS)}$: $z^*$ has length $r$; $z^{-1}$ points the same way with length $1/r = ${fmt(1 / absZ, DIGITS)}$.`,
      );
}

/** The "곱셈 = 회전" view's note. */
export const MULTIPLY_NOTE = tr(
  '길이 1 인 복소수를 곱하면 각도가 더해지고 길이는 1 그대로입니다. 점을 끌어 보세요 ($z_1 z_2$ 를 끌면 $\\phi$ 가 바뀝니다).',
  'Multiplying complex numbers of length 1 adds their angles, and the length stays 1. Drag the points (dragging $z_1 z_2$ changes $\\phi$).',
);

/** The "half-angle" view's note. */
export const HALF_ANGLE_NOTE = tr(
  '$q$ 와 $-q$ 는 원 위에서 180° 떨어져 있지만 같은 회전입니다: $\\theta$ 가 한 바퀴(360°) 도는 동안 $q$ 는 반원(180°)만 갑니다. 재생해 보세요.',
  '$q$ and $-q$ are 180° apart on the circle, yet the same rotation: while $\\theta$ goes once around (360°), $q$ goes only half the circle (180°). Press play.',
);
