// What `angle-2d` shows, in words (SceneParts.describe), per view: "결합" — θ then φ and φ then θ land
// on one angle; "보간" — the frame at t by the naive lerp, the wrapped lerp and (shown) the shortest
// way. Pure; angles as the readout writes them (fmtAngle).
import { fmtAngle } from '../kit/format';
import type { Angle2DModel, Angle2DState } from './logic';
import { weight } from './text';
import { tr } from '../../i18n/text';

export function describeConcat(s: Pick<Angle2DState, 'theta' | 'phi'>, m: Angle2DModel): string {
  const wrapped =
    fmtAngle(m.concatWrapped) !== fmtAngle(m.thetaThenPhi)
      ? tr(` (${fmtAngle(m.concatWrapped)}와 같은 방향)`, ` (the same orientation as ${fmtAngle(m.concatWrapped)})`)
      : '';
  if (s.phi === 0)
    return tr(
      `θ = ${fmtAngle(s.theta)}: 좌표계가 기준에서 ${fmtAngle(s.theta)}${wrapped} 돌아감.`,
      `θ = ${fmtAngle(s.theta)}: the frame is turned ${fmtAngle(s.theta)}${wrapped} from the reference.`,
    );
  return tr(
    `θ = ${fmtAngle(s.theta)}, φ = ${fmtAngle(s.phi)}: θ 다음 φ로 돌려도, φ 다음 θ로 돌려도 ${fmtAngle(m.thetaThenPhi)}${wrapped}에 닿음 (2D 회전은 교환 법칙 성립).`,
    `θ = ${fmtAngle(s.theta)}, φ = ${fmtAngle(s.phi)}: θ then φ and φ then θ both end at ${fmtAngle(m.thetaThenPhi)}${wrapped} (2D rotations commute).`,
  );
}

export function describeLerp(s: Angle2DState, m: Angle2DModel): string {
  const shortest = s.shortest ? tr(`, 짧은 쪽 보간 ${fmtAngle(m.shortest)}`, `, the short way ${fmtAngle(m.shortest)}`) : '';
  return tr(
    `θ = ${fmtAngle(s.theta)}에서 φ = ${fmtAngle(s.phi)}로, t = ${weight(s.t)}: lerp한 프레임은 ${fmtAngle(m.naive)}, [0°, 360°)로 감싼 lerp ${fmtAngle(m.wrapped)}${shortest}.`,
    `From θ = ${fmtAngle(s.theta)} to φ = ${fmtAngle(s.phi)}, t = ${weight(s.t)}: the lerped frame is at ${fmtAngle(m.naive)}, the lerp wrapped into [0°, 360°) at ${fmtAngle(m.wrapped)}${shortest}.`,
  );
}
