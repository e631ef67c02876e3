// A field's text → a list of numbers, with the exercise parser's expressions (√2/2, sqrt(3)/2,
// cos(30), pi/4) and its own messages (Korean or English). Numbers are separated by commas, semicolons,
// newlines or spaces; brackets around a pasted list ([…], {…}, Quaternion(…)) are dropped. Pure.
import { evaluate } from '../../exercises/expr';
import { SCENES } from '../catalog';
import { tr } from '../../i18n/text';

/** A typed number and the unit its expression names: 'deg' (°, acos…), 'rad' (π without °) or 'none'. */
export interface Item {
  readonly value: number;
  readonly unit: 'deg' | 'rad' | 'none';
}

export type ParsedList =
  { readonly ok: true; readonly items: readonly Item[]; readonly text: string } | { readonly ok: false; readonly message: string };

/**
 * The longest text a field accepts (a 4×4 matrix written with expressions fits): the catalog's
 * length of the value kept in the URL, so whatever a field accepts a link keeps.
 */
export const MAX_FIELD_LENGTH = SCENES['rotation-converter'].params.value.maxLength;

const FUNCTION_AT_END = /(?:^|[^a-z])(?:a?sin|a?cos|a?tan|arc(?:sin|cos|tan)|sqrt|abs)$/i;

/** Whether the whitespace between `before` and `after` joins one expression ("1 - 2", "cos 30", "2 *3") rather than separating two numbers ("1 -2"). */
function joins(before: string, after: string, depth: number): boolean {
  if (depth > 0) return true; // inside parentheses
  if (/^[+\-*/^]$/.test(after) || /^[+\-*/^]$/.test(before)) return true;
  if (/[+\-*/^(√]$/.test(before) || FUNCTION_AT_END.test(before)) return true;
  return /^[*/^)°]/.test(after) || /^deg\b/i.test(after);
}

const depthOf = (s: string): number => [...s].reduce((d, c) => d + (c === '(' ? 1 : c === ')' ? -1 : 0), 0);

/** Splits one piece (no commas in it) at the spaces that separate numbers. */
function splitSpaces(piece: string): string[] {
  const words = piece.trim().split(/\s+/).filter(Boolean);
  const out: string[] = [];
  for (const w of words) {
    const last = out[out.length - 1];
    if (last !== undefined && joins(last, w, depthOf(last))) out[out.length - 1] = `${last} ${w}`;
    else out.push(w);
  }
  return out;
}

/** `( … )` around a whole list with a comma at its top level, after a name (`Quaternion q(`, `new THREE.Quaternion(`): the inside, else null. */
function unwrap(text: string): string | null {
  const m = /^[\w\s.:=]*\(([\s\S]*)\)\s*;?\s*$/.exec(text);
  if (!m) return null;
  let depth = 0;
  let comma = false;
  for (const c of m[1]) {
    depth += c === '(' ? 1 : c === ')' ? -1 : 0;
    if (depth < 0) return null;
    if (c === ',' && depth === 0) comma = true;
  }
  return depth === 0 && comma ? m[1] : null;
}

/** The expressions of a list, in order (brackets, a constructor call around it and empty pieces dropped). */
export function splitList(text: string): string[] {
  let t = text.replace(/[[\]{}]/g, ' ').replace(/[，、]/g, ',');
  t = unwrap(t) ?? t;
  return t
    .split(/[,;\n\r\t]+/)
    .flatMap(splitSpaces)
    .filter((s) => s.length > 0);
}

/** Parses every number of a field's text; the first bad one gives the parser's message, with its place in the list. */
export function parseList(text: string): ParsedList {
  if (text.length > MAX_FIELD_LENGTH)
    return {
      ok: false,
      message: tr(`입력이 너무 깁니다 (최대 ${MAX_FIELD_LENGTH}자)`, `The input is too long (at most ${MAX_FIELD_LENGTH} characters)`),
    };
  const parts = splitList(text);
  if (parts.length === 0) return { ok: false, message: tr('값을 입력하세요', 'Enter a value') };
  const items: Item[] = [];
  for (let i = 0; i < parts.length; i++) {
    const r = evaluate(parts[i]);
    if (!r.ok) {
      const shown = parts[i].length > 24 ? `${parts[i].slice(0, 24)}…` : parts[i];
      return { ok: false, message: tr(`${i + 1}번째 값 "${shown}": ${r.message}`, `Value ${i + 1}, "${shown}": ${r.message}`) };
    }
    items.push({ value: r.value, unit: r.angleUnit });
  }
  return { ok: true, items, text: parts.join(', ') };
}

/** What a pasted text names by its constructor: (x, y, z, w) for three.js and SciPy, (w, x, y, z) for cyclone and glm; else null. */
export function pastedOrder(text: string): 'quat-xyzw' | 'quat-wxyz' | null {
  if (/THREE\.Quaternion|from_quat/.test(text)) return 'quat-xyzw';
  if (/glm::quat|\bQuaternion\b/.test(text)) return 'quat-wxyz';
  return null;
}
