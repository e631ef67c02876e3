// State → what the `rotation-converter` shows: the field last typed into is read (parse.ts, then
// src/math/forms.ts), and the rotation is written in every other form, with what the converter
// has to say about each (messages.ts) and the lines of code (code.ts). Pure: tested without a browser.
import {
  euler,
  forms,
  mat4,
  quat,
  toDegrees,
  toRadians,
  type EulerKind,
  type EulerOrder,
  type Mat4,
  type Quat,
  type Vec3,
} from '../../math';
import type { FormSettings, Reading, RotationForm } from '../../math/forms';
import { fmtShort } from '../kit/format';
import { SCENES, onStep } from '../catalog';
import { snippets, type Snippet } from './code';
import { FORM_NAMES, fixLabel, issueMessage, type Message } from './messages';
import { parseList, type Item } from './parse';
import { tr } from '../../i18n/text';

export interface ConverterState {
  readonly form: RotationForm;
  readonly value: string;
  readonly order: EulerOrder;
  readonly kind: EulerKind;
  readonly unit: 'deg' | 'rad';
  readonly layout: 'row' | 'column';
}

/** A message with, for a correction, the button that writes the corrected numbers into the field. */
export interface FieldMessage extends Message {
  readonly fix?: { readonly label: string; readonly text: string };
}

/** A field's text read as its form: the reading (null if the text did not parse) and what to say about it. */
export interface FieldReading {
  readonly reading: Reading | null;
  readonly messages: readonly FieldMessage[];
  /** The numbers as read, one list (the paste box stores this). */
  readonly text: string;
}

export interface ConverterModel {
  /** The rotation shown: the source's reading, or the identity when the source is refused. */
  readonly q: Quat;
  /** Whether the source was read (false: every other field shows the identity, and says so). */
  readonly ok: boolean;
  readonly texts: Readonly<Record<RotationForm, string>>;
  readonly messages: Readonly<Record<RotationForm, readonly FieldMessage[]>>;
  readonly code: readonly Snippet[];
  /** The Mover's transform: the rotation at the box's place above the grid. */
  readonly matrix: Mat4;
  /** The rotation as `quaternion-box` parameters: angle (whole degrees, the box's step) about a unit axis. */
  readonly boxQuery: Readonly<Record<string, string>>;
  /** The link's text: "이 회전을 장면에서 보기 (quaternion-box)", saying so when the angle was rounded to the box's step. */
  readonly boxLabel: string;
}

/** Where the Mover's centre sits (as in quaternion-box: the 3×3×3 box clears the ground at any orientation). */
export const BOX_POSITION: Vec3 = [0, 3, 0];

/** The settings of the forms from the state. */
export function settingsOf(s: ConverterState): FormSettings {
  return { order: s.order, kind: s.kind, degrees: s.unit === 'deg', columnMajor: s.layout === 'column' };
}

/** Whether an entry of `form` is an angle (the unit toggle applies to it). */
const isAngle = (form: RotationForm, i: number): boolean => form === 'euler' || form === 'rotvec' || (form === 'axis-angle' && i === 3);

/** An angle typed with its own unit (30°, π/4) in a field of the other unit is converted: "pi/4" in a degree field is 45. */
function valueOf(form: RotationForm, item: Item, i: number, s: FormSettings): number {
  if (!isAngle(form, i)) return item.value;
  if (s.degrees && item.unit === 'rad') return toDegrees(item.value);
  if (!s.degrees && item.unit === 'deg') return toRadians(item.value);
  return item.value;
}

/** Reads a field's text as `form`. */
export function readField(form: RotationForm, text: string, s: FormSettings): FieldReading {
  const parsed = parseList(text);
  if (!parsed.ok) return { reading: null, messages: [{ level: 'error', text: parsed.message }], text };
  const values = parsed.items.map((it, i) => valueOf(form, it, i, s));
  const reading = forms.read(values, form, s);
  const fixText = reading.corrected ? formatValues(reading.corrected, form) : null;
  const messages = reading.issues.map((issue): FieldMessage => {
    const label = fixLabel(issue);
    return { ...issueMessage(issue), ...(label && fixText ? { fix: { label, text: fixText } } : {}) };
  });
  return { reading, messages, text: parsed.text };
}

/** A number in a field: at most 6 decimals, no trailing zeros, never "-0" or NaN. */
/** A number in an editable field: ASCII '-', so the text pastes into code as it is (readouts use −). */
export const fieldNumber = (x: number): string => fmtShort(x, 6).replace('−', '-');

/** A form's numbers as its field shows them: one row per line for matrices, else one line. */
export function formatValues(values: readonly number[], form: RotationForm): string {
  const n = form === 'mat3' ? 3 : form === 'mat4' ? 4 : values.length;
  const cells = values.map(fieldNumber);
  if (n === values.length) return cells.join(', ');
  // Matrices: one row per line, each column padded to one width (the field's font is monospaced).
  const width = Array.from({ length: n }, (_, c) => Math.max(...cells.filter((_cell, i) => i % n === c).map((x) => x.length)));
  const rows: string[] = [];
  for (let r = 0; r < cells.length; r += n)
    rows.push(
      cells
        .slice(r, r + n)
        .map((x, c) => x.padStart(width[c]))
        .join(', '),
    );
  return rows.join('\n');
}

/** The same numbers for a sentence: one line, true minus signs. */
const inText = (values: readonly number[]): string => values.map((x) => fieldNumber(x).replace('-', '−')).join(', ');

/** The quaternion exactly, as a (w, x, y, z) text that reads back bit for bit (shortest round-trip digits). */
export function exactText(q: Quat): string {
  return [q.w, q.x, q.y, q.z].map((c) => String(c === 0 ? 0 : c)).join(', ');
}

/** True when reading `form` depends on the setting: then changing it first re-states the rotation (exactText) instead of re-reading the text. */
export function dependsOn(form: RotationForm, setting: 'order' | 'kind' | 'unit' | 'layout'): boolean {
  if (setting === 'layout') return form === 'mat3' || form === 'mat4';
  if (setting === 'unit') return form === 'euler' || form === 'rotvec' || form === 'axis-angle';
  return form === 'euler';
}

const deg = (rad: number): string => `${fieldNumber(toDegrees(rad)).replace('-', '−')}°`;
/** The same for TeX: "90^\\circ". */
const texDeg = (rad: number): string => deg(rad).replace('°', '^\\circ');

/** Notes on a field that is not the source: q ≡ −q, gimbal lock, the other Euler kind, the identity's axis (prose, `$…$` inline TeX). */
function outputNotes(form: RotationForm, q: Quat, s: FormSettings): FieldMessage[] {
  const neg = quat.negate(q);
  switch (form) {
    case 'quat-wxyz':
      return [
        {
          level: 'note',
          text: tr(
            `$-q = (${inText(forms.write(neg, form, s))})$ 도 같은 회전입니다.`,
            `$-q = (${inText(forms.write(neg, form, s))})$ is the same rotation.`,
          ),
        },
      ];
    case 'quat-xyzw':
      return [
        {
          level: 'note',
          text: tr(
            `부호를 바꾼 (${inText(forms.write(neg, form, s))}) 도 같은 회전입니다.`,
            `With the signs flipped, (${inText(forms.write(neg, form, s))}) is the same rotation.`,
          ),
        },
      ];
    case 'euler':
      return eulerNotes(q, s);
    case 'axis-angle':
      return q.x === 0 && q.y === 0 && q.z === 0
        ? [
            {
              level: 'note',
              text: tr('회전이 없습니다: 축은 아무 방향이나 됩니다 (여기서는 x 축).', 'No rotation: any axis will do (here the x axis).'),
            },
          ]
        : [];
    default:
      return [];
  }
}

/** Below this distance from the lock (|cos a₁| or |sin a₁|) the triple is not unique (rounding of an exact lock). */
export const LOCK_TOLERANCE = 1e-9;
/** Below this the triple is unique but a₀ and a₂ swing with the smallest change of the input. */
export const NEAR_LOCK = 1e-3;

function eulerNotes(q: Quat, s: FormSettings): FieldMessage[] {
  const a = euler.fromQuat(q, s.order, s.kind);
  const d = euler.lockDistance(a, s.order);
  const out: FieldMessage[] = [];
  if (d <= LOCK_TOLERANCE) {
    const c = euler.lockCombination(a, s.order, s.kind);
    out.push({
      level: 'warn',
      text: tr(
        `gimbal lock ($a_1 = ${texDeg(a[1])}$): 이 회전을 주는 $(a_0, a_1, a_2)$ 는 무수히 많습니다. 정해지는 것은 $a_0 ${c.sign > 0 ? '+' : '-'} a_2 = ${texDeg(c.value)}$ 뿐입니다.`,
        `Gimbal lock ($a_1 = ${texDeg(a[1])}$): infinitely many $(a_0, a_1, a_2)$ give this rotation. Only $a_0 ${c.sign > 0 ? '+' : '-'} a_2 = ${texDeg(c.value)}$ is determined.`,
      ),
    });
  } else if (d < NEAR_LOCK) {
    out.push({
      level: 'warn',
      text: tr(
        `gimbal lock 에 가깝습니다 ($a_1 = ${texDeg(a[1])}$): $a_0$ 와 $a_2$ 는 입력이 조금만 바뀌어도 크게 바뀝니다.`,
        `Close to gimbal lock ($a_1 = ${texDeg(a[1])}$): $a_0$ and $a_2$ change a lot with the smallest change of the input.`,
      ),
    });
  }
  const o = euler.convertKind(a, s.order, s.kind);
  const angles = s.degrees ? o.angles.map(deg).join(', ').replace(/-/g, '−') : inText(o.angles);
  const other = `${o.order} ${o.kind === 'euler' ? 'Euler' : 'Fixed'} (${angles})`;
  out.push({ level: 'note', text: tr(`같은 회전: ${other}`, `The same rotation: ${other}`) });
  return out;
}

const emptyRecord = <T>(make: (f: RotationForm) => T): Record<RotationForm, T> =>
  Object.fromEntries(forms.FORMS.map((f) => [f, make(f)])) as Record<RotationForm, T>;

/**
 * The rotation's `quaternion-box` parameters: its axis-angle, q itself (not −q). The box's angle
 * slider moves in whole degrees (a link's angle is put on that step), so the angle is sent rounded
 * to it, and the link's text says so when that changes it.
 */
function boxLink(q: Quat): { query: Record<string, string>; label: string } {
  const { axis, angle } = quat.toAxisAngle(q);
  const r = (x: number) => String(Math.round(x * 1e4) / 1e4 + 0);
  const degrees = toDegrees(angle);
  const shown = onStep(SCENES['quaternion-box'].params.angle, degrees);
  const rounded = Math.abs(shown - degrees) > 1e-6;
  return {
    query: { angle: String(shown + 0), axis: axis.map(r).join(','), negate: 'false' },
    label: tr(
      `이 회전을 장면에서 보기 (quaternion-box${rounded ? `, 각도는 1° 단위: ${fieldNumber(degrees)}° → ${shown}°` : ''})`,
      rounded
        ? `Show in quaternion-box (angle rounded to 1°: ${fieldNumber(degrees)}° → ${shown}°)`
        : 'Show this rotation in the scene (quaternion-box)',
    ),
  };
}

/** Everything the converter shows for `state`. */
export function converterModel(state: ConverterState): ConverterModel {
  const s = settingsOf(state);
  const source = readField(state.form, state.value, s);
  const ok = source.reading?.q != null;
  const q = source.reading?.q ?? quat.identity();
  const texts = emptyRecord((f) => (f === state.form ? state.value : formatValues(forms.write(q, f, s), f)));
  const messages = emptyRecord<readonly FieldMessage[]>((f) =>
    f === state.form ? [...source.messages, ...outputNotes(f, q, s)] : outputNotes(f, q, s),
  );
  if (!ok) {
    const name = FORM_NAMES[state.form];
    const why: FieldMessage = {
      level: 'note',
      text: tr(`${name} 칸을 읽지 못해 항등 회전을 보여 줍니다.`, `The ${name} field could not be read, so the identity is shown.`),
    };
    for (const f of forms.FORMS) messages[f] = f === state.form ? source.messages : [why];
  }
  const matrix = mat4.fromOrientationAndPos(q, BOX_POSITION);
  const box = boxLink(q);
  return { q, ok, texts, messages, code: snippets(q, s.order, s.kind), matrix, boxQuery: box.query, boxLabel: box.label };
}
