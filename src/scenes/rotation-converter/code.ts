// The rotation as a line of code for the libraries students use, each in its own argument order:
// cyclone Quaternion(r, i, j, k), three.js Quaternion(x, y, z, w) and Euler(x, y, z, order), glm
// quat(w, x, y, z), SciPy Rotation.from_quat([x, y, z, w]). Pure.
import { euler, type EulerKind, type EulerOrder, type Quat, type Vec3 } from '../../math';
import { tr } from '../../i18n/text';

export interface Snippet {
  readonly id: 'cyclone' | 'three-quaternion' | 'three-euler' | 'glm' | 'scipy';
  /** The library, as the copy button names it. */
  readonly label: string;
  readonly code: string;
  /** What the line means in the converter's terms (e.g. which of our orders three.js's order is). */
  readonly note: string;
}

/** A number for code: 12 significant digits, no trailing zeros, −0 and rounding noise (< 1e-12) as 0. */
export function codeNumber(x: number): string {
  if (!Number.isFinite(x) || Math.abs(x) < 1e-12) return '0';
  return String(Number(x.toPrecision(12)));
}

const list = (xs: readonly number[]): string => xs.map(codeNumber).join(', ');

/** three.js Euler: angles about x, y, z (radians) and the order of an intrinsic rotation (three's Euler is intrinsic, Tait-Bryan only). */
export function threeEuler(q: Quat, order: EulerOrder, kind: EulerKind): { angles: Vec3; order: EulerOrder; note: string } {
  const other = kind === 'euler' ? 'fixed' : 'euler';
  const intrinsic = euler.isProper(order) ? 'XYZ' : kind === 'euler' ? order : euler.reverseOrder(order);
  const a = euler.fromQuat(q, intrinsic, 'euler');
  const perAxis = [0, 0, 0];
  for (let i = 0; i < 3; i++) perAxis['XYZ'.indexOf(intrinsic[i])] = a[i];
  const same = tr(
    `이 변환기의 ${intrinsic} euler (= ${euler.reverseOrder(intrinsic)} fixed)`,
    `this converter's ${intrinsic} euler (= ${euler.reverseOrder(intrinsic)} fixed)`,
  );
  const note = euler.isProper(order)
    ? tr(
        `three.js 에는 ${order} 같은 proper Euler 순서가 없어 '${intrinsic}' 로 적었습니다: ${same}, 라디안.`,
        `three.js has no proper Euler order such as ${order}, so it is written as '${intrinsic}': ${same}, radians.`,
      )
    : tr(
        `three.js '${intrinsic}' = ${same}: 지금 고른 ${order} ${kind} (= ${euler.reverseOrder(order)} ${other}), 라디안.`,
        `three.js '${intrinsic}' = ${same}: the ${order} ${kind} chosen now (= ${euler.reverseOrder(order)} ${other}), radians.`,
      );
  return { angles: [perAxis[0], perAxis[1], perAxis[2]], order: intrinsic, note };
}

/** Every snippet for the unit quaternion q; the three.js Euler one in the chosen Euler order and kind. */
export function snippets(q: Quat, order: EulerOrder, kind: EulerKind): Snippet[] {
  const e = threeEuler(q, order, kind);
  return [
    {
      id: 'cyclone',
      label: 'cyclone',
      code: `Quaternion q(${list([q.w, q.x, q.y, q.z])});`,
      note: 'cyclone: Quaternion(r, i, j, k), r = w',
    },
    {
      id: 'three-quaternion',
      label: tr('three.js 사원수', 'three.js Quaternion'),
      code: `new THREE.Quaternion(${list([q.x, q.y, q.z, q.w])})`,
      note: tr('three.js: (x, y, z, w) 순서, w 가 마지막', 'three.js: (x, y, z, w) order, w last'),
    },
    { id: 'three-euler', label: 'three.js Euler', code: `new THREE.Euler(${list(e.angles)}, '${e.order}')`, note: e.note },
    {
      id: 'glm',
      label: 'glm',
      code: `glm::quat(${list([q.w, q.x, q.y, q.z])})`,
      note: tr('glm: quat(w, x, y, z), w 가 먼저', 'glm: quat(w, x, y, z), w first'),
    },
    {
      id: 'scipy',
      label: 'SciPy',
      code: `Rotation.from_quat([${list([q.x, q.y, q.z, q.w])}])`,
      note: tr('SciPy: from_quat 은 (x, y, z, w) 순서 (scalar-last)', 'SciPy: from_quat takes (x, y, z, w) order (scalar-last)'),
    },
  ];
}
