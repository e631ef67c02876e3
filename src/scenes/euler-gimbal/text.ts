// The words and formulas of the `euler-gimbal` readout and labels (numbers from logic.ts). The
// three angles are a₀, a₁, a₂ in the order they are applied, as on the slides and in the converter.
import { fmtShort } from '../kit/format';
import type { EulerKind, EulerOrder, Vec3 } from '../../math';
import { tr } from '../../i18n/text';

const PRIMES = ['', '′', '″'];
/** The angles' names: a₀, a₁, a₂. */
export const ANGLE_NAMES = ['a₀', 'a₁', 'a₂'] as const;
/** An angle in degrees with the digits it has, up to four decimals (90 is "90", 89.9999 is "89.9999", not "90"). */
export const angleText = (x: number): string => fmtShort(x, 4);
const AXIS_NAMES = ['x', 'y', 'z'];

export const kindName = (k: EulerKind) => (k === 'euler' ? 'Euler' : 'Fixed');

/** Axis name of a ring: moving axes get primes (x, y′, z″) by their slider, fixed axes are capitals. */
export const ringLetter = (kind: EulerKind, axis: number, slider: number): string =>
  kind === 'euler' ? AXIS_NAMES[axis] + PRIMES[slider] : AXIS_NAMES[axis].toUpperCase();

/** The label of slider i: "a₀: x 축 (°)", "a₁: y′ 축 (°)" (moving axes) or "a₀: 고정 X 축 (°)". */
export function sliderName(order: EulerOrder, kind: EulerKind, i: number): string {
  const a = order[i];
  return kind === 'euler'
    ? tr(`${ANGLE_NAMES[i]}: ${a.toLowerCase()}${PRIMES[i]} 축 (°)`, `${ANGLE_NAMES[i]}: ${a.toLowerCase()}${PRIMES[i]} axis (°)`)
    : tr(`${ANGLE_NAMES[i]}: 고정 ${a} 축 (°)`, `${ANGLE_NAMES[i]}: fixed ${a} axis (°)`);
}

/** "XYZ Euler (moving axes): $R = R_x(30^\circ) R_y(45^\circ) R_z(60^\circ)$", the product in the kind's order. */
export function productCaption(order: EulerOrder, kind: EulerKind, a: Vec3): string {
  const f = (i: number) => `R_${order[i].toLowerCase()}(${angleText(a[i])}^\\circ)`;
  const product = kind === 'euler' ? `${f(0)} ${f(1)} ${f(2)}` : `${f(2)} ${f(1)} ${f(0)}`;
  return `${order} ${kind === 'euler' ? 'Euler (moving axes)' : tr('Fixed (고정 축)', 'Fixed (fixed axes)')}: $R = ${product}$`;
}

/** A ring's label: "a₀ (x)", "a₁ (y′)" (rich text: the index is lowered, as a_1 in the readout). */
export const ringLabel = (slider: number, letter: string): string => `a_${slider} (${letter})`;

/** The lock label: "gimbal lock: a₀, a₂ → 같은 축" (rich text). */
export const lockLabel = (outer: number, inner: number): string =>
  tr(`gimbal lock: a_${outer}, a_${inner} → 같은 축`, `gimbal lock: a_${outer}, a_${inner} → one axis`);

/** "(60, −45, 30)" for plain text. */
export const anglesText = (v: Vec3): string => `(${v.map(angleText).join(', ')})`;

/** One side of the ghost equation as TeX: R^{ZYX}_{Euler}(90°, 90°, 90°). */
export const texSide = (o: EulerOrder, k: EulerKind, v: Vec3): string =>
  `R^{${o}}_{\\text{${kindName(k)}}}(${v.map((x) => angleText(x) + '^\\circ').join(',')})`;
