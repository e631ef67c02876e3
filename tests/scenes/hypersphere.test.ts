// Logic of the `hypersphere` scene: the current q (sliders or typed, with its messages), the
// projection's edges (θ = 0, 360°, 720°, near −1, zero and non-unit input), the warm-ups, the
// paths (short and long way, slerp vs nlerp ticks), the multiplication orbits and the belt trick's
// ribbon frames (720° undoes to flat with the box held, 360° never does). No browser.
import { describe, expect, it } from 'vitest';
import { quat, stereo, toDegrees, vec, type Quat, type Vec3 } from '../../src/math';
import {
  beltPhase,
  circleWarmup,
  currentQuat,
  DRAW_LIMIT,
  drawnPoint,
  greatCircle,
  multiplied,
  nlerpAt,
  orbit,
  ORBIT_POINTS,
  parseQuat,
  pathKeys,
  ribbonFrame,
  ribbonFrames,
  ribbonTwist,
  slerpAt,
  sphereWarmup,
  trail,
  turnAngle,
} from '../../src/scenes/hypersphere/logic';
import { beltNote, circleLines, num, pathLines, s3Lines, s3Note, sphereLines } from '../../src/scenes/hypersphere/text';
import { SCENES } from '../../src/scenes/catalog';

const base = { theta: 90, axis: [0, 0, 1] as Vec3, q: '' };
const noNaN = (s: string) => expect(s).not.toMatch(/NaN|undefined|Infinity/);
const allText = (lines: readonly { caption: string; tex: string | null }[]) => lines.map((l) => `${l.caption} ${l.tex ?? ''}`).join(' ');

describe('hypersphere: the current q', () => {
  it('from the sliders: fromAxisAngle(axis, θ) and its projection tan(θ/4)·r̂', () => {
    const r = currentQuat(base);
    expect(r.typed).toBe(false);
    expect(r.note).toBe('');
    expect(r.q.w).toBeCloseTo(Math.SQRT1_2, 15);
    expect(r.projected![2]).toBeCloseTo(Math.tan(Math.PI / 8), 15);
  });

  it('θ = 0, 360°, 720°: at 1 (the origin), at −1 (infinity, said so), back at 1', () => {
    expect(currentQuat({ ...base, theta: 0 }).projected).toEqual([0, 0, 0]);
    const r360 = currentQuat({ ...base, theta: 360 });
    expect(r360.projected).toBeNull();
    expect(drawnPoint(r360.projected, 1.5)).toBeNull();
    const lines = allText(s3Lines(r360, true));
    expect(lines).toContain('무한히 먼 곳');
    noNaN(lines);
    expect(s3Note(r360)).toContain('$q = -1$');
    const r720 = currentQuat({ ...base, theta: 720 });
    expect(vec.length(r720.projected!)).toBeLessThan(1e-15);
    expect(s3Note(r720)).toContain('720°');
    expect(currentQuat({ ...base, theta: -360 }).projected).toBeNull();
  });

  it('near −1: the numbers stay (large, finite), the drawing is pulled in to DRAW_LIMIT', () => {
    const r = currentQuat({ ...base, theta: 359.99 });
    const p = r.projected!;
    expect(p[2]).toBeGreaterThan(1e4);
    expect(p[2]).toBeCloseTo(Math.tan((359.99 * Math.PI) / 720), 2);
    const d = drawnPoint(p, 1.5)!;
    expect(vec.length(d)).toBeCloseTo(DRAW_LIMIT, 12);
    const text = allText(s3Lines(r, true));
    noNaN(text);
    expect(text).toMatch(/10\^\{\d+\}/); // far numbers as powers of ten, not 20 digits
    expect(s3Note(r)).toContain('가장자리');
  });

  it('typed q: unit as given; non-unit normalised with a message; zero → 1 with a message; unreadable → the sliders', () => {
    const unit = currentQuat({ ...base, q: '0, 0, 0, 1' });
    expect(unit.typed).toBe(true);
    expect(unit.note).toBe('');
    expect(unit.theta).toBeCloseTo(180, 12);
    expect(unit.projected).toEqual([0, 0, 1]);
    const big = currentQuat({ ...base, q: '(2, 0, 0, 0)' });
    expect(big.q).toEqual({ w: 1, x: 0, y: 0, z: 0 });
    expect(big.note).toContain('정규화');
    expect(big.note).toContain('2.000');
    const zero = currentQuat({ ...base, q: '0,0,0,0' });
    expect(zero.q).toEqual(quat.identity());
    expect(zero.note).toContain('$q = 0$');
    const minus = currentQuat({ ...base, q: '−1 0 0 0' });
    expect(minus.projected).toBeNull();
    expect(minus.theta).toBeCloseTo(360, 12);
    for (const bad of ['1, 2, 3', 'a, b, c, d', '1,2,3,4,5', 'Infinity,0,0,0', '1e400,0,0,0']) {
      const r = currentQuat({ ...base, q: bad });
      expect(r.typed, bad).toBe(false);
      expect(r.note, bad).toContain('읽을 수 없습니다');
      expect(r.q.w).toBeCloseTo(Math.SQRT1_2, 15);
    }
    expect(parseQuat('  ')).toBeNull();
    const tiny = currentQuat({ ...base, q: '1e-300, 0, 1e-300, 0' });
    expect(quat.norm(tiny.q)).toBeCloseTo(1, 15);
    expect(tiny.note).toContain('10^{-300}');
    noNaN(allText(s3Lines(tiny, true)) + s3Note(tiny));
  });

  it('a zero axis: no rotation, with a message, never NaN', () => {
    const r = currentQuat({ ...base, axis: [0, 0, 0] });
    expect(r.q).toEqual(quat.identity());
    expect(r.note).toContain('축의 길이가 0');
    noNaN(allText(s3Lines(r, true)));
  });

  it('the double cover trail: every point on the axis line; θ = 720° passes through infinity once', () => {
    const axis: Vec3 = [0, 0.6, 0.8];
    const pts = trail(axis, 720, 240);
    expect(pts.filter((p) => p === null)).toHaveLength(1);
    for (const p of pts) if (p) expect(vec.length(vec.cross(p, axis))).toBeLessThan(1e-9 * Math.max(1, vec.length(p)));
    expect(pts[0]).toEqual([0, 0, 0]);
  });

  it('the URL q is a text parameter, empty by default; θ spans −720…720', () => {
    const p = SCENES.hypersphere.params;
    expect(p.q.type).toBe('text');
    expect(p.q.default).toBe('');
    expect([p.theta.min, p.theta.max]).toEqual([-720, 720]);
    // sphere-paths' keys under the same names and defaults: one link carries both
    expect(p.k0.default).toEqual(SCENES['sphere-paths'].params.k0.default);
    expect(p.k1.default).toEqual(SCENES['sphere-paths'].params.k1.default);
  });
});

describe('hypersphere: warm-ups', () => {
  it('circle: 1 ↦ 0, i ↦ 1 (θ = 180°), −1 ↦ infinity (θ = 360°)', () => {
    expect(circleWarmup(0).t).toBe(0);
    expect(circleWarmup(180).t).toBeCloseTo(1, 15);
    expect(circleWarmup(360).t).toBeNull();
    noNaN(allText(circleLines(360, -1, 0, null)));
    expect(allText(circleLines(360, -1, 0, null))).toContain('무한히');
  });

  it('S²: the equator (w = 0) onto the unit circle, the pole −1 to infinity', () => {
    const e = sphereWarmup(180, [1, 1, 5]);
    expect(Math.hypot(...e.plane!)).toBeCloseTo(1, 15);
    expect(e.dir[0]).toBeCloseTo(Math.SQRT1_2, 15);
    expect(sphereWarmup(360, [1, 0, 0]).plane).toBeNull();
    expect(sphereWarmup(90, [0, 0, 1]).dir).toEqual([1, 0]); // no (x, y) direction: x
    noNaN(allText(sphereLines(360, sphereWarmup(360, [1, 0, 0]).p, null)));
  });
});

describe('hypersphere: paths', () => {
  const input = { k0: [0, 0, 0] as Vec3, k1: [0, 90, 90] as Vec3, t: 0.5, long: false };

  it('short way on one hemisphere, the long way through −q₁: 360° minus the short turn', () => {
    const [a, b] = pathKeys(input);
    expect(quat.dot(a, b)).toBeGreaterThanOrEqual(0);
    const [, bl] = pathKeys({ ...input, long: true });
    expect(quat.dot(a, bl)).toBeLessThanOrEqual(0);
    expect(turnAngle(a, b) + turnAngle(a, bl)).toBeCloseTo(360, 10);
    noNaN(allText(pathLines(a, bl, slerpAt(a, bl, 0.5), nlerpAt(a, bl, 0.5), 0.5, turnAngle(a, bl), true)));
  });

  it('nlerp is on slerp’s great circle; slerp’s ticks are evenly spaced, nlerp’s are not', () => {
    const [a, b] = pathKeys(input);
    const circle = greatCircle(a, b, 64);
    expect(circle).toHaveLength(64);
    const n = quat.normalize(quat.sub(b, quat.scale(a, quat.dot(a, b))));
    for (const t of [0.1, 0.3, 0.5, 0.9]) {
      const q = nlerpAt(a, b, t);
      // in the plane of a and b: q = (q·a) a + (q·n) n
      const back = quat.add(quat.scale(a, quat.dot(q, a)), quat.scale(n, quat.dot(q, n)));
      expect(quat.approxEqual(back, q, 1e-12)).toBe(true);
    }
    const steps = (f: (t: number) => Quat) => [0, 1, 2, 3, 4].map((i) => toDegrees(quat.angleBetween(f(i / 5), f((i + 1) / 5))));
    const s = steps((t) => slerpAt(a, b, t));
    const nl = steps((t) => nlerpAt(a, b, t));
    expect(Math.max(...s) - Math.min(...s)).toBeLessThan(1e-9);
    expect(Math.max(...nl) - Math.min(...nl)).toBeGreaterThan(1);
    expect(greatCircle(a, a, 8)).toEqual([]);
    expect(greatCircle(a, quat.negate(a), 8)).toEqual([]);
  });
});

describe('hypersphere: left vs right multiplication', () => {
  it('each orbit is closed at 720°, unit, and left and right orbits differ', () => {
    const axis: Vec3 = [0, 0, 1];
    let differ = 0;
    for (const q of ORBIT_POINTS) {
      const l = orbit('left', axis, q, 32),
        r = orbit('right', axis, q, 32);
      for (const m of [...l, ...r]) expect(quat.norm(m)).toBeCloseTo(1, 14);
      expect(quat.approxEqual(l[0], q, 1e-15)).toBe(true);
      if (!quat.approxEqual(l[8], r[8], 1e-6)) differ++;
    }
    expect(differ).toBeGreaterThan(3);
    // left = about the world's axes (applied after q), right = about q's own axes (applied first)
    const p = quat.fromAxisAngle(axis, 1);
    const q = ORBIT_POINTS[3];
    expect(multiplied('left', p, q)).toEqual(quat.mul(p, q));
    expect(multiplied('right', p, q)).toEqual(quat.mul(q, p));
    for (const m of ORBIT_POINTS.map((x) => stereo.projectS3(x))) expect(m).not.toBeNull();
  });
});

describe('hypersphere: the belt trick', () => {
  const X: Vec3 = [1, 0, 0];

  it('without 풀기 the frames are the quaternion path fromAxisAngle(x, θ·s)', () => {
    for (const th of [90, 360, 720, -720]) {
      for (const s of [0, 0.3, 1])
        expect(quat.approxEqual(ribbonFrame(th, X, 0, s), quat.fromAxisAngle(X, (th * s * Math.PI) / 180), 1e-15)).toBe(true);
    }
    expect(beltPhase(720)).toBe('untwist-720');
    expect(beltPhase(-360)).toBe('try-360');
    expect(beltPhase(359)).toBe('twist');
    // elsewhere 풀기 changes nothing
    expect(ribbonFrame(90, X, 0.7, 0.5)).toEqual(ribbonFrame(90, X, 0, 0.5));
  });

  it('at 720°: the wall end is 1 and the box end is 1 for every u; at u = 1 the whole ribbon is flat', () => {
    for (const th of [720, -720]) {
      for (const u of [0, 0.25, 0.5, 0.75, 1]) {
        const f = ribbonFrames(th, X, u, 48);
        expect(quat.approxEqual(f[0], quat.identity(), 1e-15)).toBe(true);
        expect(toDegrees(quat.angleBetween(f[48], quat.identity()))).toBeLessThan(1e-6);
        expect(quat.norm(f[20])).toBeCloseTo(1, 14);
      }
      expect(ribbonTwist(ribbonFrames(th, X, 0, 48))).toBeCloseTo(180, 6);
      expect(ribbonTwist(ribbonFrames(th, X, 1, 48))).toBeLessThan(1e-6);
    }
    expect(beltNote(720, 1)).toContain('평평');
  });

  it('at 360°: the box end stays −1 for every u and the ribbon never flattens (some frame is turned 180°)', () => {
    for (const u of [0, 0.3, 0.5, 0.8, 1]) {
      const f = ribbonFrames(360, X, u, 96);
      expect(f[96].w).toBeCloseTo(-1, 12);
      expect(ribbonTwist(f)).toBeGreaterThan(175);
    }
    expect(beltNote(360, 0.5)).toContain('풀리지 않습니다');
  });
});

describe('hypersphere: text', () => {
  it('numbers: 3 decimals, a power of ten from 10⁴, never NaN', () => {
    expect(num(0.70710678)).toBe('0.707');
    expect(num(-1.5)).toBe('−1.500');
    expect(num(123456)).toBe('1.23 \\times 10^{5}');
    expect(num(NaN)).toBe('—');
  });
});
