// The scenes' ids and their parameter table: pure data, the one source of truth for a scene's
// state. The build step validates the slides' `::: scene` directives against it, the runtime
// validates URL state against it, and the scene skeleton (kit/scene.ts) builds each parameter's
// control from it: the same label, range and step everywhere. Labels and titles are `Text` (Korean
// and English side by side): the control shows this window's (`say`).
import type { Text } from '../i18n/text';

type Vec3 = readonly [number, number, number];

/** One parameter: its type, range, default and the label of its control (both languages). Angles are in degrees, as on the slides. */
export type ParamSpec =
  | {
      readonly type: 'number' | 'integer';
      readonly min: number;
      readonly max: number;
      readonly step: number;
      readonly default: number;
      readonly label: Text;
      /** 'deg': an angle in degrees, kept on its step (a URL's 45.5 is 46°, as its slider and the readouts show it). */
      readonly unit?: 'deg';
    }
  | { readonly type: 'boolean'; readonly default: boolean; readonly label: Text }
  | {
      readonly type: 'enum';
      readonly values: readonly string[];
      /** The dropdown's text for each value. */
      readonly labels: Readonly<Record<string, Text>>;
      readonly default: string;
      readonly label: Text;
    }
  | {
      /** Free text (a typed expression such as "√2/2, 0, 0, √2/2"): at most `maxLength` characters, no control characters but newlines. */
      readonly type: 'text';
      readonly maxLength: number;
      readonly default: string;
      readonly label: Text;
    }
  | {
      readonly type: 'vec3';
      /** Per-component range: a slider per component stops at these ends. */
      readonly min: Vec3;
      readonly max: Vec3;
      readonly step: number;
      readonly default: Vec3;
      readonly labels: readonly [Text, Text, Text];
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
      readonly label: Text;
    };

export type ParamValue = number | boolean | string | Vec3 | readonly Vec3[];
export type SceneParams = Record<string, ParamValue>;

export interface SceneInfo {
  /** The title, shown as the panel's accessible label. */
  readonly title: Text;
  readonly params: Readonly<Record<string, ParamSpec>>;
}

/** A label in both languages (Korean first, as everywhere: `tr(ko, en)`). */
const L = (ko: string, en: string): Text => ({ ko, en });
/** A label that reads the same in both languages (a symbol: "θ (°)", "t"). */
const sym = (s: string): Text => ({ ko: s, en: s });

const num = (label: Text, min: number, max: number, step: number, d: number) =>
  ({ type: 'number', label, min, max, step, default: d }) as const;
const int = (label: Text, min: number, max: number, d: number) => ({ type: 'integer', label, min, max, step: 1, default: d }) as const;
const deg = (label: Text, min: number, max: number, d: number) => ({ ...num(label, min, max, 1, d), unit: 'deg' }) as const;
const unit = (label: Text, d: number, step = 0.01) => num(label, 0, 1, step, d);
const flag = (label: Text, d = false) => ({ type: 'boolean', label, default: d }) as const;
/** An enum from `{ value: dropdown text }` (in dropdown order). */
const choice = <const V extends string>(label: Text, labels: Readonly<Record<V, Text>>, d: NoInfer<V>) =>
  ({ type: 'enum', label, values: Object.keys(labels) as V[], labels, default: d }) as const;
const vec3 = (labels: readonly [Text, Text, Text], d: Vec3, min: number | Vec3, max: number | Vec3, step: number) => {
  const all = (x: number | Vec3): Vec3 => (typeof x === 'number' ? [x, x, x] : x);
  return { type: 'vec3', labels, default: d, min: all(min), max: all(max), step } as const;
};
/** The three component labels "<prefix>x", "<prefix>y", "<prefix>z" (a symbol prefix, the same in both languages). */
const xyz = (ko: (c: string) => string, en: (c: string) => string) =>
  (['x', 'y', 'z'] as const).map((c) => L(ko(c), en(c))) as unknown as readonly [Text, Text, Text];
const text = (label: Text, d: string, maxLength = 200) => ({ type: 'text', label, default: d, maxLength }) as const;
/** `count` points (a fixed count unless `count` is a [min, max] range), each component in [min[i], max[i]]. */
const pointList = (label: Text, d: readonly Vec3[], min: Vec3, max: Vec3, count: number | readonly [number, number] = d.length) => {
  const [minCount, maxCount] = typeof count === 'number' ? [count, count] : count;
  return { type: 'points', label, default: d, min, max, minCount, maxCount } as const;
};
const EULER_ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'] as const;
const same = <const V extends string>(values: readonly V[]) => Object.fromEntries(values.map((v) => [v, sym(v)])) as Record<V, Text>;
const VIEW = L('보기', 'View');
const LONG_WAY = L('먼 길 (q₁ → −q₁)', 'Long way (q₁ → −q₁)');
const ROT_Y = L('y축 회전 θ (°)', 'y rotation θ (°)');
const AXIS = xyz(
  (c) => `축 ${c}`,
  (c) => `Axis ${c}`,
);
const P_XYZ = xyz(
  (c) => `p 의 ${c}`,
  (c) => `p: ${c}`,
);
const keyXyz = (k: string) =>
  xyz(
    (c) => `${k} ${c} (°)`,
    (c) => `${k} ${c} (°)`,
  );

export const SCENES = {
  'angle-2d': {
    title: L('2D 각도: 결합과 보간', '2D angles: concatenation and interpolation'),
    params: {
      mode: choice(VIEW, { concat: L('결합: θ 다음 φ', 'Concatenate: θ then φ'), lerp: L('보간: lerp', 'Interpolate: lerp') }, 'concat'),
      theta: deg(sym('θ (°)'), -720, 720, 30),
      phi: deg(sym('φ (°)'), -720, 720, 390),
      t: unit(sym('t'), 0),
      shortest: flag(L('짧은 쪽 보간도', 'Also the short way')),
    },
  },
  'rotation-2d': {
    title: L('2D 회전과 회전 행렬', '2D rotation and the rotation matrix'),
    params: {
      theta: deg(sym('θ (°)'), -360, 360, 30),
      x: num(P_XYZ[0], -1.5, 1.5, 0.01, 1),
      y: num(P_XYZ[1], -1.5, 1.5, 0.01, 0.5),
    },
  },
  'circle-lerp-slerp': {
    title: L('행렬 lerp와 slerp', 'Matrix lerp and slerp'),
    params: {
      mode: choice(
        VIEW,
        {
          lerp: L('행렬 lerp', 'Matrix lerp'),
          chord: L('현 나누기 (lerp)', 'Split the chord (lerp)'),
          slerp: L('호 나누기 (slerp)', 'Split the arc (slerp)'),
          steps: L('slerp 단계', 'Slerp step by step'),
        },
        'lerp',
      ),
      t: unit(sym('t'), 0.5),
      n: int(L('n (등분)', 'n (equal parts)'), 2, 12, 4),
      a0: deg(L('M₀ 각도 (°)', 'Angle of M₀ (°)'), -180, 180, -45),
      a1: deg(L('M₁ 각도 (°)', 'Angle of M₁ (°)'), -180, 180, 90),
      printed: flag(L('인쇄된 atan2 보기', 'Show the printed atan2')),
    },
  },
  'complex-plane': {
    title: L('복소 평면의 단위 복소수', 'Unit complex numbers in the complex plane'),
    params: {
      view: choice(
        VIEW,
        {
          multiply: L('곱셈 = 회전', 'Multiplication = rotation'),
          conjugate: L('켤레와 역', 'Conjugate and inverse'),
          slerp: L('slerp 구성', 'Building slerp'),
          'half-angle': L('half-angle', 'Half angle'),
        },
        'multiply',
      ),
      theta: deg(sym('θ (°)'), -360, 360, 30),
      phi: deg(sym('φ (°)'), -360, 360, 60),
      r: num(sym('r = |z|'), 0.5, 2, 0.01, 1),
      t: unit(sym('t'), 0.5),
    },
  },
  'euler-gimbal': {
    title: L('Euler angle과 gimbal lock', 'Euler angles and gimbal lock'),
    params: {
      order: choice(L('순서 (order)', 'Order'), same(EULER_ORDERS), 'XYZ'),
      kind: choice(L('종류', 'Kind'), { euler: sym('Euler (moving)'), fixed: L('Fixed (고정 축)', 'Fixed (fixed axes)') }, 'euler'),
      a0: deg(sym('a₀ (°)'), -180, 180, 0),
      a1: deg(sym('a₁ (°)'), -180, 180, 0),
      a2: deg(sym('a₂ (°)'), -180, 180, 0),
      demo: choice(
        VIEW,
        {
          none: L('없음', 'None'),
          lock: L('gimbal lock 자세', 'Gimbal lock pose'),
          equivalence: sym('90,90,90 = 0,90,0'),
          ghost: L('ghost (반대 종류)', 'Ghost (the other kind)'),
        },
        'none',
      ),
    },
  },
  'axis-angle': {
    title: L('Axis-angle: Rodrigues 회전', 'Axis–angle: Rodrigues’ rotation'),
    params: {
      theta: deg(L('회전각 θ (°)', 'Rotation θ (°)'), -360, 360, 60),
      // The axis is set by azimuth and elevation (a direction); any length in range is normalised.
      axis: vec3(AXIS, [0, 1, 0], -10, 10, 0.01),
      p: vec3(P_XYZ, [1, 1, 0], -2, 2, 0.05),
    },
  },
  'quaternion-box': {
    title: L('단위 사원수로 회전한 박스', 'A box rotated by a unit quaternion'),
    params: {
      angle: deg(L('각도 θ (°)', 'Angle θ (°)'), -360, 360, 90),
      axis: vec3(
        xyz(
          (c) => `축 r 의 ${c}`,
          (c) => `Axis r: ${c}`,
        ),
        [0, 0, 1],
        -1,
        1,
        0.01,
      ),
      negate: flag(L('−q 사용 (q ↔ −q)', 'Use −q (q ↔ −q)')),
    },
  },
  'quaternion-compose': {
    title: L('사원수 결합: 순서가 중요', 'Composing quaternions: order matters'),
    params: { step: int(L('단계 step (0·1·2)', 'Step (0·1·2)'), 0, 2, 2) },
  },
  'rotate-about-point': {
    title: L('특정 점을 중심으로 회전', 'Rotating about a given point'),
    params: {
      angle: deg(ROT_Y, -180, 180, -45),
      mode: choice(
        VIEW,
        {
          composed: L('나눠서: m2 · m = R·T', 'In two steps: m2 · m = R·T'),
          'at-once': L('한꺼번에: [R | d] = T·R', 'At once: [R | d] = T·R'),
          both: L('둘 다 겹쳐 보기', 'Both overlaid'),
        },
        'both',
      ),
    },
  },
  'slerp-movers': {
    title: L('Slerp 연습: A, B, C', 'Slerp exercise: A, B, C'),
    params: {
      t: unit(sym('v (testValue)'), 0.5),
      mode: choice(
        L('보간 방법', 'Method'),
        {
          slerp: L('slerp (구면 선형)', 'slerp (spherical linear)'),
          nlerp: L('nlerp (lerp 후 정규화)', 'nlerp (lerp, then normalize)'),
          'matrix-lerp': L('행렬 lerp', 'matrix lerp'),
          'euler-lerp': L('Euler 각 lerp (x-y-z)', 'Euler angle lerp (x-y-z)'),
        },
        'slerp',
      ),
      flip: flag(L('내적 < 0 이면 −q (flip)', '−q if the dot product < 0 (flip)'), true),
      negate: flag(L('C 대신 −C (같은 방향)', 'Use −C (same orientation)')),
    },
  },
  'two-vectors': {
    title: L('두 벡터 사이의 사원수', 'The quaternion between two vectors'),
    params: {
      // Directions, set by azimuth and elevation in the scene; any length in range is normalised.
      v1: vec3(
        xyz(
          (c) => `v₁ ${c}`,
          (c) => `v₁ ${c}`,
        ),
        [1, 0, 0],
        -10,
        10,
        0.01,
      ),
      v2: vec3(
        xyz(
          (c) => `v₂ ${c}`,
          (c) => `v₂ ${c}`,
        ),
        [0, 1, 0],
        -10,
        10,
        0.01,
      ),
      formula: choice(
        L('공식', 'Formula'),
        { basic: sym('basic (acos)'), stable: sym('stable (s/2, r/s)'), robust: sym('robust') },
        'basic',
      ),
    },
  },
  'spline-paths': {
    title: L('스플라인 경로', 'Spline paths'),
    params: {
      curve: choice(
        L('위치 곡선', 'Position curve'),
        {
          linear: sym('linear (lerp)'),
          hermite: sym('Hermite'),
          bezier: L('Bézier (4차)', 'Bézier (order 4)'),
          bspline: L('균일 3차 B-spline', 'Uniform cubic B-spline'),
          'catmull-rom': L('Catmull-Rom', 'Catmull–Rom'),
        },
        'catmull-rom',
      ),
      orient: choice(L('오리엔테이션', 'Orientation'), { slerp: L('구간별 slerp', 'Slerp per segment'), squad: sym('squad') }, 'slerp'),
      t: unit(sym('t'), 0, 0.005),
      // Five keyframe positions (uneven segments, zig-zag: the polyline's kinks and speed jumps show), dragged in the scene.
      points: pointList(
        L('제어점', 'Control points'),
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
        L('Hermite 접선', 'Hermite tangents'),
        [5, 5, 5, 5, 5].map((x) => [x, 0, 0] as const),
        [-12, -12, -12],
        [12, 12, 12],
      ),
      others: flag(L('다른 곡선도 흐리게', 'Other curves, faded')),
    },
  },
  homogeneous: {
    title: L('동차 좌표: 점과 벡터', 'Homogeneous coordinates: points and vectors'),
    params: {
      angle: deg(ROT_Y, -180, 180, 45),
      translate: vec3(
        xyz(
          (c) => `이동 d 의 ${c}`,
          (c) => `Translation d: ${c}`,
        ),
        [2, 0, 1],
        [-4, -2, -4],
        [4, 4, 4],
        0.1,
      ),
    },
  },
  hypersphere: {
    title: L('4차원 단위 구: 입체 사영으로 본 단위 사원수', 'The unit sphere in 4D: unit quaternions in stereographic projection'),
    params: {
      view: choice(
        VIEW,
        {
          circle: L('준비 1: 원 → 직선', 'Warm-up 1: circle → line'),
          sphere: L('준비 2: 구 → 평면', 'Warm-up 2: sphere → plane'),
          s3: L('S³ → 3D 공간', 'S³ → 3D space'),
          paths: L('경로: slerp · nlerp', 'Paths: slerp · nlerp'),
          multiply: L('왼쪽 곱 · 오른쪽 곱', 'Left product · right product'),
          belt: L('벨트 트릭', 'Belt trick'),
        },
        's3',
      ),
      theta: deg(L('회전각 θ (°)', 'Rotation θ (°)'), -720, 720, 90),
      // Any length in range is normalised; a zero axis is no rotation.
      axis: vec3(AXIS, [0, 0, 1], -1, 1, 0.01),
      // A typed q (`?q=w,x,y,z`): normalised with a message when not unit; empty: axis and θ.
      q: text(L('q 입력 (w, x, y, z)', 'Type q (w, x, y, z)'), '', 80),
      both: flag(L('q와 −q 함께 보기', 'Show q and −q together')),
      // The paths view: sphere-paths' first two keys, t and the long way (the same URL keys).
      t: unit(sym('t'), 0.5, 0.005),
      k0: vec3(keyXyz('q₀'), [0, 0, 0], -180, 180, 1),
      k1: vec3(keyXyz('q₁'), [0, 90, 90], -180, 180, 1),
      long: flag(LONG_WAY),
      side: choice(
        L('곱하는 쪽 (p = 축, θ)', 'Multiply on (p = axis, θ)'),
        {
          left: L('p·q (왼쪽: 월드 축)', 'p·q (left: world axes)'),
          right: L('q·p (오른쪽: 로컬 축)', 'q·p (right: local axes)'),
          both: L('둘 다', 'Both'),
        },
        'both',
      ),
      untwist: unit(L('풀기 u', 'Untwist u'), 0),
    },
  },
  'rotation-converter': {
    title: L('회전 변환기: 한 회전을 모든 표현으로', 'Rotation converter: one rotation in every representation'),
    params: {
      // The field last typed into and its text: the rest is computed from them (a link reproduces what was typed).
      form: choice(
        L('입력한 표현', 'Typed representation'),
        {
          'quat-wxyz': L('사원수 (w, x, y, z)', 'Quaternion (w, x, y, z)'),
          'quat-xyzw': L('사원수 (x, y, z, w)', 'Quaternion (x, y, z, w)'),
          mat3: L('3×3 행렬', '3×3 matrix'),
          mat4: L('4×4 행렬', '4×4 matrix'),
          'axis-angle': L('axis-angle', 'Axis–angle'),
          rotvec: L('회전 벡터', 'Rotation vector'),
          euler: L('Euler angle', 'Euler angles'),
        },
        'quat-wxyz',
      ),
      // As long as a field accepts (a full-precision 4×4 is ~220–320 characters): what was typed is what a link keeps.
      value: text(L('입력한 값', 'Typed value'), '1, 0, 0, 0', 600),
      order: choice(L('Euler 순서', 'Euler order'), same(EULER_ORDERS), 'XYZ'),
      kind: choice(
        L('Euler 종류', 'Euler kind'),
        { euler: L('Euler (움직이는 축)', 'Euler (moving axes)'), fixed: L('Fixed (고정 축)', 'Fixed (fixed axes)') },
        'euler',
      ),
      unit: choice(L('각도 단위', 'Angle unit'), { deg: L('도 (°)', 'Degrees (°)'), rad: L('라디안 (rad)', 'Radians (rad)') }, 'deg'),
      layout: choice(
        L('행렬 읽는 순서', 'Matrix order'),
        { row: L('행 우선 (row-major)', 'Row-major'), column: L('열 우선 (column-major, OpenGL)', 'Column-major (OpenGL)') },
        'row',
      ),
      // The forms a slide shows (focused, and on converter.html, every form is shown; "모든 표현 보기" leads there).
      focus: choice(
        L('슬라이드에 보일 표현', 'Forms shown on the slide'),
        {
          all: L('모든 표현', 'Every representation'),
          matrix: L('사원수와 행렬', 'Quaternion and matrices'),
          euler: L('Euler angle과 사원수', 'Euler angles and quaternion'),
        },
        'all',
      ),
    },
  },
  'sphere-paths': {
    title: L('보간 경로: 축 끝이 단위 구 위에 그리는 길', 'Interpolation paths: the trail of the axis tip on the unit sphere'),
    params: {
      t: unit(sym('t'), 0.5, 0.005),
      keys: int(L('키 개수', 'Number of keys'), 2, 4, 2),
      // Key orientations as rotation vectors in degrees (axis · angle), dragged by their axis tips.
      k0: vec3(keyXyz('q₀'), [0, 0, 0], -180, 180, 1),
      k1: vec3(keyXyz('q₁'), [0, 90, 90], -180, 180, 1),
      k2: vec3(keyXyz('q₂'), [90, 0, 0], -180, 180, 1),
      k3: vec3(keyXyz('q₃'), [0, -60, 0], -180, 180, 1),
      order: choice(L('Euler lerp 순서', 'Euler lerp order'), same(EULER_ORDERS), 'XYZ'),
      long: flag(LONG_WAY),
      euler: flag(L('Euler 각 lerp', 'Euler angle lerp'), true),
      matrix: flag(L('행렬 lerp', 'Matrix lerp'), true),
      ortho: flag(L('행렬 lerp + 직교화', 'Matrix lerp + orthonormalization'), false),
      nlerp: flag(sym('nlerp'), true),
      slerp: flag(sym('slerp'), true),
      squad: flag(L('squad (스플라인)', 'squad (spline)'), false),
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
