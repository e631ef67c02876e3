// The scenes' ids and parameter schemas: pure data, shared by the build step (which validates the
// slides' `::: scene` directives) and by the runtime (which validates URL state).

/** One parameter's schema. Angles are given in degrees, as on the slides. */
export type ParamSpec =
  | { readonly type: 'number'; readonly min: number; readonly max: number; readonly default: number }
  | { readonly type: 'integer'; readonly min: number; readonly max: number; readonly default: number }
  | { readonly type: 'boolean'; readonly default: boolean }
  | { readonly type: 'enum'; readonly values: readonly string[]; readonly default: string }
  | { readonly type: 'vec3'; readonly min: number; readonly max: number; readonly default: readonly [number, number, number] };

export type ParamValue = number | boolean | string | readonly [number, number, number];
export type SceneParams = Record<string, ParamValue>;

export interface SceneInfo {
  /** Korean title, shown as the panel's accessible label. */
  readonly title: string;
  readonly params: Readonly<Record<string, ParamSpec>>;
}

const deg = (min: number, max: number, d: number): ParamSpec => ({ type: 'number', min, max, default: d });
const unit = (d: number): ParamSpec => ({ type: 'number', min: 0, max: 1, default: d });
const oneOf = (values: readonly string[], d = values[0]): ParamSpec => ({ type: 'enum', values, default: d });
const vec3 = (d: readonly [number, number, number], min = -10, max = 10): ParamSpec => ({ type: 'vec3', min, max, default: d });
const EULER_ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'] as const;

export const SCENES = {
  'angle-2d': {
    title: '2D 각도: 결합과 보간',
    params: {
      theta: deg(-720, 720, 30),
      phi: deg(-720, 720, 390),
      t: unit(0),
      mode: oneOf(['concat', 'lerp']),
      shortest: { type: 'boolean', default: false },
    },
  },
  'rotation-2d': {
    title: '2D 회전과 회전 행렬',
    params: {
      theta: deg(-360, 360, 30),
      x: { type: 'number', min: -1.5, max: 1.5, default: 1 },
      y: { type: 'number', min: -1.5, max: 1.5, default: 0.5 },
    },
  },
  'circle-lerp-slerp': {
    title: '행렬 lerp 과 slerp',
    params: {
      t: unit(0.5),
      n: { type: 'integer', min: 2, max: 12, default: 4 },
      mode: oneOf(['lerp', 'chord', 'slerp', 'steps']),
      a0: deg(-180, 180, -45),
      a1: deg(-180, 180, 90),
    },
  },
  'complex-plane': {
    title: '복소 평면의 단위 복소수',
    params: {
      theta: deg(-360, 360, 30),
      phi: deg(-360, 360, 60),
      t: unit(0.5),
      view: oneOf(['multiply', 'conjugate', 'slerp', 'half-angle']),
      r: { type: 'number', min: 0.5, max: 2, default: 1 },
    },
  },
  'euler-gimbal': {
    title: 'Euler angle 과 gimbal lock',
    params: {
      order: oneOf(EULER_ORDERS),
      kind: oneOf(['euler', 'fixed']),
      a0: deg(-180, 180, 0),
      a1: deg(-180, 180, 0),
      a2: deg(-180, 180, 0),
      demo: oneOf(['none', 'lock', 'equivalence', 'ghost']),
    },
  },
  'axis-angle': { title: 'Axis-angle: Rodrigues 회전', params: { theta: deg(-360, 360, 60), axis: vec3([0, 1, 0]), p: vec3([1, 1, 0]) } },
  'quaternion-box': {
    title: '단위 사원수로 회전한 박스',
    params: { angle: deg(-360, 360, 90), axis: vec3([0, 0, 1]), negate: { type: 'boolean', default: false } },
  },
  'quaternion-compose': { title: '사원수 결합: 순서가 중요', params: { step: { type: 'integer', min: 0, max: 2, default: 2 } } },
  'rotate-about-point': {
    title: '특정 점을 중심으로 회전',
    params: { angle: deg(-180, 180, -45), mode: oneOf(['composed', 'at-once', 'both'], 'both') },
  },
  'slerp-movers': {
    title: 'Slerp 연습: A, B, C',
    params: {
      t: unit(0.5),
      mode: oneOf(['slerp', 'nlerp', 'matrix-lerp', 'euler-lerp']),
      flip: { type: 'boolean', default: true },
      negate: { type: 'boolean', default: false },
    },
  },
  'two-vectors': {
    title: '두 벡터 사이의 사원수',
    params: { v1: vec3([1, 0, 0]), v2: vec3([0, 1, 0]), formula: oneOf(['basic', 'stable', 'robust']) },
  },
  'spline-paths': {
    title: '스플라인 경로',
    params: {
      curve: oneOf(['linear', 'hermite', 'bezier', 'bspline', 'catmull-rom'], 'catmull-rom'),
      orient: oneOf(['slerp', 'squad']),
      t: unit(0),
    },
  },
  homogeneous: { title: '동차 좌표: 점과 벡터', params: { angle: deg(-180, 180, 45), translate: vec3([2, 0, 1]) } },
} as const satisfies Record<string, SceneInfo>;

export type SceneId = keyof typeof SCENES;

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
    case 'vec3':
      if (!Array.isArray(v) || v.length !== 3 || !v.every(finite)) return `"${name}" must be [x, y, z]`;
      return v.every((c) => c >= spec.min && c <= spec.max) ? null : `"${name}" components must be in [${spec.min}, ${spec.max}]`;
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
