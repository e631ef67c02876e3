// Scene `quaternion-compose` (@slide compose-world-local): Y 45° then X 90° against the reverse
// order, side by side (two sub-viewports of one canvas, one shared camera): q_x q_y (Y first) on
// the left, q_y q_x (X first) on the right. Step 0 → 1 → 2 applies one rotation at a time about the
// fixed world axes (drawn through the box centre), with the previous state as a ghost.
import type { MountScene } from '../types';
import { defineScene } from '../kit/scene';
import { createStage3D, type Stage3DOptions } from '../kit/3d/stage';
import { ACCENT, PURPLE, textColor } from '../kit/constants';
import { LabelLayer } from '../kit/labels';
import { setProse, texLines } from '../kit/tex';
import { fmt, fmtDeg } from '../kit/format';
import type { Quat } from '../../math';
import { CENTER, composeModel, type ComposeModel, type ComposeSide } from './logic';
import { ComposeFigure } from './figure';
import { DIGITS, describeCompose } from './describe';
import { tr } from '../../i18n/text';

/** The camera's first view and its limits. */
const VIEW: Stage3DOptions = {
  eye: [11, 9.2, 14.3],
  target: [CENTER[0], CENTER[1] - 0.3, CENTER[2]],
  axes: 0,
  grid: 10,
  minDistance: 6,
  maxDistance: 40,
};

/** The play button: 0 → 1 (1.6 s), hold 0.5 s, 1 → 2 (1.6 s). */
const TURN_SECONDS = 1.6;
const HOLD_SECONDS = 0.5;

const texQuat = (q: Quat): string => `(${[q.w, q.x, q.y, q.z].map((c) => fmt(c, DIGITS)).join(',\\ ')})`;

/** "q_x(90°) q_y(45°)" for the factors applied so far (right to left). */
function texProduct(s: ComposeSide): string {
  const f = (axis: string, deg: number) => `q_${axis}(${fmt(deg, deg % 1 ? 1 : 0)}^\\circ)`;
  if (s.first.deg === 0) return 'q';
  if (s.second.deg === 0) return f(s.first.axis, s.first.deg);
  return `${f(s.second.axis, s.second.deg)}\\,${f(s.first.axis, s.first.deg)}`;
}

/** The closing note for progress 0 … 2 (prose, `$…$` inline TeX). */
function noteFor(m: ComposeModel): string {
  const diff = fmtDeg(m.differenceDeg);
  if (m.progress === 0)
    return tr(
      '단계 0: 두 박스 모두 항등 사원수 (1, 0, 0, 0), 아직 회전 없음.',
      'Step 0: both boxes are the identity quaternion (1, 0, 0, 0), not rotated yet.',
    );
  if (m.progress <= 1)
    return tr(
      `단계 1: 첫 번째 회전만 적용 (왼쪽 $q_y$, 오른쪽 $q_x$). 두 박스 차이 ${diff}.`,
      `Step 1: only the first rotation is applied ($q_y$ on the left, $q_x$ on the right). The boxes differ by ${diff}.`,
    );
  if (m.progress < 2)
    return tr(
      `단계 2 진행 중: 두 번째 회전을 왼쪽에 곱함 (먼저 적용한 것이 오른쪽). 차이 ${diff}.`,
      `Step 2 in progress: the second rotation is multiplied on the left (the one applied first stays on the right). Difference ${diff}.`,
    );
  return tr(
    `$q_x q_y \\neq q_y q_x$: $z$ 성분의 부호만 다르지만 다른 회전 (두 박스 사이 ${diff}). cyclone: q = qx; q *= qy;`,
    `$q_x q_y \\neq q_y q_x$: only the sign of $z$ differs, yet they are different rotations (${diff} apart). cyclone: q = qx; q *= qy;`,
  );
}

/** The readout: each side's product so far, and the note. */
function composeReadout(parent: HTMLElement): (m: ComposeModel) => void {
  const lines = texLines(parent, 2);
  lines.note.setAttribute('aria-live', 'polite');
  const [capL, capR] = parent.querySelectorAll<HTMLElement>('.readout-caption');
  capL.style.color = textColor(ACCENT);
  capR.style.color = textColor(PURPLE);
  return (m) => {
    lines.line(
      0,
      tr('왼쪽: Y축 45° 먼저, 그다음 X축 90° (고정된 월드 축)', 'Left: Y 45° first, then X 90° (fixed world axes)'),
      `${texProduct(m.yThenX)} = ${texQuat(m.yThenX.q)}`,
    );
    lines.line(
      1,
      tr('오른쪽: 반대 순서 (X축 90° 먼저, 그다음 Y축 45°)', 'Right: the reverse order (X 90° first, then Y 45°)'),
      `${texProduct(m.xThenY)} = ${texQuat(m.xThenY.q)}`,
    );
    const text = noteFor(m);
    setProse(lines.note, text);
  };
}

export const mount: MountScene = defineScene('quaternion-compose', (kit) => {
  const { host, state } = kit;
  const stage = kit.own(createStage3D(host, VIEW));
  const labels = kit.own(new LabelLayer(host.viewport));
  const fig = kit.own(new ComposeFigure(host, stage, labels));
  const readout = composeReadout(host.readout);

  /** 0 … 2: the step shown, between steps while playing. */
  let progress = state.step;
  const show = (step: number) => (progress = step);
  kit.control('step', {
    before: () => {
      kit.stop();
      show(state.step);
    },
  });
  kit.gui
    .add(
      {
        next: () => {
          const from = Math.floor(progress);
          kit.stop();
          state.step = show((from + 1) % 3);
          kit.changed();
        },
      },
      'next',
    )
    .name(tr('다음 단계 ▸', 'Next step ▸'));
  kit.playButton(tr('▶ 재생 (0 → 1 → 2)', '▶ Play (0 → 1 → 2)'), () => {
    state.step = 2;
    const total = 2 * TURN_SECONDS + HOLD_SECONDS;
    return {
      seconds: total,
      frame(p) {
        const time = p * total;
        progress =
          time < TURN_SECONDS
            ? time / TURN_SECONDS
            : time < TURN_SECONDS + HOLD_SECONDS
              ? 1
              : Math.min(2, 1 + (time - TURN_SECONDS - HOLD_SECONDS) / TURN_SECONDS);
      },
      end: () => show(state.step),
    };
  });

  let model = composeModel(progress);
  return {
    update() {
      model = composeModel(progress);
      fig.update(model);
    },
    readout: () => readout(model),
    describe: () => describeCompose(model),
    render: (renderer, w, h) => fig.render(renderer, w, h),
    theme: () => fig.theme(),
    reset: () => show(state.step),
  };
});
