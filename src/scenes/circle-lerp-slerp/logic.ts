// State → what the `circle-lerp-slerp` scene draws (@slide matrix-lerp-problem, chord-lerp, arc-slerp, position-to-orientation, lerp-to-slerp, slerp-three-steps): frames
// M0 = R(−45°) (red) and M1 = R(90°) (blue).
// - lerp: (1 − t)M0 + tM1, whose basis shrinks (|x_t| = |y_t| < 1; in 2D it stays at 90°: the lerp
//   of two rotations is a rotation times a scale);
// - chord: the chord between the x axes cut into n equal parts: unequal angles;
// - slerp: the arc cut by slerp into n parts: equal angles;
// - steps: M = M1 M0⁻¹, θ = atan2(M10, M00), M_tθ M0.
// Pure: degrees in, every number from src/math.
import { complex, mat2, toDegrees, toRadians, type Complex, type Mat2, type Vec2 } from '../../math';

export type CircleMode = 'lerp' | 'chord' | 'slerp' | 'steps';

export interface CircleState {
  /** The two frames' angles, degrees (the slide: −45° and 90°). */
  readonly a0: number;
  readonly a1: number;
  readonly t: number;
  readonly n: number;
  readonly mode: CircleMode;
}

export interface CircleModel {
  readonly m0: Mat2;
  readonly m1: Mat2;
  /** The lerped matrix at t, its columns, their lengths, the angle between them (null when M_t = 0: zero vectors have none) and x_t's direction (degrees). */
  readonly mt: Mat2;
  readonly xt: Vec2;
  readonly yt: Vec2;
  readonly lenX: number;
  readonly lenY: number;
  readonly angleXY: number | null;
  readonly dirX: number;
  /** The lerp collapsed to (almost) the zero matrix: opposite frames at the chord's middle. */
  readonly collapsed: boolean;
  /** Chord points (x columns of the lerped matrices at k/n), and the angle of each part (degrees). */
  readonly chord: readonly Vec2[];
  readonly chordParts: readonly number[];
  /** Arc points (x columns of the slerped matrices at k/n), and each part's angle. */
  readonly arc: readonly Vec2[];
  readonly arcParts: readonly number[];
  /** Angle turned from M0 at t: along the chord (normalized lerp) and along the arc (slerp). Degrees. */
  readonly chordTurn: number;
  readonly slerpTurn: number;
  /** The slerped frame at t. */
  readonly slerp: Mat2;
  /** SLERP process: M0⁻¹ = M0ᵀ, M = M1 M0⁻¹, θ = atan2(M10, M00) (and the printed atan2(M01, M00)), M^t = M_tθ, M_tθ M0. */
  readonly m0inv: Mat2;
  readonly diff: Mat2;
  readonly theta: number;
  readonly thetaPrinted: number;
  readonly mTheta: Mat2;
  readonly result: Mat2;
  /** The two frames are opposite (θ = 180°): both ways are equally short; θ = atan2(0, −1) turns counter-clockwise. */
  readonly opposite: boolean;
}

const col0 = (m: Mat2): Vec2 => [m[0], m[2]];
const col1 = (m: Mat2): Vec2 => [m[1], m[3]];
const z = (v: Vec2): Complex => complex.create(v[0], v[1]);
/** Signed angle from a to b, degrees in (−180°, 180°]: arg(conj(a)·b); opposite is +180° (complex.turn). */
export const angleBetween = (a: Vec2, b: Vec2): number => toDegrees(complex.turn(z(a), z(b)));

/**
 * The angle of each part between consecutive points (degrees). A point at the origin (opposite
 * frames: the chord's middle, ±1e-17 after rounding) has no direction: the part up to it turns 0°
 * and the part after it turns from the last direction (+180°), not two halves of a rounding residue.
 */
function partAngles(pts: readonly Vec2[]): number[] {
  const out: number[] = [];
  let from = pts[0];
  for (const p of pts.slice(1)) {
    const zero = complex.abs(z(p)) < 1e-9;
    out.push(zero ? 0 : angleBetween(from, p));
    if (!zero) from = p;
  }
  return out;
}

export function circleModel(s: CircleState): CircleModel {
  const m0 = mat2.rotation(toRadians(s.a0));
  const m1 = mat2.rotation(toRadians(s.a1));
  const mt = mat2.lerp(m0, m1, s.t);
  const xt = col0(mt),
    yt = col1(mt);
  const lenX = complex.abs(z(xt)),
    lenY = complex.abs(z(yt));
  const collapsed = lenX < 1e-9;
  const n = Math.max(1, Math.round(s.n));
  const chord: Vec2[] = [],
    arc: Vec2[] = [];
  for (let k = 0; k <= n; k++) {
    chord.push(col0(mat2.lerp(m0, m1, k / n)));
    arc.push(col0(mat2.slerp(m0, m1, k / n)));
  }
  const x0 = col0(m0);
  const m0inv = mat2.transpose(m0);
  const diff = mat2.mul(m1, m0inv);
  const theta = mat2.angle(diff);
  const mTheta = mat2.pow(diff, s.t); // (M1 M0⁻¹)^t = M_tθ
  const slerp = mat2.slerp(m0, m1, s.t);
  return {
    m0,
    m1,
    mt,
    xt,
    yt,
    lenX,
    lenY,
    angleXY: collapsed ? null : angleBetween(xt, yt),
    dirX: collapsed ? 0 : toDegrees(complex.arg(z(xt))),
    collapsed,
    chord,
    chordParts: partAngles(chord),
    arc,
    arcParts: partAngles(arc),
    chordTurn: collapsed ? 0 : angleBetween(x0, xt),
    slerpTurn: angleBetween(x0, col0(slerp)),
    slerp,
    m0inv,
    diff,
    theta: toDegrees(theta),
    thetaPrinted: toDegrees(mat2.anglePrinted(diff)),
    mTheta,
    result: mat2.mul(mTheta, m0),
    opposite: Math.abs(Math.abs(toDegrees(theta)) - 180) < 1e-9,
  };
}

/** The t whose slerp point is nearest to the direction of (x, y) (for dragging along the arc), in [0, 1]. */
export function tOnArc(m: CircleModel, x: number, y: number): number {
  const span = Math.abs(m.theta);
  if (span < 1e-12 || (x === 0 && y === 0)) return 0;
  // How far round the pointer is from x0, in the arc's own direction, in [0°, 360°).
  let along = angleBetween(col0(m.m0), [x, y]) * (m.theta >= 0 ? 1 : -1);
  if (along < 0) along += 360;
  if (along <= span) return along / span;
  return along - span < 360 - along ? 1 : 0; // outside the arc: the nearer end
}

/** The t whose chord point is nearest to (x, y) (projection onto the chord), in [0, 1]. */
export function tOnChord(m: CircleModel, x: number, y: number): number {
  const a = m.chord[0],
    b = m.chord[m.chord.length - 1];
  const dx = b[0] - a[0],
    dy = b[1] - a[1];
  const d2 = dx * dx + dy * dy;
  if (d2 === 0) return 0;
  return Math.min(1, Math.max(0, ((x - a[0]) * dx + (y - a[1]) * dy) / d2));
}

/** Runs of equal values in `values` (equal as shown, rounded to `digits` decimals): [value, count] pairs in order. */
export function runsOf(values: readonly number[], digits = 2): [number, number][] {
  const runs: [number, number][] = [];
  const k = 10 ** digits;
  for (const v of values) {
    const r = Math.round(v * k) / k;
    const last = runs[runs.length - 1];
    if (last && last[0] === r) last[1]++;
    else runs.push([r, 1]);
  }
  return runs;
}
