// What `complex-plane` shows, in words (SceneParts.describe), per view: the product of two unit
// complex numbers (angles add), z with its conjugate and inverse, the slerp's qₜ against the
// normalized lerp, and q, −q turning p to the same point. Pure; the readout's numbers and DIGITS.
import { fmt, fmtAngle } from '../kit/format';
import type { ComplexModel, ComplexState } from './logic';
import { cx, DIGITS } from './text';

export function describeMultiply(s: ComplexState, m: ComplexModel): string {
  return (
    `z₁ = ${cx(m.z1)} (${fmtAngle(s.theta)}), z₂ = ${cx(m.z2)} (${fmtAngle(s.phi)}): ` +
    `곱 z₁z₂ = ${cx(m.prod)}, 각도는 더해져 ${fmtAngle(m.prodAngle)}, 길이 ${fmt(m.prodAbs, DIGITS)}.`
  );
}

export function describeConjugate(s: ComplexState, m: ComplexModel): string {
  const same = Math.abs(m.absZ - 1) < 1e-9 ? ' (r = 1이라 켤레와 같음)' : ` (같은 방향, 길이 1/r = ${fmt(1 / m.absZ, DIGITS)})`;
  return `z = ${cx(m.z)}: 길이 r = ${fmt(m.absZ, DIGITS)}, 각 ${fmtAngle(s.theta)}. 켤레 z* = ${cx(m.zc)}, 역 z⁻¹ = ${cx(m.zinv)}${same}.`;
}

export function describeSlerp(s: ComplexState, m: ComplexModel): string {
  const nlerp = m.nlerpDefined
    ? `, 정규화한 lerp는 ${fmtAngle(m.nlerpTurn)}`
    : m.opposite
      ? ', 정규화한 lerp는 정의되지 않음 (현이 원점을 지남)'
      : '';
  return (
    `q₀ (${fmtAngle(s.theta)})에서 q₁ (${fmtAngle(s.phi)})까지 α = ${fmtAngle(m.alpha)}, t = ${fmt(s.t, 2)}: ` +
    `qₜ = ${cx(m.qt)}, q₀에서 ${fmtAngle(m.slerpTurn)} 돈 점${nlerp}.`
  );
}

export function describeHalfAngle(s: ComplexState, m: ComplexModel): string {
  return (
    `θ = ${fmtAngle(s.theta)}: q = ${cx(m.q)} (θ/2 = ${fmtAngle(s.theta / 2)}), −q = ${cx(m.negq)}. ` +
    `q p q와 (−q) p (−q) 모두 p = ${fmt(m.p.re, DIGITS)} → ${cx(m.qpq)}: θ만큼 회전.`
  );
}
