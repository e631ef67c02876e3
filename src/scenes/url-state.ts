// Scene state in the URL: `#/N?t=0.5&mode=slerp&axis=1,0,0`. Values are encoded by their schema
// in the catalog; anything that does not fit is dropped quietly (the defaults stand).
import {
  SCENES,
  resolveSceneParams,
  validateSceneParams,
  type ParamSpec,
  type ParamValue,
  type SceneId,
  type SceneParams,
} from './catalog';
import { queryValues, type SceneQuery } from '../deck/state';

const NUMBER = /^-?\d*\.?\d+(e-?\d+)?$/i;
/** "x,y,z" → [x, y, z], or undefined. */
function decodeTriple(raw: string): [number, number, number] | undefined {
  const parts = raw.split(',');
  if (parts.length !== 3 || !parts.every((p) => NUMBER.test(p))) return undefined;
  return [Number(parts[0]), Number(parts[1]), Number(parts[2])];
}

/** Parses one raw query value by its schema, or undefined. */
function decodeValue(spec: ParamSpec, raw: string): ParamValue | undefined {
  switch (spec.type) {
    case 'number':
    case 'integer': {
      if (!NUMBER.test(raw)) return undefined;
      return Number(raw);
    }
    case 'boolean':
      return raw === 'true' || raw === '1' ? true : raw === 'false' || raw === '0' ? false : undefined;
    case 'enum':
    case 'text':
      return raw;
    case 'vec3':
      return decodeTriple(raw);
    case 'points': {
      // "x,y,z;x,y,z;…" (count and ranges are checked by the catalog afterwards).
      const points = raw.split(';').map(decodeTriple);
      return points.every((p) => p !== undefined) ? (points as [number, number, number][]) : undefined;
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
      // A value out of range or of the wrong kind leaves the slide's own value in place.
      if (v !== undefined && validateSceneParams(id, { [k]: v }).length === 0) merged[k] = v;
    }
  }
  return resolveSceneParams(id, merged);
}

const short = (x: number): string => String(Math.round(x * 1e4) / 1e4);

/** The query for `state`: only catalog keys whose value differs from `base`. */
export function queryFromParams(id: SceneId, state: SceneParams, base: SceneParams): Record<string, string> {
  const specs: Record<string, ParamSpec> = SCENES[id].params;
  const out: Record<string, string> = {};
  for (const [k, spec] of Object.entries(specs)) {
    const v = state[k];
    if (v === undefined || JSON.stringify(v) === JSON.stringify(base[k])) continue;
    if (spec.type === 'vec3' && Array.isArray(v)) out[k] = v.map(short).join(',');
    else if (spec.type === 'points' && Array.isArray(v)) out[k] = (v as number[][]).map((p) => p.map(short).join(',')).join(';');
    else if (typeof v === 'number') out[k] = short(v);
    else out[k] = String(v);
  }
  return out;
}
