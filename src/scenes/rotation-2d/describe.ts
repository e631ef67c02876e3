// What `rotation-2d` shows, in words (SceneParts.describe): p turned by θ to Rp, and the turned basis
// x′, y′ (R's columns). Pure; the readout's numbers and DIGITS.
import { fmtAngle } from '../kit/format';
import { tuple } from '../kit/words';
import type { Rotation2DModel, Rotation2DState } from './logic';
import { DIGITS } from './text';

export function describeRotation2D(s: Rotation2DState, m: Rotation2DModel): string {
  const basis = `돌아간 basis x′ = ${tuple(m.ex, DIGITS)}, y′ = ${tuple(m.ey, DIGITS)} (R의 열).`;
  if (m.atOrigin) return `θ = ${fmtAngle(s.theta)}: p가 원점이라 돌려도 원점. ${basis}`;
  return `θ = ${fmtAngle(s.theta)}: p = ${tuple(m.p, DIGITS)} → Rp = ${tuple(m.pOut, DIGITS)}. ${basis}`;
}
