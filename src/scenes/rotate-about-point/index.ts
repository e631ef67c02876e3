// Scene `rotate-about-point`: @slide rotate-about-point, rotate-about-point-code, set-orientation-once.
// The cyclone box turned about its lower-left corner edge by m2·m = R·T (translate so the corner sits
// on the y axis, then rotate about the origin) against setOrientationAndPos(c, (1.5, 0, 1.5)) =
// [R | d] = T·R "at once" (rotate about the box's own centre, then translate). The unrotated box m
// stays as a ghost; arcs show what swings where. The mode shows one way, the other, or both.
import type { MountScene } from '../types';
import { defineScene } from '../kit/scene';
import { createStage3D, type Stage3DOptions } from '../kit/3d/stage';
import { setObjectMatrix } from '../kit/3d/mover';
import { ACCENT, PURPLE } from '../kit/constants';
import { LabelLayer } from '../kit/labels';
import { setProse, texLines } from '../kit/tex';
import { fmt, texMatrix } from '../kit/format';
import { mat4, type Vec3 } from '../../math';
import { rotateAboutPointModel, type RotateAboutPointModel } from './logic';
import { CornerMarker, Way, ghostBox } from './way';
import { DIGITS, describeRotateAboutPoint } from './describe';
import { say, tr, type Text } from '../../i18n/text';

/** The camera's first view and its limits. */
const VIEW: Stage3DOptions = {
  eye: [3.6, 9.6, 8.4],
  target: [0.7, -0.4, 1.2],
  axes: 4.8,
  grid: 12,
  minDistance: 5,
  maxDistance: 40,
  minHorizontalFov: 60,
};

type Mode = 'composed' | 'at-once' | 'both';
const PLAY_SECONDS = 2;

const texVec = (v: Vec3) => `(${v.map((c) => fmt(c, DIGITS)).join(',\\ ')})`;

/** Each mode's caption and formula. */
const MODE_LINES: Readonly<Record<Mode, { caption: Text; tex(m: RotateAboutPointModel): string }>> = {
  composed: {
    caption: {
      ko: 'm2 * m $= R\\,T$: 먼저 $T$ (꼭짓점 → 원점), 그다음 원점 기준 $R$',
      en: 'm2 * m $= R\\,T$: first $T$ (corner → origin), then $R$ about the origin',
    },
    tex: (m) => `m_2\\,m = R\\,T = ${texMatrix(m.composed, 4, DIGITS)}`,
  },
  'at-once': {
    caption: {
      ko: 'setOrientationAndPos($c$, $\\mathbf d$) $= [R \\mid \\mathbf d] = T\\,R$: 먼저 $R$ (박스 중심), 그다음 $T$',
      en: "setOrientationAndPos($c$, $\\mathbf d$) $= [R \\mid \\mathbf d] = T\\,R$: first $R$ (about the box's center), then $T$",
    },
    tex: (m) => `[R \\mid \\mathbf d] = T\\,R = ${texMatrix(m.atOnce, 4, DIGITS)}`,
  },
  both: {
    caption: {
      ko: '회전 부분 $R$ 은 같고, 마지막 열(이동)만 다름: $R\\mathbf d$ 대 $\\mathbf d$',
      en: 'The same rotation part $R$; only the last column (the translation) differs: $R\\mathbf d$ against $\\mathbf d$',
    },
    // Two full 4×4 matrices do not fit the panel: they share R, so show the columns that differ.
    tex: (m) =>
      `R = ${texMatrix(mat4.getMat3(m.m2), 3, DIGITS)} \\quad \\begin{aligned} R\\,T &= [R \\mid R\\mathbf d] \\\\ T\\,R &= [R \\mid \\mathbf d] \\end{aligned} \\\\ R\\mathbf d = ${texVec(m.rotatedT)},\\ \\ \\mathbf d = ${texVec(mat4.getTranslation(m.atOnce))}`,
  },
};

/** The readout: the mode's matrix, a note on the difference, and the cyclone erratum. */
function rotateReadout(parent: HTMLElement): (m: RotateAboutPointModel, mode: Mode) => void {
  const lines = texLines(parent, 1);
  lines.note.setAttribute('aria-live', 'polite');
  const cyclone = Object.assign(document.createElement('p'), { className: 'readout-caption' });
  setProse(
    cyclone,
    tr(
      '※ cyclone 원본 setOrientationAndPos 는 $R$ 대신 $R^T$ 를 써서 반대로 돕니다. 이 장면은 올바른 $R(q)$ 를 씁니다.',
      "※ cyclone's original setOrientationAndPos uses $R^T$ instead of $R$, so it turns the other way. This scene uses the correct $R(q)$.",
    ),
  );
  parent.append(cyclone);
  return (m, mode) => {
    lines.line(0, say(MODE_LINES[mode].caption), MODE_LINES[mode].tex(m));
    const text = m.same
      ? tr(
          '$\\theta = 0$ 이면 회전이 없으므로 두 결과가 같습니다. 각도를 바꿔 보세요.',
          'At $\\theta = 0$ there is no rotation, so the two results are the same. Change the angle.',
        )
      : tr(
          '$R\\,T$ 는 꼭짓점이 원점에, $T\\,R$ 은 중심이 $\\mathbf d$ 에 남아 서로 다릅니다. 한 번에 하려면 위치에 $R\\mathbf d$ 를 넣으세요: setOrientationAndPos($c$, $R\\mathbf d$).',
          '$R\\,T$ keeps the corner at the origin, $T\\,R$ keeps the center at $\\mathbf d$: they differ. To do it in one go, put $R\\mathbf d$ in the position: setOrientationAndPos($c$, $R\\mathbf d$).',
        );
    setProse(lines.note, text);
  };
}

export const mount: MountScene = defineScene('rotate-about-point', (kit) => {
  const { host, state } = kit;
  const stage = kit.own(createStage3D(host, VIEW));
  const labels = kit.own(new LabelLayer(host.viewport));
  const corner = new CornerMarker();
  const composed = new Way('#f3b27a', ACCENT, corner, labels, ['rt', 'pivot']);
  const atOnce = new Way('#c4b0f0', PURPLE, corner, labels, ['tr']);
  const ghost = ghostBox(corner, host.colors().muted);
  composed.mover.addTo(stage.root);
  atOnce.mover.addTo(stage.root);
  stage.root.add(ghost.group, composed.arc, atOnce.arc, composed.pivot, atOnce.pivot);
  const setLabels = () => {
    labels.set('ghost', tr('m (이동만)', 'm (translation only)'), host.colors().muted);
    labels.set('rt', 'm2·m = R·T', ACCENT);
    labels.set('tr', '[R | d] = T·R', PURPLE);
    labels.set('pivot', tr('회전축 (원점)', 'Rotation axis (origin)'), ACCENT);
  };
  setLabels();
  const readout = rotateReadout(host.readout);

  /** θ drawn while the play button runs (null: the slider's θ). */
  let playing: number | null = null;
  kit.control('angle', { before: () => kit.stop() });
  kit.control('mode');
  kit.playButton(tr('▶ 재생 (0° → θ)', '▶ Play (0° → θ)'), () => {
    const target = state.angle;
    return { seconds: PLAY_SECONDS, frame: (u) => (playing = target * (u * u * (3 - 2 * u))), end: () => (playing = null) };
  });

  let model = rotateAboutPointModel(state.angle);
  return {
    update() {
      model = rotateAboutPointModel(playing ?? state.angle);
      composed.mover.setMatrix(model.composed);
      atOnce.mover.setMatrix(model.atOnce);
      setObjectMatrix(ghost.group, model.m);
      composed.set(model.arcComposed, 0, 0);
      atOnce.set(model.arcAtOnce, model.centerAtOnce[0], model.centerAtOnce[2]);
      composed.show(state.mode !== 'at-once');
      atOnce.show(state.mode !== 'composed');
    },
    readout: () => readout(model, state.mode),
    describe: () => describeRotateAboutPoint(model, state.mode),
    render(renderer, w, h) {
      const more = stage.render(renderer, w, h);
      labels.frame(stage.camera, w, h);
      const g = model.centerGhost;
      const rt = model.centerComposed;
      const tR = model.centerAtOnce;
      labels.at('ghost', g[0] + 0.3, g[1] + 2.1, g[2] + 1.4);
      labels.at('rt', rt[0], rt[1] + 2.5, rt[2]);
      labels.at('tr', tR[0] + 0.6, tR[1] + 2.5, tR[2] - 0.6);
      labels.at('pivot', -0.2, 3.1, 0);
      return more;
    },
    theme() {
      ghost.edges.color.set(host.colors().muted);
      setLabels();
    },
  };
});
