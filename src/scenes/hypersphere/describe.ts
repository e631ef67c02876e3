// What `hypersphere` shows, in words (SceneParts.describe), per view: the warm-ups (a point of the
// circle or of S² and where it lands), q on S³ with its rotation and its projected point (and −q),
// the slerp and nlerp points between the keys, the multiplied points' circles, and the belt. Pure;
// the readout's numbers and DIGITS (huge ones near −1 as powers of ten).
import { fmt, fmtAngle } from '../kit/format';
import { big, quatTuple, tuple, turnWords } from '../kit/words';
import { quat, stereo, type Quat, type Vec2, type Complex, type Vec3 } from '../../math';
import { beltPhase, type QReading } from './logic';
import { DIGITS } from './text';

const FAR = '무한히 먼 곳';
const point = (p: readonly number[] | null) => (p === null ? FAR : tuple(p, DIGITS, true));

export function describeCircle(thetaDeg: number, z: Complex, t: number | null): string {
  const lands = t === null ? `z = −1은 ${FAR}으로` : `직선 위의 점 ${big(t, DIGITS)}`;
  return `θ = ${fmtAngle(thetaDeg)}: 원 위의 z = ${fmt(z.re, DIGITS)} ${z.im < 0 ? '−' : '+'} ${fmt(Math.abs(z.im), DIGITS)}i (θ/2 = ${fmtAngle(thetaDeg / 2)}), ${lands}.`;
}

export function describeSphere(thetaDeg: number, p: Vec3, plane: Vec2 | null): string {
  return `θ = ${fmtAngle(thetaDeg)}: S² 의 점 [w, x, y] = ${tuple(p, DIGITS)}, 평면 위의 점 ${point(plane)}.`;
}

export function describeS3(r: QReading, both: boolean): string {
  const none = r.axis.every((c) => c === 0);
  const turn = none ? '회전 없음' : turnWords(r.axis, r.theta, DIGITS);
  const neg = both
    ? ` −q = ${quatTuple(quat.negate(r.q), DIGITS)} → ${point(stereo.projectS3(quat.negate(r.q)))} (다른 점, 같은 회전).`
    : '';
  return `${r.typed ? '입력한 ' : ''}q = ${quatTuple(r.q, DIGITS)}, ${turn}: 3D로 사영하면 ${point(r.projected)}.${neg}`;
}

export function describePaths(a: Quat, b: Quat, s: Quat, n: Quat, t: number, turn: number, long: boolean): string {
  return (
    `q₀ = ${quatTuple(a, DIGITS)}에서 ${long ? '−q₁' : 'q₁'} = ${quatTuple(b, DIGITS)}까지 ${fmt(turn, 1)}°${long ? ' (먼 길)' : ''}. ` +
    `t = ${fmt(t, 2)}: slerp = ${quatTuple(s, DIGITS)}, nlerp = ${quatTuple(n, DIGITS)} (같은 호 위).`
  );
}

export function describeMultiply(p: Quat, axis: Vec3, thetaDeg: number, side: 'left' | 'right' | 'both'): string {
  const which = side === 'left' ? '왼쪽 곱 p q' : side === 'right' ? '오른쪽 곱 q p' : 'p q와 q p';
  return `p = ${quatTuple(p, DIGITS)} (${turnWords(axis, thetaDeg, DIGITS)}): ${which}로 옮긴 점들이 각자의 원을 따라감.`;
}

export function describeBelt(thetaDeg: number, box: Quat, twist: number, u: number): string {
  const phase = beltPhase(thetaDeg);
  const verdict =
    phase === 'untwist-720'
      ? u >= 1
        ? ' 리본이 평평하게 풀림.'
        : ''
      : phase === 'try-360' && u > 0
        ? ' 꼬임이 반대쪽으로 넘어갈 뿐 풀리지 않음.'
        : '';
  return `박스는 리본 방향 x축으로 ${fmtAngle(thetaDeg)} 회전, q = ${quatTuple(box, DIGITS)}; 풀기 u = ${fmt(u, 2)}, 리본의 비틀림 ${fmt(twist, 1)}°.${verdict}`;
}
