// What the `slerp-movers` readout says for each interpolation mode: a caption, the formula (TeX),
// the live numbers and a note. One small function per mode; the numbers come from logic.ts.
import { fmt, fmtDeg, fmtShort } from '../kit/format';
import { quat, type Quat } from '../../math';
import type { SlerpMode, SlerpMoversModel, SlerpState } from './logic';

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
    caption: 'slerp: 두 사원수 사이의 호를 같은 각속도로',
    tex: `q_B = \\tfrac{\\sin(1-t)\\alpha}{\\sin\\alpha}A + \\tfrac{\\sin t\\alpha}{\\sin\\alpha}${cUsed(s, m)},\\ \\ \\alpha = ${fmt((m.alpha * 180) / Math.PI, 1)}^\\circ`,
  }),
  nlerp: (s, m) => ({
    caption: 'nlerp: 직선으로 섞은 뒤 길이를 1 로 (같은 길, 속도는 일정하지 않음)',
    tex: `q_B = \\frac{(1-t)A + t${cUsed(s, m)}}{\\lVert (1-t)A + t${cUsed(s, m)} \\rVert}`,
  }),
  'matrix-lerp': () => ({ caption: '행렬 lerp: 성분마다 섞기 (회전 행렬이 아님)', tex: `M_B = (1-t)R_A + t\\,R_C` }),
  'euler-lerp': (_s, m) => ({
    caption: 'Euler 각 lerp (x-y-z Euler): 각도 세 개를 각각 섞기',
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
      ? '양 끝 ($t = 0, 1$) 에서는 회전 행렬입니다. $t$ 를 움직이면 박스가 줄어들고 찌그러집니다 ($q$ 와 $-q$ 는 같은 행렬이라 flip 과 무관).'
      : `회전이 아님: $\\det = ${fmt(m.det, DIGITS)} \\neq 1$, 축 길이 $\\neq 1$, 축 사이 각 $\\neq 90^\\circ$ → 박스가 줄고 찌그러짐. 회색 윤곽은 slerp 의 $B$.`;
  }
  if (s.mode === 'euler-lerp')
    return `Euler 각 lerp 는 다른 길로 돕니다: slerp 의 $B$ (회색 윤곽) 와 ${fmtDeg(m.vsSlerpDeg)} 차이. flip 은 사원수에만 해당.`;
  if (s.mode === 'nlerp' && !(s.negate && !s.flip)) {
    return `nlerp 는 slerp 와 같은 길이지만 속도가 다름: 같은 $t$ 에서 ${fmtDeg(m.vsSlerpDeg)} 차이 ($${s.negate ? 'A \\cdot (-C)' : 'A \\cdot C'} = ${dot}$).`;
  }
  if (!s.negate) {
    return `$A \\cdot C = ${dot} \\geq 0$: 뒤집을 필요가 없어 이 값에서는 flip 토글이 차이를 만들지 않습니다. "$C$ 대신 $-C$" 를 켜 보세요 (같은 방향, 내적 $< 0$).`;
  }
  if (m.flipped) return `$A \\cdot (-C) = ${dot} < 0$ → $-(-C) = C$ 로 바꿔 짧은 길 (전체 ${fmtDeg(m.pathDeg)}) 로 보간.`;
  return `$A \\cdot (-C) = ${dot} < 0$ 인데 뒤집지 않음 → 먼 길: 전체 ${fmtDeg(m.pathDeg)} 중 ${fmtDeg(m.travelledDeg)} 돌았음 (회색 윤곽 = 짧은 길).`;
}
