// The scenes' ids and their parameter table: pure data, the one source of truth for a scene's
// state. The build step validates the slides' `::: scene` directives against it, the runtime
// validates URL state against it, and the scene skeleton (kit/scene.ts) builds each parameter's
// control from it: the same label, range and step everywhere.

type Vec3 = readonly [number, number, number];

/** One parameter: its type, range, default and the label of its control. Angles are in degrees, as on the slides. */
export type ParamSpec =
  | {
      readonly type: 'number' | 'integer';
      readonly min: number;
      readonly max: number;
      readonly step: number;
      readonly default: number;
      readonly label: string;
      /** 'deg': an angle in degrees, kept on its step (a URL's 45.5 is 46°, as its slider and the readouts show it). */
      readonly unit?: 'deg';
    }
  | { readonly type: 'boolean'; readonly default: boolean; readonly label: string }
  | {
      readonly type: 'enum';
      readonly values: readonly string[];
      /** The dropdown's text for each value. */
      readonly labels: Readonly<Record<string, string>>;
      readonly default: string;
      readonly label: string;
    }
  | {
      /** Free text (a typed expression such as "√2/2, 0, 0, √2/2"): at most `maxLength` characters, no control characters but newlines. */
      readonly type: 'text';
      readonly maxLength: number;
      readonly default: string;
      readonly label: string;
    }
  | {
      readonly type: 'vec3';
      /** Per-component range: a slider per component stops at these ends. */
      readonly min: Vec3;
      readonly max: Vec3;
      readonly step: number;
      readonly default: Vec3;
      readonly labels: readonly [string, string, string];
    }
  | {
      /** A bounded list of 3D points (a curve's control points): edited in the scene (drag handles), no control of its own. */
      readonly type: 'points';
      readonly minCount: number;
      readonly maxCount: number;
      /** Per-component range of every point. */
      readonly min: Vec3;
      readonly max: Vec3;
      readonly default: readonly Vec3[];
      readonly label: string;
    };

export type ParamValue = number | boolean | string | Vec3 | readonly Vec3[];
export type SceneParams = Record<string, ParamValue>;

export interface SceneInfo {
  /** Korean title, shown as the panel's accessible label. */
  readonly title: string;
  readonly params: Readonly<Record<string, ParamSpec>>;
}

const num = (label: string, min: number, max: number, step: number, d: number) =>
  ({ type: 'number', label, min, max, step, default: d }) as const;
const int = (label: string, min: number, max: number, d: number) => ({ type: 'integer', label, min, max, step: 1, default: d }) as const;
const deg = (label: string, min: number, max: number, d: number) => ({ ...num(label, min, max, 1, d), unit: 'deg' }) as const;
const unit = (label: string, d: number, step = 0.01) => num(label, 0, 1, step, d);
const flag = (label: string, d = false) => ({ type: 'boolean', label, default: d }) as const;
/** An enum from `{ value: dropdown text }` (in dropdown order). */
const choice = <const V extends string>(label: string, labels: Readonly<Record<V, string>>, d: NoInfer<V>) =>
  ({ type: 'enum', label, values: Object.keys(labels) as V[], labels, default: d }) as const;
const vec3 = (labels: readonly [string, string, string], d: Vec3, min: number | Vec3, max: number | Vec3, step: number) => {
  const all = (x: number | Vec3): Vec3 => (typeof x === 'number' ? [x, x, x] : x);
  return { type: 'vec3', labels, default: d, min: all(min), max: all(max), step } as const;
};
const text = (label: string, d: string, maxLength = 200) => ({ type: 'text', label, default: d, maxLength }) as const;
/** `count` points (a fixed count unless `count` is a [min, max] range), each component in [min[i], max[i]]. */
const pointList = (label: string, d: readonly Vec3[], min: Vec3, max: Vec3, count: number | readonly [number, number] = d.length) => {
  const [minCount, maxCount] = typeof count === 'number' ? [count, count] : count;
  return { type: 'points', label, default: d, min, max, minCount, maxCount } as const;
};
const EULER_ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'] as const;
const same = <const V extends string>(values: readonly V[]) => Object.fromEntries(values.map((v) => [v, v])) as Record<V, V>;

export const SCENES = {
  'angle-2d': {
    title: '2D 각도: 결합과 보간',
    params: {
      mode: choice('보기', { concat: '결합: θ 다음 φ', lerp: '보간: lerp' }, 'concat'),
      theta: deg('θ (°)', -720, 720, 30),
      phi: deg('φ (°)', -720, 720, 390),
      t: unit('t', 0),
      shortest: flag('짧은 쪽 보간도'),
    },
  },
  'rotation-2d': {
    title: '2D 회전과 회전 행렬',
    params: { theta: deg('θ (°)', -360, 360, 30), x: num('p 의 x', -1.5, 1.5, 0.01, 1), y: num('p 의 y', -1.5, 1.5, 0.01, 0.5) },
  },
  'circle-lerp-slerp': {
    title: '행렬 lerp와 slerp',
    params: {
      mode: choice('보기', { lerp: '행렬 lerp', chord: '현 나누기 (lerp)', slerp: '호 나누기 (slerp)', steps: 'slerp 단계' }, 'lerp'),
      t: unit('t', 0.5),
      n: int('n (등분)', 2, 12, 4),
      a0: deg('M₀ 각도 (°)', -180, 180, -45),
      a1: deg('M₁ 각도 (°)', -180, 180, 90),
      printed: flag('인쇄된 atan2 보기'),
    },
  },
  'complex-plane': {
    title: '복소 평면의 단위 복소수',
    params: {
      view: choice(
        '보기',
        { multiply: '곱셈 = 회전', conjugate: '켤레와 역', slerp: 'slerp 구성', 'half-angle': 'half-angle' },
        'multiply',
      ),
      theta: deg('θ (°)', -360, 360, 30),
      phi: deg('φ (°)', -360, 360, 60),
      r: num('r = |z|', 0.5, 2, 0.01, 1),
      t: unit('t', 0.5),
    },
  },
  'euler-gimbal': {
    title: 'Euler angle과 gimbal lock',
    params: {
      order: choice('순서 (order)', same(EULER_ORDERS), 'XYZ'),
      kind: choice('종류', { euler: 'Euler (moving)', fixed: 'Fixed (고정 축)' }, 'euler'),
      a0: deg('a₀ (°)', -180, 180, 0),
      a1: deg('a₁ (°)', -180, 180, 0),
      a2: deg('a₂ (°)', -180, 180, 0),
      demo: choice(
        '보기',
        { none: '없음', lock: 'gimbal lock 자세', equivalence: '90,90,90 = 0,90,0', ghost: 'ghost (반대 종류)' },
        'none',
      ),
    },
  },
  'axis-angle': {
    title: 'Axis-angle: Rodrigues 회전',
    params: {
      theta: deg('회전각 θ (°)', -360, 360, 60),
      // The axis is set by azimuth and elevation (a direction); any length in range is normalised.
      axis: vec3(['축 x', '축 y', '축 z'], [0, 1, 0], -10, 10, 0.01),
      p: vec3(['p 의 x', 'p 의 y', 'p 의 z'], [1, 1, 0], -2, 2, 0.05),
    },
  },
  'quaternion-box': {
    title: '단위 사원수로 회전한 박스',
    params: {
      angle: deg('각도 θ (°)', -360, 360, 90),
      axis: vec3(['축 r 의 x', '축 r 의 y', '축 r 의 z'], [0, 0, 1], -1, 1, 0.01),
      negate: flag('−q 사용 (q ↔ −q)'),
    },
  },
  'quaternion-compose': { title: '사원수 결합: 순서가 중요', params: { step: int('단계 step (0·1·2)', 0, 2, 2) } },
  'rotate-about-point': {
    title: '특정 점을 중심으로 회전',
    params: {
      angle: deg('y축 회전 θ (°)', -180, 180, -45),
      mode: choice('보기', { composed: '나눠서: m2 · m = R·T', 'at-once': '한꺼번에: [R | d] = T·R', both: '둘 다 겹쳐 보기' }, 'both'),
    },
  },
  'slerp-movers': {
    title: 'Slerp 연습: A, B, C',
    params: {
      t: unit('v (testValue)', 0.5),
      mode: choice(
        '보간 방법',
        { slerp: 'slerp (구면 선형)', nlerp: 'nlerp (lerp 후 정규화)', 'matrix-lerp': '행렬 lerp', 'euler-lerp': 'Euler 각 lerp (x-y-z)' },
        'slerp',
      ),
      flip: flag('내적 < 0 이면 −q (flip)', true),
      negate: flag('C 대신 −C (같은 방향)'),
    },
  },
  'two-vectors': {
    title: '두 벡터 사이의 사원수',
    params: {
      // Directions, set by azimuth and elevation in the scene; any length in range is normalised.
      v1: vec3(['v₁ x', 'v₁ y', 'v₁ z'], [1, 0, 0], -10, 10, 0.01),
      v2: vec3(['v₂ x', 'v₂ y', 'v₂ z'], [0, 1, 0], -10, 10, 0.01),
      formula: choice('공식', { basic: 'basic (acos)', stable: 'stable (s/2, r/s)', robust: 'robust' }, 'basic'),
    },
  },
  'spline-paths': {
    title: '스플라인 경로',
    params: {
      curve: choice(
        '위치 곡선',
        { linear: 'linear (lerp)', hermite: 'Hermite', bezier: 'Bézier (4차)', bspline: '균일 3차 B-spline', 'catmull-rom': 'Catmull-Rom' },
        'catmull-rom',
      ),
      orient: choice('오리엔테이션', { slerp: '구간별 slerp', squad: 'squad' }, 'slerp'),
      t: unit('t', 0, 0.005),
      // Five keyframe positions (uneven segments, zig-zag: the polyline's kinks and speed jumps show), dragged in the scene.
      points: pointList(
        '제어점',
        [
          [-6, 1.5, 1.5],
          [-3.5, 1.5, -2.5],
          [0.5, 1.5, 2],
          [2.5, 1.5, -1.5],
          [6, 1.5, 1],
        ],
        [-8, 0.6, -5],
        [8, 5, 5],
      ),
      // Hermite tangents dp/du, set by hand: all along +x, so the curve differs from Catmull-Rom's automatic ones.
      tangents: pointList(
        'Hermite 접선',
        [5, 5, 5, 5, 5].map((x) => [x, 0, 0] as const),
        [-12, -12, -12],
        [12, 12, 12],
      ),
      others: flag('다른 곡선도 흐리게'),
    },
  },
  homogeneous: {
    title: '동차 좌표: 점과 벡터',
    params: {
      angle: deg('y축 회전 θ (°)', -180, 180, 45),
      translate: vec3(['이동 d 의 x', '이동 d 의 y', '이동 d 의 z'], [2, 0, 1], [-4, -2, -4], [4, 4, 4], 0.1),
    },
  },
  hypersphere: {
    title: '4차원 단위 구: 입체 사영으로 본 단위 사원수',
    params: {
      view: choice(
        '보기',
        {
          circle: '준비 1: 원 → 직선',
          sphere: '준비 2: 구 → 평면',
          s3: 'S³ → 3D 공간',
          paths: '경로: slerp · nlerp',
          multiply: '왼쪽 곱 · 오른쪽 곱',
          belt: '벨트 트릭',
        },
        's3',
      ),
      theta: deg('회전각 θ (°)', -720, 720, 90),
      // Any length in range is normalised; a zero axis is no rotation.
      axis: vec3(['축 x', '축 y', '축 z'], [0, 0, 1], -1, 1, 0.01),
      // A typed q (`?q=w,x,y,z`): normalised with a message when not unit; empty: axis and θ.
      q: text('q 입력 (w, x, y, z)', '', 80),
      both: flag('q와 −q 함께 보기'),
      // The paths view: sphere-paths' first two keys, t and the long way (the same URL keys).
      t: unit('t', 0.5, 0.005),
      k0: vec3(['q₀ x (°)', 'q₀ y (°)', 'q₀ z (°)'], [0, 0, 0], -180, 180, 1),
      k1: vec3(['q₁ x (°)', 'q₁ y (°)', 'q₁ z (°)'], [0, 90, 90], -180, 180, 1),
      long: flag('먼 길 (q₁ → −q₁)'),
      side: choice('곱하는 쪽 (p = 축, θ)', { left: 'p·q (왼쪽: 월드 축)', right: 'q·p (오른쪽: 로컬 축)', both: '둘 다' }, 'both'),
      untwist: unit('풀기 u', 0),
    },
  },
  'rotation-converter': {
    title: '회전 변환기: 한 회전을 모든 표현으로',
    params: {
      // The field last typed into and its text: the rest is computed from them (a link reproduces what was typed).
      form: choice(
        '입력한 표현',
        {
          'quat-wxyz': '사원수 (w, x, y, z)',
          'quat-xyzw': '사원수 (x, y, z, w)',
          mat3: '3×3 행렬',
          mat4: '4×4 행렬',
          'axis-angle': 'axis-angle',
          rotvec: '회전 벡터',
          euler: 'Euler angle',
        },
        'quat-wxyz',
      ),
      // As long as a field accepts (a full-precision 4×4 is ~220–320 characters): what was typed is what a link keeps.
      value: text('입력한 값', '1, 0, 0, 0', 600),
      order: choice('Euler 순서', same(EULER_ORDERS), 'XYZ'),
      kind: choice('Euler 종류', { euler: 'Euler (움직이는 축)', fixed: 'Fixed (고정 축)' }, 'euler'),
      unit: choice('각도 단위', { deg: '도 (°)', rad: '라디안 (rad)' }, 'deg'),
      layout: choice('행렬 읽는 순서', { row: '행 우선 (row-major)', column: '열 우선 (column-major, OpenGL)' }, 'row'),
      // The forms a slide shows (focused, and on converter.html, every form is shown; "모든 표현 보기" leads there).
      focus: choice('슬라이드에 보일 표현', { all: '모든 표현', matrix: '사원수와 행렬', euler: 'Euler angle과 사원수' }, 'all'),
    },
  },
  'sphere-paths': {
    title: '보간 경로: 축 끝이 단위 구 위에 그리는 길',
    params: {
      t: unit('t', 0.5, 0.005),
      keys: int('키 개수', 2, 4, 2),
      // Key orientations as rotation vectors in degrees (axis · angle), dragged by their axis tips.
      k0: vec3(['q₀ x (°)', 'q₀ y (°)', 'q₀ z (°)'], [0, 0, 0], -180, 180, 1),
      k1: vec3(['q₁ x (°)', 'q₁ y (°)', 'q₁ z (°)'], [0, 90, 90], -180, 180, 1),
      k2: vec3(['q₂ x (°)', 'q₂ y (°)', 'q₂ z (°)'], [90, 0, 0], -180, 180, 1),
      k3: vec3(['q₃ x (°)', 'q₃ y (°)', 'q₃ z (°)'], [0, -60, 0], -180, 180, 1),
      order: choice('Euler lerp 순서', same(EULER_ORDERS), 'XYZ'),
      long: flag('먼 길 (q₁ → −q₁)'),
      euler: flag('Euler 각 lerp', true),
      matrix: flag('행렬 lerp', true),
      ortho: flag('행렬 lerp + 직교화', false),
      nlerp: flag('nlerp', true),
      slerp: flag('slerp', true),
      squad: flag('squad (스플라인)', false),
    },
  },
} as const satisfies Record<string, SceneInfo>;

export type SceneId = keyof typeof SCENES;

/** The value a parameter spec describes (vec3 as a mutable triple: the scene's live state). */
type ValueOf<S> = S extends { type: 'number' | 'integer' }
  ? number
  : S extends { type: 'boolean' }
    ? boolean
    : S extends { type: 'enum'; values: readonly (infer V)[] }
      ? V
      : S extends { type: 'vec3' }
        ? [number, number, number]
        : S extends { type: 'points' }
          ? [number, number, number][]
          : S extends { type: 'text' }
            ? string
            : never;

/** Scene `Id`'s live state: one entry per catalog parameter. */
export type SceneState<Id extends SceneId> = {
  -readonly [K in keyof (typeof SCENES)[Id]['params']]: ValueOf<(typeof SCENES)[Id]['params'][K]>;
};

/** The decimals of a slider's step (1 → 0, 0.01 → 2, 0.005 → 3). */
export const stepDigits = (step: number): number => Math.max(0, Math.ceil(-Math.log10(step) - 1e-9));

/**
 * A number on its slider's step (rounded to the step's decimals: 45.5° → 46°, t = 0.115 → 0.12) and
 * clamped to its range: what the slider shows is what the scene computes with. URL state and a
 * finished play end here.
 */
export function onStep(spec: { readonly min: number; readonly max: number; readonly step: number }, x: number): number {
  return Math.min(spec.max, Math.max(spec.min, Number(x.toFixed(stepDigits(spec.step)))));
}

/** True if `id` names a scene. */
export function isSceneId(id: string): id is SceneId {
  return Object.prototype.hasOwnProperty.call(SCENES, id);
}

/** Checks one value against its schema; returns an error message or null. */
function checkValue(name: string, spec: ParamSpec, v: unknown): string | null {
  const finite = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x);
  switch (spec.type) {
    case 'number':
    case 'integer':
      if (!finite(v)) return `"${name}" must be a number`;
      if (spec.type === 'integer' && !Number.isInteger(v)) return `"${name}" must be an integer`;
      if (v < spec.min || v > spec.max) return `"${name}" must be in [${spec.min}, ${spec.max}]`;
      return null;
    case 'boolean':
      return typeof v === 'boolean' ? null : `"${name}" must be true or false`;
    case 'enum':
      return typeof v === 'string' && spec.values.includes(v) ? null : `"${name}" must be one of ${spec.values.join(', ')}`;
    case 'text':
      if (typeof v !== 'string') return `"${name}" must be a string`;
      if (v.length > spec.maxLength) return `"${name}" must be at most ${spec.maxLength} characters`;
      // eslint-disable-next-line no-control-regex
      return /[\u0000-\u0009\u000b-\u001f\u007f]/.test(v) ? `"${name}" must not hold control characters` : null;
    case 'vec3':
      if (!Array.isArray(v) || v.length !== 3 || !v.every(finite)) return `"${name}" must be [x, y, z]`;
      return v.every((c, i) => c >= spec.min[i] && c <= spec.max[i])
        ? null
        : `"${name}" components must be in [${spec.min.join(', ')}] … [${spec.max.join(', ')}]`;
    case 'points': {
      const { minCount: lo, maxCount: hi } = spec;
      if (!Array.isArray(v) || v.length < lo || v.length > hi)
        return `"${name}" must be a list of ${lo === hi ? lo : `${lo}–${hi}`} points`;
      const inRange = (p: unknown) =>
        Array.isArray(p) && p.length === 3 && p.every((c, i) => finite(c) && c >= spec.min[i] && c <= spec.max[i]);
      return v.every(inRange) ? null : `"${name}" points must be [x, y, z] in [${spec.min.join(', ')}] … [${spec.max.join(', ')}]`;
    }
  }
}

/** Validates a params object for scene `id`; returns a list of error messages (empty when valid). */
export function validateSceneParams(id: string, params: unknown): string[] {
  if (!isSceneId(id)) return [`unknown scene "${id}" (known: ${Object.keys(SCENES).join(', ')})`];
  if (typeof params !== 'object' || params === null || Array.isArray(params)) return ['params must be a JSON object'];
  const specs: Record<string, ParamSpec> = SCENES[id].params;
  const errors: string[] = [];
  for (const [name, value] of Object.entries(params)) {
    const spec = specs[name];
    if (!spec) errors.push(`unknown parameter "${name}" for scene "${id}" (known: ${Object.keys(specs).join(', ')})`);
    else {
      const e = checkValue(name, spec, value);
      if (e) errors.push(e);
    }
  }
  return errors;
}

/** Merges valid entries of `given` over the defaults; invalid entries are dropped quietly (URL state). */
export function resolveSceneParams(id: SceneId, given: unknown): SceneParams {
  const specs: Record<string, ParamSpec> = SCENES[id].params;
  const out: Record<string, ParamValue> = {};
  for (const [name, spec] of Object.entries(specs)) out[name] = spec.default;
  if (typeof given === 'object' && given !== null && !Array.isArray(given)) {
    for (const [name, value] of Object.entries(given)) {
      const spec = specs[name];
      if (spec && checkValue(name, spec, value) === null) out[name] = value as ParamValue;
    }
  }
  return out;
}
