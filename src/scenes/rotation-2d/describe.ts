// What `rotation-2d` shows, in words (SceneParts.describe): p turned by θ to Rp, and the turned basis
// x′, y′ (R's columns). Pure; the readout's numbers and DIGITS.
import { fmtAngle } from '../kit/format';
import { tuple } from '../kit/words';
import type { Rotation2DModel, Rotation2DState } from './logic';
import { DIGITS } from './text';
import { tr } from '../../i18n/text';

export function describeRotation2D(s: Rotation2DState, m: Rotation2DModel): string {
  const ex = tuple(m.ex, DIGITS);
  const ey = tuple(m.ey, DIGITS);
  const basis = tr(`돌아간 basis x′ = ${ex}, y′ = ${ey} (R의 열).`, `Rotated basis x′ = ${ex}, y′ = ${ey} (the columns of R).`);
  if (m.atOrigin)
    return tr(
      `θ = ${fmtAngle(s.theta)}: p가 원점이라 돌려도 원점. ${basis}`,
      `θ = ${fmtAngle(s.theta)}: p is the origin and stays there. ${basis}`,
    );
  return `θ = ${fmtAngle(s.theta)}: p = ${tuple(m.p, DIGITS)} → Rp = ${tuple(m.pOut, DIGITS)}. ${basis}`;
}
