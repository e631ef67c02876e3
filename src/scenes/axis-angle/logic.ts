// State → what the `axis-angle` scene draws (@slide axis-angle-intro, rodrigues, axis-angle-rotate-vector):
// p split into a (along r̂) and b (across), the circle b sweeps in the plane ⟂ r̂, the
// rotated result, and the three terms of Rodrigues' formula. Pure: numbers only from src/math.
import { axisAngle, toRadians, vec, type Vec3 } from '../../math';
import { tr } from '../../i18n/text';

export interface AxisAngleState {
  /** Degrees, counter-clockwise about the axis (right-hand rule). */
  readonly theta: number;
  /** Any length; normalized here. Zero means "no axis". */
  readonly axis: Vec3;
  readonly p: Vec3;
}

export interface AxisAngleModel {
  /** Unit axis r̂; (0, 0, 0) when the given axis has zero length. */
  readonly r: Vec3;
  readonly zeroAxis: boolean;
  readonly p: Vec3;
  /** a = (p·r̂) r̂ (stays), b = p − a (turns in the plane ⟂ r̂). */
  readonly a: Vec3;
  readonly b: Vec3;
  /** r̂ × b (= r̂ × p): the second axis of the plane, 90° ahead of b. */
  readonly rxb: Vec3;
  /** b turned by θ in its plane: cos θ b + sin θ (r̂ × b). */
  readonly bRot: Vec3;
  /** The rotated point: Rodrigues R(p, r̂, θ). */
  readonly pRot: Vec3;
  /** The same, from the decomposition a + cos θ b + sin θ (r̂ × b). */
  readonly pRotByParts: Vec3;
  /** Rodrigues' three terms: cos θ·p, (1 − cos θ)(p·r̂)·r̂, sin θ·(r̂ × p), and their coefficients. */
  readonly cos: number;
  readonly sin: number;
  readonly pDotR: number;
  readonly rxp: Vec3;
  /** |b|: the radius of the circle b sweeps; 0 when nothing sweeps (b = 0, or no axis: no rotation at all). */
  readonly radius: number;
  /** A Korean note for a degenerate case, or ''. */
  readonly note: string;
}

export function axisAngleModel(s: AxisAngleState): AxisAngleModel {
  const th = toRadians(s.theta);
  const zeroAxis = vec.length(s.axis) === 0;
  const r: Vec3 = zeroAxis ? [0, 0, 0] : vec.normalize(s.axis);
  const { along: a, across: b } = axisAngle.decompose(s.p, s.axis);
  const cos = Math.cos(th);
  const sin = Math.sin(th);
  const rxb = vec.cross(r, b);
  const rxp = vec.cross(r, s.p);
  const bRot = vec.add(vec.scale(b, cos), vec.scale(rxb, sin));
  const radius = zeroAxis ? 0 : vec.length(b);
  let note = '';
  if (zeroAxis)
    note = tr(
      '축의 길이가 0 입니다: 회전축이 없으므로 $p$ 는 그대로 남습니다.',
      'The axis has length 0: there is no rotation axis, so $p$ stays as it is.',
    );
  else if (vec.length(s.p) === 0)
    note = tr('$p = 0$: 원점은 어떤 축으로 돌려도 그대로입니다.', '$p = 0$: the origin stays put whatever the axis.');
  else if (radius < 1e-9 * Math.max(1, vec.length(s.p)))
    note = tr(
      '$p$ 가 축과 평행합니다: $b = 0$ 이라 회전해도 $p$ 는 그대로입니다.',
      '$p$ is parallel to the axis: $b = 0$, so $p$ stays as it is under the rotation.',
    );
  return {
    r,
    zeroAxis,
    p: s.p,
    a,
    b,
    rxb,
    bRot,
    pRot: axisAngle.rotate(s.p, s.axis, th),
    pRotByParts: axisAngle.rotateByDecomposition(s.p, s.axis, th),
    cos,
    sin,
    pDotR: vec.dot(s.p, r),
    rxp,
    radius,
    note,
  };
}

/**
 * Points of the circle b sweeps (center a, radius |b|, in the plane ⟂ r̂), from angle `from` to
 * `to` (degrees) in `n` + 1 points: a + cos φ b + sin φ (r̂ × b). Empty when b = 0.
 */
export function sweepPoints(m: AxisAngleModel, from: number, to: number, n: number): Vec3[] {
  if (m.radius === 0 || n < 1) return [];
  const out: Vec3[] = [];
  for (let i = 0; i <= n; i++) {
    const phi = toRadians(from + ((to - from) * i) / n);
    out.push(vec.add(m.a, vec.add(vec.scale(m.b, Math.cos(phi)), vec.scale(m.rxb, Math.sin(phi)))));
  }
  return out;
}
