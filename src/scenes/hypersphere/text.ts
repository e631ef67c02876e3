// What `hypersphere` says, as strings: each view's readout lines (a caption with `$…$` formulas and a
// TeX line) and its note. Numbers with DIGITS decimals (huge ones near −1 as a power of ten), never NaN.
import { quat, type Quat, type Vec3 } from '../../math';
import { fmt, texAngle } from '../kit/format';
import { beltPhase, DRAW_LIMIT, SCALE, type QReading } from './logic';
import { tr } from '../../i18n/text';

/** Decimals of the scene's numbers (readout and labels alike). */
export const DIGITS = 3;

export interface Line {
  readonly caption: string;
  /** null hides the line. */
  readonly tex: string | null;
}

/** Where −1 went: the words of the readout and of the label. */
export const AT_INFINITY = tr('$-1$ 은 무한히 먼 곳', '$-1$ is infinitely far away');

/** A number for TeX: DIGITS decimals, or m × 10^e from 10⁴ up (a point near −1 is far but finite). */
export function num(x: number): string {
  if (Math.abs(x) >= 1e4 && Number.isFinite(x)) {
    const [m, e] = x.toExponential(2).split('e');
    return `${m.replace('-', '−')} \\times 10^{${Number(e)}}`;
  }
  return fmt(x, DIGITS);
}

const list = (xs: readonly number[]) => xs.map(num).join(',\\ ');
/** "(w, x, y, z)" in TeX. */
export const texQuat = (q: Quat): string => `(${list([q.w, q.x, q.y, q.z])})`;
/** "(x, y, z)" in TeX. */
export const texVec = (v: Vec3): string => `(${list(v)})`;

/** The projection of q in TeX: (x, y, z)/(1 + w) = (…), or "at infinity". */
export function texProjection(p: Vec3 | null, name = 'q'): string {
  if (p === null) return `${name} = -1 \\mapsto \\infty`;
  return `${name} \\mapsto ${texVec(p)}`;
}

/** The S³ view's lines: q with θ and θ/2, its projection, and −q (when shown). */
export function s3Lines(r: QReading, both: boolean): Line[] {
  const half = r.theta / 2;
  const qCaption = r.typed
    ? tr(
        `입력한 $q$: $\\theta = ${texAngle(round(r.theta))}$, $\\frac{\\theta}{2} = ${texAngle(round(half))}$`,
        `Typed $q$: $\\theta = ${texAngle(round(r.theta))}$, $\\frac{\\theta}{2} = ${texAngle(round(half))}$`,
      )
    : `$q = (\\cos\\frac{\\theta}{2}, \\sin\\frac{\\theta}{2}\\,\\hat r)$: $\\theta = ${texAngle(r.theta)}$, $\\frac{\\theta}{2} = ${texAngle(half)}$`;
  const far = r.projected === null;
  const pCaption = far
    ? tr(`${AT_INFINITY}: $\\theta = \\pm 360^\\circ$ 에서 $q = -1$`, `${AT_INFINITY}: $q = -1$ at $\\theta = \\pm 360^\\circ$`)
    : tr(
        '사영 $(x, y, z)/(1 + w)$ $= \\tan\\frac{\\theta}{4}\\,\\hat r$',
        'Projection $(x, y, z)/(1 + w)$ $= \\tan\\frac{\\theta}{4}\\,\\hat r$',
      );
  const lines: Line[] = [
    { caption: qCaption, tex: `q = ${texQuat(r.q)}` },
    { caption: pCaption, tex: texProjection(r.projected) },
  ];
  const neg = quat.negate(r.q);
  const np = negProjection(r.q);
  lines.push({
    caption: tr(`$-q = ${texQuat(neg)}$: 다른 점, 같은 회전`, `$-q = ${texQuat(neg)}$: another point, the same rotation`),
    tex: both ? `-q \\mapsto ${np === null ? '\\infty' : texVec(np)}` : null,
  });
  return lines;
}

/** −q's projection: −v/(1 − w) (null at q = 1, where −q = −1). */
function negProjection(q: Quat): Vec3 | null {
  const d = 1 - q.w;
  if (d <= 0) return null;
  return [-q.x / d, -q.y / d, -q.z / d];
}

/** θ of a typed q to two decimals (fmtAngle's own rounding). */
const round = (x: number) => Math.round(x * 100) / 100;

/** The S³ view's note: what the input needed, and the double cover's landmarks. */
export function s3Note(r: QReading): string {
  const parts: string[] = [];
  if (r.note) parts.push(r.note);
  const a = Math.abs(r.theta);
  if (!r.typed && a === 360)
    parts.push(
      tr(
        '박스는 제자리인데 $q = -1$: 한 바퀴로는 $q$ 가 돌아오지 않습니다.',
        'The box is back where it started, but $q = -1$: one turn does not bring $q$ back.',
      ),
    );
  else if (!r.typed && a === 720)
    parts.push(
      tr('두 바퀴 (720°) 에서 $q = 1$ 로 돌아옴: 박스는 두 번 돎.', 'After two turns (720°), $q = 1$ again: the box has turned twice.'),
    );
  else if (!r.typed && a === 0) parts.push(tr('$\\theta = 0$: $q = 1$ 은 원점.', '$\\theta = 0$: $q = 1$ is the origin.'));
  else if (r.projected && Math.hypot(...r.projected) * SCALE > DRAW_LIMIT)
    parts.push(
      tr(
        '$-1$ 에 가까움: 점은 그림 가장자리에 그리고 수는 그대로.',
        'Close to $-1$: the point is drawn at the edge of the picture, the numbers are exact.',
      ),
    );
  return parts.join(' ');
}

/** The circle warm-up's lines. */
export function circleLines(thetaDeg: number, re: number, im: number, t: number | null): Line[] {
  return [
    {
      caption: `$z = \\cos\\frac{\\theta}{2} + i\\sin\\frac{\\theta}{2}$, $\\frac{\\theta}{2} = ${texAngle(thetaDeg / 2)}$`,
      tex: `z = ${num(re)} ${im < 0 ? '-' : '+'} ${num(Math.abs(im))}\\,i`,
    },
    {
      caption:
        t === null
          ? `${AT_INFINITY}`
          : tr(
              '$-1$ 에서 직선으로: $\\frac{\\operatorname{Im} z}{1 + \\operatorname{Re} z} = \\tan\\frac{\\theta}{4}$',
              'From $-1$ onto the line: $\\frac{\\operatorname{Im} z}{1 + \\operatorname{Re} z} = \\tan\\frac{\\theta}{4}$',
            ),
      tex: t === null ? 'z = -1 \\mapsto \\infty' : `z \\mapsto ${num(im)} / (1 + ${num(re)}) = ${num(t)}`,
    },
  ];
}

/** The sphere warm-up's lines. */
export function sphereLines(thetaDeg: number, p: Vec3, plane: readonly [number, number] | null): Line[] {
  return [
    {
      caption: tr(
        `S² 의 점 $[w, x, y]$, $\\frac{\\theta}{2} = ${texAngle(thetaDeg / 2)}$`,
        `Point $[w, x, y]$ of S², $\\frac{\\theta}{2} = ${texAngle(thetaDeg / 2)}$`,
      ),
      tex: `[w, x, y] = ${texVec(p)}`,
    },
    {
      caption: plane === null ? AT_INFINITY : tr('평면 $w = 0$ 으로: $(x, y)/(1 + w)$', 'Onto the plane $w = 0$: $(x, y)/(1 + w)$'),
      tex: plane === null ? '[-1, 0, 0] \\mapsto \\infty' : `(${list(plane)})`,
    },
  ];
}

/** The paths view's lines: the keys, slerp and nlerp at t, and the angle turned. */
export function pathLines(a: Quat, b: Quat, s: Quat, n: Quat, t: number, turn: number, long: boolean): Line[] {
  return [
    {
      caption: tr(
        `키 (sphere-paths 와 같음) · 도는 각 ${fmt(turn, 1)}°${long ? ' (먼 길)' : ''}`,
        `Keys (as in the interpolation paths) · angle turned ${fmt(turn, 1)}°${long ? ' (long way)' : ''}`,
      ),
      tex: `q_0 = ${texQuat(a)}`,
    },
    { caption: '', tex: `${long ? '-q_1' : 'q_1'} = ${texQuat(b)}` },
    {
      caption: tr(`$t = ${fmt(t, 2)}$: 같은 호, 점은 같은 $t$ 간격`, `$t = ${fmt(t, 2)}$: the same arc, points at equal steps of $t$`),
      tex: `\\text{slerp} = ${texQuat(s)}`,
    },
    { caption: '', tex: `\\text{nlerp} = ${texQuat(n)}` },
  ];
}

/** The multiplication view's lines. */
export function multiplyLines(p: Quat, side: string): Line[] {
  const which =
    side === 'left'
      ? tr('왼쪽 곱 $p\\,q$', 'Left product $p\\,q$')
      : side === 'right'
        ? tr('오른쪽 곱 $q\\,p$', 'Right product $q\\,p$')
        : tr('$p\\,q$ (청록) 과 $q\\,p$ (주황)', '$p\\,q$ (teal) and $q\\,p$ (orange)');
  return [
    {
      caption: tr(`${which}: 모든 점이 원을 따라 (Clifford 평행 원)`, `${which}: every point moves along a circle (Clifford parallels)`),
      tex: `p = ${texQuat(p)}`,
    },
  ];
}

/** What the two products mean for a rotated body (chapter 10's world vs local axes). */
export const MULTIPLY_NOTE = tr(
  '$p\\,q$ 는 $q$ 다음에 $p$: 월드 축으로 돌리기. $q\\,p$ 는 $p$ 먼저: 박스 자신의 (로컬) 축으로 돌리기.',
  '$p\\,q$ is $q$, then $p$: turning about the world axes. $q\\,p$ is $p$ first: turning about the box’s own (local) axes.',
);

/** The belt view's lines and note: the box's q, how far the ribbon is from flat, what 풀기 can do at θ. */
export function beltLines(thetaDeg: number, box: Quat, twist: number, u: number): Line[] {
  return [
    {
      caption: tr(
        `박스: $x$ 축 (리본 방향) 으로 $\\theta = ${texAngle(thetaDeg)}$ · 풀기 $u = ${fmt(u, 2)}$`,
        `Box: $\\theta = ${texAngle(thetaDeg)}$ about the $x$ axis (along the ribbon) · untwist $u = ${fmt(u, 2)}$`,
      ),
      tex: `q_{\\text{${tr('박스', 'box')}}} = ${texQuat(box)}`,
    },
    {
      caption: tr('리본의 비틀림: 리본이 벽에서 가장 많이 돈 각', 'Twist of the ribbon: the largest angle it turns from the wall'),
      tex: `${fmt(twist, 1)}^\\circ`,
    },
  ];
}

/** The belt view's note. */
export function beltNote(thetaDeg: number, u: number): string {
  const phase = beltPhase(thetaDeg);
  if (phase === 'untwist-720')
    return u >= 1
      ? tr(
          '720°: 박스를 돌리지 않고 리본만 움직여 평평하게 풀렸습니다 ($q = 1$).',
          '720°: without turning the box, only moving the ribbon, it has come out flat ($q = 1$).',
        )
      : tr(
          '720° ($q = 1$): 풀기를 누르면 박스는 그대로, 리본만 움직여 평평해집니다.',
          '720° ($q = 1$): press Untwist: the box stays, only the ribbon moves, until it lies flat.',
        );
  if (phase === 'try-360')
    return u > 0
      ? tr(
          '360° ($q = -1$): 리본을 움직여도 꼬임이 반대쪽으로 넘어갈 뿐 풀리지 않습니다.',
          '360° ($q = -1$): moving the ribbon only flips the twist to the other side; it never comes out.',
        )
      : tr(
          '360° ($q = -1$): 박스는 제자리지만 리본은 풀 수 없습니다. 풀기로 시도해 보세요.',
          '360° ($q = -1$): the box is back where it started, but the ribbon cannot be untwisted. Try it with Untwist.',
        );
  return tr(
    '풀기는 $\\theta = \\pm 360^\\circ$ (풀리지 않음) 와 $\\pm 720^\\circ$ (풀림) 에서.',
    'Untwist works at $\\theta = \\pm 360^\\circ$ (it does not come out) and $\\pm 720^\\circ$ (it does).',
  );
}
