// What the converter says, in Korean and English: one message per issue of a reading (src/math/forms.ts), the
// names of the forms, and the numbers inside messages (enough digits to show how far off they are).
import type { Issue, RotationForm } from '../../math/forms';
import { fmtShort } from '../kit/format';
import { tr } from '../../i18n/text';

/** One line under a field: an error refuses the input, a warning says what was changed to read it, a note only informs. */
export interface Message {
  readonly level: 'error' | 'warn' | 'note';
  readonly text: string;
}

/** Each form's name, as its field's label says it (angle-valued forms add the unit: unitLabel). */
export const FORM_NAMES: Readonly<Record<RotationForm, string>> = {
  'quat-wxyz': tr('사원수 (w, x, y, z)', 'Quaternion (w, x, y, z)'),
  'quat-xyzw': tr('사원수 (x, y, z, w)', 'Quaternion (x, y, z, w)'),
  mat3: tr('3×3 회전 행렬', '3×3 rotation matrix'),
  mat4: tr('4×4 행렬 (회전 부분)', '4×4 matrix (rotation part)'),
  'axis-angle': tr('axis-angle (축 x, y, z, 각도)', 'Axis–angle (axis x, y, z, angle)'),
  rotvec: tr('회전 벡터 (축 · 각도)', 'Rotation vector (axis · angle)'),
  euler: tr('Euler angle (a₀, a₁, a₂)', 'Euler angles (a₀, a₁, a₂)'),
};

/** A number in a message: 6 significant digits, more when it is within 10⁻⁵ of 1 (a norm of 1.0000004 must not read "1"). */
export function num(x: number): string {
  if (!Number.isFinite(x)) return '—';
  const near1 = x !== 1 && Math.abs(Math.abs(x) - 1) < 1e-5;
  const s = String(Number(x.toPrecision(near1 ? 11 : 6)));
  return s === '-0' ? '0' : s.replace('-', '−');
}

/** The unit an angle-valued form's label adds, or ''. */
export function unitLabel(form: RotationForm, degrees: boolean): string {
  if (form !== 'euler' && form !== 'axis-angle' && form !== 'rotvec') return '';
  return degrees ? tr(' · 도', ' · degrees') : tr(' · 라디안', ' · radians');
}

const vec = (v: readonly number[]): string => `(${v.map((c) => fmtShort(c, 4).replace('-', '−')).join(', ')})`;

/** How far a matrix is from orthonormal, as TeX: ‖RᵀR − I‖. */
const NORM = '\\lVert R^TR - I \\rVert';

/** The message of one issue of a reading (prose, `$…$` inline TeX). */
export function issueMessage(issue: Issue): Message {
  switch (issue.code) {
    case 'count':
      return {
        level: 'error',
        text: tr(
          `숫자 ${issue.got}개를 읽었습니다: 이 칸에는 ${issue.expected}개가 필요합니다.`,
          `Read ${issue.got} ${issue.got === 1 ? 'number' : 'numbers'}: this field needs ${issue.expected}.`,
        ),
      };
    case 'not-finite':
      return { level: 'error', text: tr('유한한 숫자만 읽을 수 있습니다.', 'Only finite numbers can be read.') };
    case 'zero-quaternion':
      return {
        level: 'error',
        text: tr(
          '영 사원수 (0, 0, 0, 0) 는 회전이 아닙니다: 길이가 0 이라 $q/|q|$ 로 만들 수 없습니다.',
          'The zero quaternion (0, 0, 0, 0) is not a rotation: its length is 0, so $q/|q|$ does not exist.',
        ),
      };
    case 'non-unit':
      return {
        level: 'warn',
        text: tr(
          `$|q| = ${num(issue.norm)} \\neq 1$: 단위 사원수가 아닙니다. 회전은 $q/|q|$ 로 계산했습니다.`,
          `$|q| = ${num(issue.norm)} \\neq 1$: not a unit quaternion. The rotation was computed from $q/|q|$.`,
        ),
      };
    case 'zero-axis':
      return {
        level: 'error',
        text: tr(
          '회전축이 0 벡터라 축 방향을 정할 수 없습니다: 0 이 아닌 축을 입력하세요.',
          'The rotation axis is the zero vector, so it has no direction: enter a non-zero axis.',
        ),
      };
    case 'axis-length':
      return {
        level: 'warn',
        text: tr(
          `축의 길이가 $${num(issue.length)} \\neq 1$ 입니다: 축을 $r/|r|$ 로 정규화해서 썼습니다.`,
          `The axis has length $${num(issue.length)} \\neq 1$: it was normalized to $r/|r|$.`,
        ),
      };
    case 'not-orthonormal':
      return {
        level: 'warn',
        text: tr(
          `회전 행렬이 아닙니다: $${NORM} = ${num(issue.error)}$, $\\det = ${num(issue.det)}$. 다른 칸은 가장 가까운 회전 (polar decomposition) 으로 계산했습니다.`,
          `Not a rotation matrix: $${NORM} = ${num(issue.error)}$, $\\det = ${num(issue.det)}$. The other fields show the nearest rotation (polar decomposition).`,
        ),
      };
    case 'reflection':
      return {
        level: 'error',
        text: tr(
          `$\\det = ${num(issue.det)} < 0$: 반사(reflection)가 섞인 행렬은 회전으로 바꾸지 않습니다 ($${NORM} = ${num(issue.error)}$).`,
          `$\\det = ${num(issue.det)} < 0$: a matrix that includes a reflection is not turned into a rotation ($${NORM} = ${num(issue.error)}$).`,
        ),
      };
    case 'singular':
      return {
        level: 'error',
        text: tr(
          `$\\det = ${num(issue.det)}$: 역행렬이 없는 (특이) 행렬이라 가장 가까운 회전이 하나로 정해지지 않습니다 ($${NORM} = ${num(issue.error)}$).`,
          `$\\det = ${num(issue.det)}$: the matrix is singular (it has no inverse), so there is no single nearest rotation ($${NORM} = ${num(issue.error)}$).`,
        ),
      };
    case 'translation':
      return {
        level: 'note',
        text: tr(
          `이동 부분 $\\mathbf d = ${vec(issue.t)}$ 는 회전이 아니라서 읽지 않았습니다.`,
          `The translation part $\\mathbf d = ${vec(issue.t)}$ is not a rotation and was not read.`,
        ),
      };
    case 'projective':
      return {
        level: 'note',
        text: tr(
          `마지막 행이 (0, 0, 0, 1) 이 아니라 ${vec(issue.row)} 입니다: 왼쪽 위 3×3 만 읽었습니다.`,
          `The last row is ${vec(issue.row)}, not (0, 0, 0, 1): only the upper-left 3×3 was read.`,
        ),
      };
  }
}

/** What the button that writes the corrected numbers into the field says, per issue (null: no button). */
export function fixLabel(issue: Issue): string | null {
  switch (issue.code) {
    case 'non-unit':
      return tr('q/|q| 로 바꾸기', 'Replace with q/|q|');
    case 'axis-length':
      return tr('정규화한 축으로 바꾸기', 'Use the normalized axis');
    case 'not-orthonormal':
      return tr('가장 가까운 회전으로 바꾸기', 'Replace with the nearest rotation');
    case 'translation':
    case 'projective':
      return tr('회전 부분만 남기기', 'Keep only the rotation part');
    default:
      return null;
  }
}
