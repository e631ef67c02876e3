// Complex numbers z = re + im·i (@slide complex-multiply, unit-complex, complex-properties, complex-rotation, complex-concat, complex-slerp-angle, complex-slerp-basis, complex-slerp-derivation, gram-schmidt-figure, gram-schmidt-derivation, complex-slerp-limits, complex-half-angle).
import { direction } from './angle2d';
import type { Complex, Vec2 } from './types';

/** Builds re + im·i. */
export function create(re: number, im: number): Complex {
  return { re, im };
}

/** @slide complex-properties: the unit complex number e^{iθ} = cos θ + i sin θ (the "cos θ − i sin θ" of @slide unit-complex is corrected). */
export function fromAngle(theta: number): Complex {
  return { re: Math.cos(theta), im: Math.sin(theta) };
}

/** @slide complex-multiply: (a + bi)(c + di) = (ac − bd) + (bc + ad)i — a product (rotation + scaling), not a dot product. */
export function mul(a: Complex, b: Complex): Complex {
  return { re: a.re * b.re - a.im * b.im, im: a.im * b.re + a.re * b.im };
}

/** @slide complex-properties: conjugate z* = x − yi = r e^{−iθ}. */
export function conjugate(z: Complex): Complex {
  return { re: z.re, im: -z.im };
}

/** @slide complex-properties: inverse z⁻¹ = z* / r² = (1/r) e^{−iθ} (= z* when r = 1). Zero gives 1 (the identity rotation). */
export function inverse(z: Complex): Complex {
  const r2 = z.re * z.re + z.im * z.im;
  if (r2 === 0) return { re: 1, im: 0 };
  if (!(r2 > 1e-290 && r2 < 1e290)) {
    const r = Math.hypot(z.re, z.im);
    return { re: z.re / r / r, im: -z.im / r / r };
  }
  return { re: z.re / r2, im: -z.im / r2 };
}

/** @slide complex-properties: r = |z| = √(x² + y²) (the slide's "r = x² + y²" is corrected). */
export function abs(z: Complex): number {
  return Math.hypot(z.re, z.im);
}

/**
 * @slide complex-properties: θ = arg z = atan2(y, x), in (−π, π]; arg 0 = 0. A negative real z whose
 * imaginary part is −0 or rounding residue (e^{−iπ/2}·e^{−iπ/2} = −1 − 1.2e−16 i) is +π, never −π:
 * the range is (−π, π], as angle2d.direction reads it.
 */
export function arg(z: Complex): number {
  return direction(z.im, z.re);
}

/** z/|z| (@slide unit-complex: 길이를 1로 제한). Zero gives 1. */
export function normalize(z: Complex): Complex {
  const m = Math.max(Math.abs(z.re), Math.abs(z.im));
  if (m === 0) return { re: 1, im: 0 };
  const x = z.re / m,
    y = z.im / m,
    r = Math.sqrt(x * x + y * y); // scaled: no under/overflow
  return { re: x / r, im: y / r };
}

/** @slide complex-slerp-angle (α via 내적): the real dot product (a, b)·(c, d) = ac + bd = cos α for unit inputs. */
export function dot(a: Complex, b: Complex): number {
  return a.re * b.re + a.im * b.im;
}

/** @slide complex-rotation: rotating p by unit q: (x + yi)(cos θ + i sin θ). Same as mul. */
export function rotate(q: Complex, p: Vec2): Vec2 {
  return [p[0] * q.re - p[1] * q.im, p[0] * q.im + p[1] * q.re];
}

/**
 * The signed turn from a to b in (−π, π]: the direction of conj(a)·b, i.e. atan2(a × b, a · b).
 * Equal directions turn 0 and opposite ones +π (counter-clockwise) even when a × b is a rounding
 * residue of either sign (angle2d.direction): slerp, orthogonal and the scenes' arcs all follow
 * this one rule, so q1 = q0 after a whole turn gives q1' = +i·q0 as documented below.
 */
export function turn(a: Complex, b: Complex): number {
  return direction(a.re * b.im - a.im * b.re, a.re * b.re + a.im * b.im);
}

/**
 * @slide complex-slerp-basis, complex-slerp-derivation, gram-schmidt-figure, gram-schmidt-derivation (corrected): the unit q1' ⟂ q0 in
 * the plane of q0, q1: q1' = (q1 − cos α q0)/sin α (not / sin²α) = ±i·q0 (the sign of turn(q0, q1)), exactly.
 * Degenerate (q1 ∥ q0, sin α = 0): q0 turned by +90°, i·q0 (the slide's hint "q0 를 90도로 회전하면?").
 */
export function orthogonal(q0: Complex, q1: Complex): Complex {
  // In 2D the unit vector ⟂ q0 towards q1 is exactly ±i·q0/|q0|, turning the way turn() does.
  const n = Math.hypot(q0.re, q0.im) || 1;
  const sg = turn(q0, q1) < 0 ? -1 : 1;
  return { re: (-sg * q0.im) / n, im: (sg * q0.re) / n };
}

/** @slide complex-slerp-derivation exactly as printed: q1' = (q1 − cos α q0)/sin²α — not unit length (erratum demo only). sin α = 0 gives q1 − cos α q0. */
export function orthogonalPrinted(q0: Complex, q1: Complex): Complex {
  const c = Math.max(-1, Math.min(1, q0.re * q1.re + q0.im * q1.im));
  const s2 = 1 - c * c;
  const x = q1.re - c * q0.re,
    y = q1.im - c * q0.im;
  return s2 === 0 ? { re: x, im: y } : { re: x / s2, im: y / s2 };
}

/**
 * @slide complex-slerp-basis, complex-slerp-derivation (SLERP): q_t = cos(tα) q0 + sin(tα) q1'
 * = sin((1 − t)α)/sin α q0 + sin(tα)/sin α q1, α = turn(q0, q1) (atan2 of cross and dot: no
 * acos to clamp). In 2D q1' = ±i q0 exactly; opposite inputs (α = π) turn counter-clockwise.
 * Unit inputs; t = 0 gives q0, t = 1 gives q1.
 */
export function slerp(a: Complex, b: Complex, t: number): Complex {
  const alpha = turn(a, b); // signed
  const c = Math.cos(t * alpha),
    s = Math.sin(t * alpha);
  // cos(tα) q0 + sin(tα)·(sg · i q0)
  return { re: c * a.re - s * a.im, im: c * a.im + s * a.re };
}

/** a + b. */
export function add(a: Complex, b: Complex): Complex {
  return { re: a.re + b.re, im: a.im + b.im };
}

/** a − b (@slide gram-schmidt-figure: q1 − (q0·q1) q0). */
export function sub(a: Complex, b: Complex): Complex {
  return { re: a.re - b.re, im: a.im - b.im };
}

/** s·z for a real s. */
export function scale(z: Complex, s: number): Complex {
  return { re: z.re * s, im: z.im * s };
}

/** Linear interpolation (1 − t) a + t b: a point on the chord, not on the unit circle. */
export function lerp(a: Complex, b: Complex, t: number): Complex {
  return { re: a.re + (b.re - a.re) * t, im: a.im + (b.im - a.im) * t };
}

/** Normalized lerp: normalize((1 − t) q0 + t q1) — the chord, not the arc. A zero chord point gives 1. */
export function nlerp(a: Complex, b: Complex, t: number): Complex {
  return normalize(lerp(a, b, t));
}

/** z^t for a unit z = e^{iθ}: e^{itθ}, θ = arg z in (−π, π] (@slide complex-slerp-derivation: q_t = q0 (q0⁻¹ q1)^t). Non-unit z: |z|^t e^{itθ}. */
export function pow(z: Complex, t: number): Complex {
  const r = Math.pow(Math.hypot(z.re, z.im), t),
    th = t * Math.atan2(z.im, z.re);
  return { re: r * Math.cos(th), im: r * Math.sin(th) };
}

/** @slide complex-half-angle: q = cos(θ/2) + sin(θ/2) i. */
export function halfAngle(theta: number): Complex {
  return fromAngle(theta / 2);
}

/** @slide complex-half-angle: Rot(p, θ) = q p q with the half-angle q — two half turns. */
export function rotateHalfAngle(p: Complex, theta: number): Complex {
  const q = halfAngle(theta);
  return mul(mul(q, p), q);
}

/** @slide complex-half-angle-negation, complex-negation-proof: −q is the same rotation as q in half-angle form (q p q = (−q) p (−q)). */
export function negate(z: Complex): Complex {
  return { re: -z.re, im: -z.im };
}

/** Componentwise equality within eps. */
export function approxEqual(a: Complex, b: Complex, eps = 1e-9): boolean {
  return Math.abs(a.re - b.re) <= eps && Math.abs(a.im - b.im) <= eps;
}
