// Scene state in the URL: `#/N?t=0.5&mode=slerp&axis=1,0,0`. Values are encoded by their schema
// in the catalog; anything that does not fit is dropped quietly (the defaults stand).
import {
  SCENES,
  onStep,
  resolveSceneParams,
  validateSceneParams,
  type ParamSpec,
  type ParamValue,
  type SceneId,
  type SceneParams,
} from './catalog';
import { queryValues, type SceneQuery } from '../url/hash';

const NUMBER = /^-?\d*\.?\d+(e[+-]?\d+)?$/i;
/** "x,y,z" → [x, y, z], or undefined. */
function decodeTriple(raw: string): [number, number, number] | undefined {
  const parts = raw.split(',');
  if (parts.length !== 3 || !parts.every((p) => NUMBER.test(p) && Number.isFinite(Number(p)))) return undefined;
  return [Number(parts[0]), Number(parts[1]), Number(parts[2])];
}

const clamp = (x: number, lo: number, hi: number): number => Math.min(hi, Math.max(lo, x));
/** A point with each component clamped to its range. */
const clampPoint = (p: readonly number[], min: readonly number[], max: readonly number[]): [number, number, number] => [
  clamp(p[0], min[0], max[0]),
  clamp(p[1], min[1], max[1]),
  clamp(p[2], min[2], max[2]),
];

/**
 * Parses one raw query value by its schema, or undefined. Numbers outside their range are clamped
 * to it (the ends the slider shows), integers rounded and angles in degrees put on their step
 * (θ = 45.5 is 46°, as its slider and the readouts show it): a link never puts a slider off its end,
 * nor an angle on a value other than the one shown. Other numbers keep their digits (t = 0.1234).
 */
function decodeValue(spec: ParamSpec, raw: string): ParamValue | undefined {
  switch (spec.type) {
    case 'number':
    case 'integer': {
      if (!NUMBER.test(raw)) return undefined;
      const x = Number(raw);
      if (!Number.isFinite(x)) return undefined;
      if (spec.type === 'integer') return clamp(Math.round(x), spec.min, spec.max);
      return spec.unit === 'deg' ? onStep(spec, x) : clamp(x, spec.min, spec.max);
    }
    case 'boolean':
      return raw === 'true' || raw === '1' ? true : raw === 'false' || raw === '0' ? false : undefined;
    case 'enum':
    case 'text':
      return raw;
    case 'vec3': {
      const v = decodeTriple(raw);
      return v && clampPoint(v, spec.min, spec.max);
    }
    case 'points': {
      // "x,y,z;x,y,z;…" (the count is checked by the catalog afterwards).
      const points = raw.split(';').map(decodeTriple);
      return points.every((p) => p !== undefined) ? points.map((p) => clampPoint(p, spec.min, spec.max)) : undefined;
    }
  }
}

/**
 * Params from `base` (the slide's directive) overridden by valid entries of the URL query; of a
 * repeated key, the last valid value counts.
 */
export function paramsFromQuery(id: SceneId, base: unknown, query: Readonly<SceneQuery> | null): SceneParams {
  const specs: Record<string, ParamSpec> = SCENES[id].params;
  const merged: Record<string, unknown> = { ...resolveSceneParams(id, base) };
  for (const k of Object.keys(query ?? {})) {
    const spec = specs[k];
    for (const raw of spec && query ? queryValues(query, k) : []) {
      const v = decodeValue(spec, raw);
      // A value of the wrong kind (or count) leaves the slide's own value in place.
      if (v !== undefined && validateSceneParams(id, { [k]: v }).length === 0) merged[k] = v;
    }
  }
  return resolveSceneParams(id, merged);
}

/** The shortest text that reads back as exactly `x` (a reload puts everything where it was). */
const exact = (x: number): string => String(x);

/** The query for `state`: only catalog keys whose value differs from `base`. */
export function queryFromParams(id: SceneId, state: SceneParams, base: SceneParams): Record<string, string> {
  const specs: Record<string, ParamSpec> = SCENES[id].params;
  const out: Record<string, string> = {};
  for (const [k, spec] of Object.entries(specs)) {
    const v = state[k];
    if (v === undefined || JSON.stringify(v) === JSON.stringify(base[k])) continue;
    if (spec.type === 'vec3' && Array.isArray(v)) out[k] = v.map(exact).join(',');
    else if (spec.type === 'points' && Array.isArray(v)) out[k] = (v as number[][]).map((p) => p.map(exact).join(',')).join(';');
    else if (typeof v === 'number') out[k] = exact(v);
    else out[k] = String(v);
  }
  return out;
}
