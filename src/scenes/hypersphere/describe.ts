// What `hypersphere` shows, in words (SceneParts.describe), per view: the warm-ups (a point of the
// circle or of S² and where it lands), q on S³ with its rotation and its projected point (and −q),
// the slerp and nlerp points between the keys, the multiplied points' circles, and the belt. Pure;
// the readout's numbers and DIGITS (huge ones near −1 as powers of ten).
import { fmt, fmtAngle } from '../kit/format';
import { big, quatTuple, tuple, turnWords } from '../kit/words';
import { quat, stereo, type Quat, type Vec2, type Complex, type Vec3 } from '../../math';
import { beltPhase, type QReading } from './logic';
import { DIGITS } from './text';
import { tr } from '../../i18n/text';

const FAR = tr('무한히 먼 곳', 'infinitely far away');
const point = (p: readonly number[] | null) => (p === null ? FAR : tuple(p, DIGITS, true));

export function describeCircle(thetaDeg: number, z: Complex, t: number | null): string {
  const lands =
    t === null
      ? tr(`z = −1은 ${FAR}으로`, `z = −1 goes ${FAR}`)
      : tr(`직선 위의 점 ${big(t, DIGITS)}`, `the point ${big(t, DIGITS)} on the line`);
  const zText = `${fmt(z.re, DIGITS)} ${z.im < 0 ? '−' : '+'} ${fmt(Math.abs(z.im), DIGITS)}i`;
  return tr(
    `θ = ${fmtAngle(thetaDeg)}: 원 위의 z = ${zText} (θ/2 = ${fmtAngle(thetaDeg / 2)}), ${lands}.`,
    `θ = ${fmtAngle(thetaDeg)}: z = ${zText} on the circle (θ/2 = ${fmtAngle(thetaDeg / 2)}) → ${lands}.`,
  );
}

export function describeSphere(thetaDeg: number, p: Vec3, plane: Vec2 | null): string {
  return tr(
    `θ = ${fmtAngle(thetaDeg)}: S² 의 점 [w, x, y] = ${tuple(p, DIGITS)}, 평면 위의 점 ${point(plane)}.`,
    `θ = ${fmtAngle(thetaDeg)}: the point [w, x, y] = ${tuple(p, DIGITS)} of S², on the plane ${point(plane)}.`,
  );
}

export function describeS3(r: QReading, both: boolean): string {
  const none = r.axis.every((c) => c === 0);
  const turn = none ? tr('회전 없음', 'no rotation') : turnWords(r.axis, r.theta, DIGITS);
  const neg = both
    ? ` −q = ${quatTuple(quat.negate(r.q), DIGITS)} → ${point(stereo.projectS3(quat.negate(r.q)))} ${tr('(다른 점, 같은 회전)', '(another point, the same rotation)')}.`
    : '';
  return tr(
    `${r.typed ? '입력한 ' : ''}q = ${quatTuple(r.q, DIGITS)}, ${turn}: 3D로 사영하면 ${point(r.projected)}.${neg}`,
    `${r.typed ? 'Typed ' : ''}q = ${quatTuple(r.q, DIGITS)}, ${turn}: projected into 3D, ${point(r.projected)}.${neg}`,
  );
}

export function describePaths(a: Quat, b: Quat, s: Quat, n: Quat, t: number, turn: number, long: boolean): string {
  return (
    tr(
      `q₀ = ${quatTuple(a, DIGITS)}에서 ${long ? '−q₁' : 'q₁'} = ${quatTuple(b, DIGITS)}까지 ${fmt(turn, 1)}°${long ? ' (먼 길)' : ''}. `,
      `From q₀ = ${quatTuple(a, DIGITS)} to ${long ? '−q₁' : 'q₁'} = ${quatTuple(b, DIGITS)}: ${fmt(turn, 1)}°${long ? ' (the long way)' : ''}. `,
    ) +
    tr(
      `t = ${fmt(t, 2)}: slerp = ${quatTuple(s, DIGITS)}, nlerp = ${quatTuple(n, DIGITS)} (같은 호 위).`,
      `t = ${fmt(t, 2)}: slerp = ${quatTuple(s, DIGITS)}, nlerp = ${quatTuple(n, DIGITS)} (on the same arc).`,
    )
  );
}

export function describeMultiply(p: Quat, axis: Vec3, thetaDeg: number, side: 'left' | 'right' | 'both'): string {
  const which =
    side === 'left'
      ? tr('왼쪽 곱 p q', 'the left product p q')
      : side === 'right'
        ? tr('오른쪽 곱 q p', 'the right product q p')
        : tr('p q와 q p', 'p q and q p');
  return tr(
    `p = ${quatTuple(p, DIGITS)} (${turnWords(axis, thetaDeg, DIGITS)}): ${which}로 옮긴 점들이 각자의 원을 따라감.`,
    `p = ${quatTuple(p, DIGITS)} (${turnWords(axis, thetaDeg, DIGITS)}): the points moved by ${which} each follow their own circle.`,
  );
}

export function describeBelt(thetaDeg: number, box: Quat, twist: number, u: number): string {
  const phase = beltPhase(thetaDeg);
  const verdict =
    phase === 'untwist-720'
      ? u >= 1
        ? tr(' 리본이 평평하게 풀림.', ' The ribbon has come out flat.')
        : ''
      : phase === 'try-360' && u > 0
        ? tr(' 꼬임이 반대쪽으로 넘어갈 뿐 풀리지 않음.', ' The twist only flips to the other side; it does not come out.')
        : '';
  return tr(
    `박스는 리본 방향 x축으로 ${fmtAngle(thetaDeg)} 회전, q = ${quatTuple(box, DIGITS)}; 풀기 u = ${fmt(u, 2)}, 리본의 비틀림 ${fmt(twist, 1)}°.${verdict}`,
    `The box is rotated ${fmtAngle(thetaDeg)} about the x axis (along the ribbon), q = ${quatTuple(box, DIGITS)}; untwist u = ${fmt(u, 2)}, twist of the ribbon ${fmt(twist, 1)}°.${verdict}`,
  );
}
