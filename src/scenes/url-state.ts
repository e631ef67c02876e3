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

/** Parses one raw query value by its schema, or undefined. */
function decodeValue(spec: ParamSpec, raw: string): ParamValue | undefined {
  switch (spec.type) {
    case 'number':
    case 'integer': {
      if (!/^-?\d*\.?\d+(e-?\d+)?$/i.test(raw)) return undefined;
      return Number(raw);
    }
    case 'boolean':
      return raw === 'true' || raw === '1' ? true : raw === 'false' || raw === '0' ? false : undefined;
    case 'enum':
    case 'text':
      return raw;
    case 'vec3': {
      const parts = raw.split(',');
      if (parts.length !== 3 || !parts.every((p) => /^-?\d*\.?\d+(e-?\d+)?$/i.test(p))) return undefined;
      return [Number(parts[0]), Number(parts[1]), Number(parts[2])];
    }
  }
}

/** Params from `base` (the slide's directive) overridden by valid entries of the URL query. */
export function paramsFromQuery(id: SceneId, base: unknown, query: Readonly<Record<string, string>> | null): SceneParams {
  const specs: Record<string, ParamSpec> = SCENES[id].params;
  const merged: Record<string, unknown> = { ...resolveSceneParams(id, base) };
  for (const [k, raw] of Object.entries(query ?? {})) {
    const spec = specs[k];
    const v = spec ? decodeValue(spec, raw) : undefined;
    // A value out of range or of the wrong kind leaves the slide's own value in place.
    if (v !== undefined && validateSceneParams(id, { [k]: v }).length === 0) merged[k] = v;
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
    else if (typeof v === 'number') out[k] = short(v);
    else out[k] = String(v);
  }
  return out;
}
