// What `complex-plane` shows, in words (SceneParts.describe), per view: the product of two unit
// complex numbers (angles add), z with its conjugate and inverse, the slerp's qₜ against the
// normalized lerp, and q, −q turning p to the same point. Pure; the readout's numbers and DIGITS.
import { fmt, fmtAngle } from '../kit/format';
import type { ComplexModel, ComplexState } from './logic';
import { cx, DIGITS } from './text';
import { tr } from '../../i18n/text';

export function describeMultiply(s: ComplexState, m: ComplexModel): string {
  return (
    `z₁ = ${cx(m.z1)} (${fmtAngle(s.theta)}), z₂ = ${cx(m.z2)} (${fmtAngle(s.phi)}): ` +
    tr(
      `곱 z₁z₂ = ${cx(m.prod)}, 각도는 더해져 ${fmtAngle(m.prodAngle)}, 길이 ${fmt(m.prodAbs, DIGITS)}.`,
      `the product z₁z₂ = ${cx(m.prod)}, whose angle is the sum, ${fmtAngle(m.prodAngle)}, and whose length is ${fmt(m.prodAbs, DIGITS)}.`,
    )
  );
}

export function describeConjugate(s: ComplexState, m: ComplexModel): string {
  const same =
    Math.abs(m.absZ - 1) < 1e-9
      ? tr(' (r = 1이라 켤레와 같음)', ' (the same as the conjugate, since r = 1)')
      : tr(` (같은 방향, 길이 1/r = ${fmt(1 / m.absZ, DIGITS)})`, ` (the same direction, length 1/r = ${fmt(1 / m.absZ, DIGITS)})`);
  return tr(
    `z = ${cx(m.z)}: 길이 r = ${fmt(m.absZ, DIGITS)}, 각 ${fmtAngle(s.theta)}. 켤레 z* = ${cx(m.zc)}, 역 z⁻¹ = ${cx(m.zinv)}${same}.`,
    `z = ${cx(m.z)}: length r = ${fmt(m.absZ, DIGITS)}, angle ${fmtAngle(s.theta)}. Conjugate z* = ${cx(m.zc)}, inverse z⁻¹ = ${cx(m.zinv)}${same}.`,
  );
}

export function describeSlerp(s: ComplexState, m: ComplexModel): string {
  const nlerp = m.nlerpDefined
    ? tr(`, 정규화한 lerp는 ${fmtAngle(m.nlerpTurn)}`, `; the normalized lerp is at ${fmtAngle(m.nlerpTurn)}`)
    : m.opposite
      ? tr(', 정규화한 lerp는 정의되지 않음 (현이 원점을 지남)', '; the normalized lerp is undefined (the chord passes through the origin)')
      : '';
  return (
    tr(
      `q₀ (${fmtAngle(s.theta)})에서 q₁ (${fmtAngle(s.phi)})까지 α = ${fmtAngle(m.alpha)}, t = ${fmt(s.t, 2)}: `,
      `From q₀ (${fmtAngle(s.theta)}) to q₁ (${fmtAngle(s.phi)}), α = ${fmtAngle(m.alpha)}, t = ${fmt(s.t, 2)}: `,
    ) +
    tr(
      `qₜ = ${cx(m.qt)}, q₀에서 ${fmtAngle(m.slerpTurn)} 돈 점${nlerp}.`,
      `qₜ = ${cx(m.qt)}, the point turned ${fmtAngle(m.slerpTurn)} from q₀${nlerp}.`,
    )
  );
}

export function describeHalfAngle(s: ComplexState, m: ComplexModel): string {
  return (
    `θ = ${fmtAngle(s.theta)}: q = ${cx(m.q)} (θ/2 = ${fmtAngle(s.theta / 2)}), −q = ${cx(m.negq)}. ` +
    tr(
      `q p q와 (−q) p (−q) 모두 p = ${fmt(m.p.re, DIGITS)} → ${cx(m.qpq)}: θ만큼 회전.`,
      `q p q and (−q) p (−q) both take p = ${fmt(m.p.re, DIGITS)} → ${cx(m.qpq)}: a rotation by θ.`,
    )
  );
}
