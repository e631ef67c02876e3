// What the `slerp-movers` readout says for each interpolation mode: a caption, the formula (TeX),
// the live numbers and a note. One small function per mode; the numbers come from logic.ts.
import { fmt, fmtDeg, fmtShort } from '../kit/format';
import { quat, type Quat } from '../../math';
import type { SlerpMode, SlerpMoversModel, SlerpState } from './logic';
import { tr } from '../../i18n/text';

/** Decimals of the scene's numbers (quaternions, positions, det, lengths; t up to as many); angles in degrees with one. */
export const DIGITS = 3;

const texQuat = (q: Quat, d = DIGITS) => `(${[q.w, q.x, q.y, q.z].map((c) => fmt(c, d)).join(',\\,')})`;
const texDeg3 = (v: readonly number[]) => `(${v.map((c) => `${fmt(c, 1)}^\\circ`).join(',\\ ')})`;

/** The name of the C actually interpolated towards, as TeX (C, −C, or −(−C) = C after the flip). */
function cUsed(s: SlerpState, m: SlerpMoversModel): string {
  const cName = s.negate ? '(-C)' : 'C';
  return m.flipped ? (s.negate ? 'C' : '(-C)') : cName;
}

/** Caption and formula of each mode. */
const FORMULA: Record<SlerpMode, (s: SlerpState, m: SlerpMoversModel) => { caption: string; tex: string }> = {
  slerp: (s, m) => ({
    caption: tr(
      'slerp: 두 사원수 사이의 호를 같은 각속도로',
      'slerp: along the arc between the two quaternions at constant angular velocity',
    ),
    tex: `q_B = \\tfrac{\\sin(1-t)\\alpha}{\\sin\\alpha}A + \\tfrac{\\sin t\\alpha}{\\sin\\alpha}${cUsed(s, m)},\\ \\ \\alpha = ${fmt((m.alpha * 180) / Math.PI, 1)}^\\circ`,
  }),
  nlerp: (s, m) => ({
    caption: tr(
      'nlerp: 직선으로 섞은 뒤 길이를 1 로 (같은 길, 속도는 일정하지 않음)',
      'nlerp: mix along the chord, then scale to length 1 (the same path, not at constant speed)',
    ),
    tex: `q_B = \\frac{(1-t)A + t${cUsed(s, m)}}{\\lVert (1-t)A + t${cUsed(s, m)} \\rVert}`,
  }),
  'matrix-lerp': () => ({
    caption: tr('행렬 lerp: 성분마다 섞기 (회전 행렬이 아님)', 'Matrix lerp: mix entry by entry (not a rotation matrix)'),
    tex: `M_B = (1-t)R_A + t\\,R_C`,
  }),
  'euler-lerp': (_s, m) => ({
    caption: tr('Euler 각 lerp (x-y-z Euler): 각도 세 개를 각각 섞기', 'Euler angle lerp (x-y-z Euler): mix each of the three angles'),
    tex: `\\begin{aligned} \\mathbf e_B &= (1-t)\\,\\mathbf e_A + t\\,\\mathbf e_C = ${texDeg3(m.eulerB)} \\\\ \\mathbf e_A &= ${texDeg3(m.eulerA)} \\\\ \\mathbf e_C &= ${texDeg3(m.eulerC)} \\end{aligned}`,
  }),
};

/** The mode's caption and formula. */
export const formula = (s: SlerpState, m: SlerpMoversModel) => FORMULA[s.mode](s, m);

/** The live numbers: B's quaternion (or the matrix diagnostics) and position at t. */
export function values(s: SlerpState, m: SlerpMoversModel): string {
  const pos = `p_B = C\\,t + A(1-t) = (${m.bPos.map((x) => fmt(x, DIGITS)).join(',\\ ')})`;
  if (s.mode !== 'matrix-lerp') return `t = ${fmtShort(m.t, DIGITS)}:\\ q_B = ${texQuat(m.bQuat ?? quat.identity())} \\\\ ${pos}`;
  const l = m.columnLengths;
  return `t = ${fmtShort(m.t, DIGITS)}:\\ \\det M_B = ${fmt(m.det, DIGITS)},\\ \\angle(x', y') = ${fmt(m.xyAngleDeg, 1)}^\\circ \\\\ (|x'|, |y'|, |z'|) = (${l.map((x) => fmt(x, DIGITS)).join(',\\ ')}) \\\\ ${pos}`;
}

/** The note under the numbers: what to look at in this mode (prose, `$…$` inline TeX). */
export function note(s: SlerpState, m: SlerpMoversModel): string {
  const dot = fmt(m.dot, DIGITS);
  if (s.mode === 'matrix-lerp') {
    return m.isRotation
      ? tr(
          '양 끝 ($t = 0, 1$) 에서는 회전 행렬입니다. $t$ 를 움직이면 박스가 줄어들고 찌그러집니다 ($q$ 와 $-q$ 는 같은 행렬이라 flip 과 무관).',
          'At either end ($t = 0, 1$) it is a rotation matrix. Move $t$ and the box shrinks and skews ($q$ and $-q$ give the same matrix, so flip makes no difference).',
        )
      : tr(
          `회전이 아님: $\\det = ${fmt(m.det, DIGITS)} \\neq 1$, 축 길이 $\\neq 1$, 축 사이 각 $\\neq 90^\\circ$ → 박스가 줄고 찌그러짐. 회색 윤곽은 slerp 의 $B$.`,
          `Not a rotation: $\\det = ${fmt(m.det, DIGITS)} \\neq 1$, axis lengths $\\neq 1$, angles between the axes $\\neq 90^\\circ$ → the box shrinks and skews. The gray outline is slerp's $B$.`,
        );
  }
  const vs = fmtDeg(m.vsSlerpDeg);
  if (s.mode === 'euler-lerp')
    return tr(
      `Euler 각 lerp 는 다른 길로 돕니다: slerp 의 $B$ (회색 윤곽) 와 ${vs} 차이. flip 은 사원수에만 해당.`,
      `Euler angle lerp turns along a different path: ${vs} from slerp's $B$ (the gray outline). Flip applies to quaternions only.`,
    );
  if (s.mode === 'nlerp' && !(s.negate && !s.flip)) {
    const d = `$${s.negate ? 'A \\cdot (-C)' : 'A \\cdot C'} = ${dot}$`;
    return tr(
      `nlerp 는 slerp 와 같은 길이지만 속도가 다름: 같은 $t$ 에서 ${vs} 차이 (${d}).`,
      `nlerp takes the same path as slerp at a different speed: ${vs} apart at the same $t$ (${d}).`,
    );
  }
  if (!s.negate) {
    return tr(
      `$A \\cdot C = ${dot} \\geq 0$: 뒤집을 필요가 없어 이 값에서는 flip 토글이 차이를 만들지 않습니다. "$C$ 대신 $-C$" 를 켜 보세요 (같은 방향, 내적 $< 0$).`,
      `$A \\cdot C = ${dot} \\geq 0$: no flip is needed, so the flip toggle makes no difference here. Turn on "$-C$ instead of $C$" (the same orientation, dot product $< 0$).`,
    );
  }
  const whole = fmtDeg(m.pathDeg);
  if (m.flipped)
    return tr(
      `$A \\cdot (-C) = ${dot} < 0$ → $-(-C) = C$ 로 바꿔 짧은 길 (전체 ${whole}) 로 보간.`,
      `$A \\cdot (-C) = ${dot} < 0$ → replaced by $-(-C) = C$: interpolates the short way (${whole} in all).`,
    );
  return tr(
    `$A \\cdot (-C) = ${dot} < 0$ 인데 뒤집지 않음 → 먼 길: 전체 ${whole} 중 ${fmtDeg(m.travelledDeg)} 돌았음 (회색 윤곽 = 짧은 길).`,
    `$A \\cdot (-C) = ${dot} < 0$ but not flipped → the long way: turned ${fmtDeg(m.travelledDeg)} of ${whole} (gray outline = the short way).`,
  );
}
