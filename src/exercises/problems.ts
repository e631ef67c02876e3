// The lecture's "다음을 계산하시오" exercises as problem generators. Every expected value and every
// number of the worked solutions comes from src/math; variant 0 is the slide's own numbers, other
// variants come from a seeded RNG (so a seed always gives the same problem). The builders live in
// problems-quat.ts and problems-pairs.ts, their shared parts in problem-parts.ts.
import { vec, type Vec3 } from '../math';
import type { ExerciseId } from './catalog';
import { ANGLES, AXIS_NAMES } from './problem-parts';
import type { Built, Problem, ProblemData, Turn } from './problem-types';
import { buildAngleLerp, buildTwoVectors, friendlyPairBuckets } from './problems-pairs';
import { buildBasics, buildCompose, buildFromAxisAngle, buildRotateVector, integerNormQuatList } from './problems-quat';
import { int, mulberry32, pick, type Rng } from './rng';

export type { Problem, ProblemData, Step, Turn } from './problem-types';

// ---------------------------------------------------------------------------------------------
// Variants

const SLIDE: { readonly [K in ExerciseId]: Extract<ProblemData, { id: K }> } = {
  'quat-basics': { id: 'quat-basics', q: { w: 2, x: 2, y: 0, z: 1 } },
  'quat-rotate-vector': { id: 'quat-rotate-vector', axis: [1, 0, -1], angleDeg: 60, p: [1, 1, 1] },
  'quat-from-axis-angle': {
    id: 'quat-from-axis-angle',
    items: [
      { axis: AXIS_NAMES.z, angleDeg: 90, name: 'z' },
      { axis: AXIS_NAMES.y, angleDeg: 60, name: 'y' },
      { axis: AXIS_NAMES.y, angleDeg: 45, name: 'y' },
    ],
  },
  'quat-compose': {
    id: 'quat-compose',
    first: { axis: AXIS_NAMES.y, angleDeg: 45, name: 'y' },
    second: { axis: AXIS_NAMES.x, angleDeg: 90, name: 'x' },
  },
  'angle-lerp': { id: 'angle-lerp', thetaDeg: 30, phiDeg: 390, t: 0.5 },
  'quat-two-vectors': { id: 'quat-two-vectors', v1: [1, 0, 0], v2: [0, 1, 1] },
};

/** Whether the slide's own numbers (variant 0) are the lecture's; the rest are "추가 연습". */
const FROM_LECTURE: { readonly [K in ExerciseId]: boolean } = {
  'quat-basics': true,
  'quat-rotate-vector': true,
  'quat-from-axis-angle': true,
  'quat-compose': true,
  'angle-lerp': true,
  'quat-two-vectors': false,
};

function smallVec(rng: Rng, lo: number, hi: number): Vec3 {
  for (let i = 0; i < 100; i++) {
    const v: Vec3 = [int(rng, lo, hi), int(rng, lo, hi), int(rng, lo, hi)];
    if (v[0] || v[1] || v[2]) return v;
  }
  return [1, 1, 0];
}

function namedTurn(rng: Rng, angles: readonly number[], avoid?: 'x' | 'y' | 'z'): Turn {
  const names = (['x', 'y', 'z'] as const).filter((n) => n !== avoid);
  const name = pick(rng, names);
  return { axis: AXIS_NAMES[name], angleDeg: pick(rng, angles), name };
}

const RANDOM: { readonly [K in ExerciseId]: (rng: Rng) => Extract<ProblemData, { id: K }> } = {
  'quat-basics': (rng) => ({ id: 'quat-basics', q: pick(rng, integerNormQuatList()) }),
  'quat-rotate-vector': (rng) => {
    const axis = smallVec(rng, -1, 1);
    let p = smallVec(rng, -2, 2);
    for (let i = 0; i < 50 && vec.length(vec.cross(axis, p)) < 1e-9; i++) p = smallVec(rng, -2, 2);
    if (vec.length(vec.cross(axis, p)) < 1e-9) {
      // Practically unreachable: an integer vector off the axis.
      const c = vec.cross(axis, [1, 0, 0]);
      p = vec.length(c) > 0 ? c : vec.cross(axis, [0, 1, 0]);
    }
    return { id: 'quat-rotate-vector', axis, angleDeg: pick(rng, [30, 45, 60, 90, 120]), p };
  },
  'quat-from-axis-angle': (rng) => {
    const a = namedTurn(rng, [...ANGLES, -90, -45]);
    const b = namedTurn(rng, ANGLES, a.name);
    const diagonals: Vec3[] = [
      [1, 1, 0],
      [0, 1, 1],
      [1, 0, 1],
      [1, -1, 0],
      [1, 1, 1],
      [0, 1, -1],
    ];
    const c: Turn = { axis: pick(rng, diagonals), angleDeg: pick(rng, [60, 90, 120, 180]) };
    return { id: 'quat-from-axis-angle', items: [a, b, c] };
  },
  'quat-compose': (rng) => {
    const first = namedTurn(rng, [30, 45, 60, 90, 120]);
    const second = namedTurn(rng, [45, 60, 90, 180], first.name);
    return { id: 'quat-compose', first, second };
  },
  'angle-lerp': (rng) => {
    // θ in [0°, 360°) and wrap(φ) within 90° of it, so "reduce φ to [0°, 360°), then lerp" is also
    // the shortest way; φ is a full turn away so the naive lerp spins.
    const theta = 30 * int(rng, 0, 11);
    const deltas = [-60, -30, 0, 30, 60, 90].filter((d) => theta + d >= 0 && theta + d < 360);
    const phi = theta + pick(rng, deltas) + 360 * pick(rng, [1, -1]);
    return { id: 'angle-lerp', thetaDeg: theta, phiDeg: phi, t: pick(rng, [0.5, 0.25, 0.75]) };
  },
  'quat-two-vectors': (rng) => {
    const [v1, v2] = pick(rng, pick(rng, friendlyPairBuckets()));
    return { id: 'quat-two-vectors', v1, v2 };
  },
};

function build(data: ProblemData): Built {
  switch (data.id) {
    case 'quat-basics':
      return buildBasics(data.q);
    case 'quat-rotate-vector':
      return buildRotateVector(data.axis, data.angleDeg, data.p);
    case 'quat-from-axis-angle':
      return buildFromAxisAngle(data.items);
    case 'quat-compose':
      return buildCompose(data.first, data.second);
    case 'angle-lerp':
      return buildAngleLerp(data.thetaDeg, data.phiDeg, data.t);
    case 'quat-two-vectors':
      return buildTwoVectors(data.v1, data.v2);
  }
}

/** The problem of exercise `id` from explicit numbers. */
export function problemFromData(data: ProblemData, seed = 0): Problem {
  return { id: data.id, seed, extra: seed !== 0 || !FROM_LECTURE[data.id], data, ...build(data) };
}

/** The generator of exercise `id`: `rng` null gives the slide's own numbers (variant 0). */
export function generate(id: ExerciseId, rng: Rng | null, seed = 0): Problem {
  const data = rng ? RANDOM[id](rng) : SLIDE[id];
  return problemFromData(data, seed);
}

/** Variant `seed` of exercise `id`: 0 is the slide's problem, anything else a seeded "새 문제". */
export function makeProblem(id: ExerciseId, seed: number): Problem {
  const s = seed >>> 0;
  return s === 0 ? generate(id, null, 0) : generate(id, mulberry32(s), s);
}
