// State → what the `complex-plane` scene draws (@slide complex-multiply, unit-complex, complex-properties, complex-rotation, complex-concat, complex-slerp-angle, complex-slerp-basis, complex-slerp-derivation, gram-schmidt-figure, gram-schmidt-derivation, complex-slerp-limits, complex-half-angle, complex-half-angle-negation):
// - multiply: e^{iθ}·e^{iφ} = e^{i(θ+φ)} (multiplying unit complex numbers adds angles), the
//   product's components (ac − bd, bc + ad) against the dot product ac + bd;
// - conjugate: z = r e^{iθ}, z* = r e^{−iθ}, z⁻¹ = z*/r² (= z* when r = 1), z z* = r², z z⁻¹ = 1;
// - slerp: q0 = e^{iθ}, q1 = e^{iφ}, α = acos(q0·q1), the unit q1′ ⟂ q0, q_t = cos(tα) q0 + sin(tα) q1′,
//   against the normalized lerp (the chord), as angle-against-t curves;
// - half-angle: q = cos(θ/2) + i sin(θ/2) and −q give one rotation: q p q = (−q) p (−q) = p e^{iθ}.
// Pure: degrees in, every number from src/math.
import { complex, toDegrees, toRadians, type Complex } from '../../math';

export type ComplexView = 'multiply' | 'conjugate' | 'slerp' | 'half-angle';

export interface ComplexState {
  /** Degrees. */
  readonly theta: number;
  readonly phi: number;
  readonly t: number;
  /** |z| in the conjugate view. */
  readonly r: number;
  readonly view: ComplexView;
}

/** The point p turned in the half-angle view (on the real axis, inside the unit circle). */
export const HALF_P: Complex = { re: 0.75, im: 0 };

export interface ComplexModel {
  // multiply
  readonly z1: Complex;
  readonly z2: Complex;
  readonly prod: Complex;
  /** arg(z1 z2) in (−180°, 180°] and θ + φ. */
  readonly prodAngle: number;
  readonly sumAngle: number;
  readonly prodAbs: number;
  /** The real dot product ac + bd (not the product). */
  readonly dot12: number;
  // conjugate
  readonly z: Complex;
  readonly zc: Complex;
  readonly zinv: Complex;
  /** z z* = r² (real) and z z⁻¹ = 1. */
  readonly zzc: Complex;
  readonly zzinv: Complex;
  readonly absZ: number;
  // slerp
  readonly q0: Complex;
  readonly q1: Complex;
  /** q0·q1 = cos α, α in [0°, 180°], and the signed turn from q0 to q1 (the shorter way; opposite: +180°, complex.turn). */
  readonly cosAlpha: number;
  readonly alpha: number;
  readonly alphaSigned: number;
  /** The unit q1′ ⟂ q0 (corrected: / sin α), and the printed / sin²α version. */
  readonly q1p: Complex;
  readonly q1pPrinted: Complex;
  /** Projection of q1 on q0, (q0·q1) q0, and the rest q1 − (q0·q1) q0. */
  readonly proj: Complex;
  readonly perp: Complex;
  /** q_t by slerp, by the basis formula cos(tα) q0 + sin(tα) q1′, and by q0 (q0⁻¹ q1)^t. */
  readonly qt: Complex;
  readonly qtBasis: Complex;
  readonly qtPow: Complex;
  /** The chord point (1 − t) q0 + t q1 and the normalized lerp. */
  readonly chord: Complex;
  readonly nlerp: Complex;
  /** Angle turned from q0 at t, degrees, in the direction of alphaSigned: slerp (t·α) and normalized lerp. */
  readonly slerpTurn: number;
  readonly nlerpTurn: number;
  /** The normalized lerp has a direction: not where the chord passes through 0 (opposite inputs at t = 0.5); false also for q0 = q1 (nothing to show beside q_t). */
  readonly nlerpDefined: boolean;
  /** q0 = q1 (α = 0: q1′ is q0 turned by +90°) or opposite (α = 180°: the chord passes through 0). */
  readonly same: boolean;
  readonly opposite: boolean;
  // half-angle
  readonly q: Complex;
  readonly negq: Complex;
  readonly p: Complex;
  readonly qp: Complex;
  readonly qpq: Complex;
  readonly nqp: Complex;
  readonly nqpnq: Complex;
  /** p e^{iθ}, what both must equal. */
  readonly rotated: Complex;
}

const deg = (z: Complex): number => toDegrees(complex.arg(z));
/** Signed angle from a to b, degrees in (−180°, 180°] (opposite: +180°, complex.turn). */
export const turnBetween = (a: Complex, b: Complex): number => toDegrees(complex.turn(a, b));

export function complexModel(s: ComplexState): ComplexModel {
  const th = toRadians(s.theta),
    ph = toRadians(s.phi);
  // multiply
  const z1 = complex.fromAngle(th),
    z2 = complex.fromAngle(ph);
  const prod = complex.mul(z1, z2);
  // conjugate
  const z = complex.create(s.r * Math.cos(th), s.r * Math.sin(th));
  const zc = complex.conjugate(z),
    zinv = complex.inverse(z);
  // slerp
  const q0 = z1,
    q1 = z2;
  const cosAlpha = complex.dot(q0, q1);
  // The one direction everything turns in (q_t, q1′, the arcs, the plot): complex.turn's.
  const alphaSigned = turnBetween(q0, q1);
  const alpha = Math.abs(alphaSigned);
  const proj = complex.scale(q0, cosAlpha);
  const chord = complex.lerp(q0, q1, s.t);
  const qt = complex.slerp(q0, q1, s.t);
  const q1p = complex.orthogonal(q0, q1);
  const ta = toRadians(alpha) * s.t;
  const nl = complex.nlerp(q0, q1, s.t);
  const opposite = Math.abs(alpha - 180) < 1e-9;
  const chordZero = complex.abs(chord) < 1e-12;
  // half-angle
  const q = complex.halfAngle(th),
    negq = complex.negate(q);
  const p = HALF_P;
  const qp = complex.mul(q, p),
    nqp = complex.mul(negq, p);
  return {
    z1,
    z2,
    prod,
    prodAngle: deg(prod),
    sumAngle: s.theta + s.phi,
    prodAbs: complex.abs(prod),
    dot12: complex.dot(z1, z2),
    z,
    zc,
    zinv,
    zzc: complex.mul(z, zc),
    zzinv: complex.mul(z, zinv),
    absZ: complex.abs(z),
    q0,
    q1,
    cosAlpha,
    alpha,
    alphaSigned,
    q1p,
    q1pPrinted: complex.orthogonalPrinted(q0, q1),
    proj,
    perp: complex.sub(q1, proj),
    qt,
    qtBasis: complex.add(complex.scale(q0, Math.cos(ta)), complex.scale(q1p, Math.sin(ta))),
    qtPow: complex.mul(q0, complex.pow(complex.mul(complex.inverse(q0), q1), s.t)),
    chord,
    nlerp: nl,
    slerpTurn: alphaSigned * s.t, // slerp turns uniformly: t·α (q_t is q0 turned by it)
    // The chord through 0 (opposite inputs at t = 0.5) has no direction: report the jump's middle.
    nlerpTurn: chordZero ? alphaSigned / 2 : turnBetween(q0, nl),
    nlerpDefined: !(alpha < 1e-9) && !chordZero,
    same: alpha < 1e-9,
    opposite,
    q,
    negq,
    p,
    qp,
    qpq: complex.rotateHalfAngle(p, th),
    nqp,
    nqpnq: complex.mul(nqp, negq),
    rotated: complex.mul(p, complex.fromAngle(th)),
  };
}

/** The angle-against-t curves of the slerp view: slerp and normalized lerp, `count` samples each. */
export function turnCurves(s: ComplexState, count: number, slerpOut: Float64Array, nlerpOut: Float64Array): void {
  for (let k = 0; k < count; k++) {
    const m = complexModel({ ...s, t: k / (count - 1) });
    slerpOut[k] = m.slerpTurn;
    nlerpOut[k] = m.nlerpTurn;
  }
}

/** The t whose slerp point is nearest to the direction of (x, y), in [0, 1] (dragging q_t along its arc). */
export function tOnSlerpArc(m: ComplexModel, x: number, y: number): number {
  const span = Math.abs(m.alphaSigned);
  if (span < 1e-12 || (x === 0 && y === 0)) return 0;
  let along = turnBetween(m.q0, complex.create(x, y)) * (m.alphaSigned >= 0 ? 1 : -1);
  if (along < 0) along += 360;
  if (along <= span) return along / span;
  return along - span < 360 - along ? 1 : 0;
}
