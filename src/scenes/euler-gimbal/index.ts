// Scene `euler-gimbal`: three nested gimbal rings around a small airplane (figure.ts). Order (12)
// and kind (Euler = moving axes, Fixed) are selectable; one slider per angle. Near the middle
// angle's singularity the outer and inner rings fall into one plane: the lock indicator lights both
// rings and the shared world axis. The demos (views.ts) are the slides' views: none, lock,
// equivalence, ghost. "단계별 재생" plays the turns one at a time (the ghost by its own sequence).
import type { Controller } from 'lil-gui';
import type { MountScene } from '../types';
import { defineScene, type Animation, type SceneKit } from '../kit/scene';
import { createStage3D } from '../kit/3d/stage';
import { ACCENT, textColor } from '../kit/constants';
import { renderTex, setProse, texBlock } from '../kit/tex';
import { texMatrix } from '../kit/format';
import { Views } from '../kit/views';
import { partialAngles } from './logic';
import { GimbalFigure } from './figure';
import { applyLockPose, EquivalenceView, FreeView, GhostPanel, KindGhostView, LockView, type DemoView } from './views';
import { productCaption, sliderName } from './text';
import { describeGimbal } from './describe';
import { tr } from '../../i18n/text';

type Kit = SceneKit<'euler-gimbal'>;
type Demo = Kit['state']['demo'];
const STEP_SECONDS = 1.1;

/** The step-through: turn 0, then 1, then 2 (and the ghost by its own order and kind), STEP_SECONDS each. */
function stepThrough(fig: GimbalFigure): Animation {
  const target = fig.sliderAngles();
  const gTarget = fig.model.ghost?.angles ?? null;
  return {
    seconds: 3 * STEP_SECONDS,
    frame(p) {
      fig.drawn = partialAngles(target, 3 * p);
      fig.ghostDrawn = gTarget ? partialAngles(gTarget, 3 * p) : null;
    },
    end() {
      fig.drawn = null;
      fig.ghostDrawn = null;
    },
  };
}

/** The readout every demo shows first: R's product, R, and the gimbal-lock status line. */
function mainReadout(kit: Kit, fig: GimbalFigure): () => void {
  const texR = texBlock(kit.host.readout, ' ');
  const caption = texR.previousElementSibling as HTMLElement;
  const status = Object.assign(document.createElement('p'), { className: 'readout-caption' });
  status.setAttribute('role', 'status');
  kit.host.readout.append(status);
  return () => {
    const s = kit.state;
    const a = fig.angles();
    const m = fig.modelOf(a);
    setProse(caption, productCaption(s.order, s.kind, a));
    renderTex(texR, `R = ${texMatrix(m.R, 3, 3)}`);
    setProse(status, m.lockNote);
    status.style.color = m.lock === 'free' ? '' : textColor(ACCENT);
    status.style.fontWeight = m.lock === 'locked' ? '700' : '';
  };
}

/** The controls: order, kind, the three angles, the demo menu, the step-through and the (90, 90, 90) button. */
function addControls(kit: Kit, fig: GimbalFigure, current: () => DemoView): Controller {
  const { state } = kit;
  const stop = { before: () => kit.stop() };
  kit.control('order')[0].onChange(() => {
    kit.stop();
    if (state.demo === 'lock') applyLockPose(kit); // keep the pose locked in the new order
    kit.changed();
  });
  kit.control('kind', stop);
  for (const key of ['a0', 'a1', 'a2'] as const) kit.control(key, stop);
  kit.control('demo')[0].onChange(() => {
    kit.stop();
    current().enter();
  });
  const play = kit.playButton(tr('단계별 재생 (a₀ → a₁ → a₂)', 'Play a₀ → a₁ → a₂'), () => stepThrough(fig));
  const equal = () => {
    kit.stop();
    Object.assign(state, { order: 'ZYX', kind: 'euler', a0: 90, a1: 90, a2: 90, demo: 'equivalence' });
    current().enter();
  };
  kit.gui.add({ equal }, 'equal').name(tr('ZYX (90, 90, 90) = (0, 90, 0) 보기', 'Show ZYX 90,90,90 = 0,90,0'));
  return play;
}

export const mount: MountScene = defineScene('euler-gimbal', (kit) => {
  const { host, state } = kit;
  // The state is what the slide and the URL say, exactly (a lock pose is set only when the menu picks it).
  const stage = kit.own(
    createStage3D(host, { eye: [4.3, 4.6, 6.1], target: [0, 2.35, 0], grid: 8, axes: 1.3, minDistance: 4, maxDistance: 30 }),
  );
  const fig = new GimbalFigure(kit, stage);
  const readout = mainReadout(kit, fig);
  /** Presses the play button (after kit.stop(): it starts the step-through). */
  const press = () => (play.object as Record<string, () => void>)[play.property]();
  const ghostPanel = new GhostPanel(host.readout);
  const demos: Record<Demo, DemoView> = {
    none: new FreeView(fig, kit),
    lock: new LockView(fig, kit),
    equivalence: new EquivalenceView(fig, kit, ghostPanel, press),
    ghost: new KindGhostView(fig, kit, ghostPanel, press),
  };
  const views = new Views<Demo>(
    () => state.demo,
    demos,
    (k) => kit.controllersOf(k),
  );
  const play = addControls(kit, fig, () => demos[state.demo]);

  return {
    update() {
      fig.model = fig.modelOf(fig.sliderAngles());
      for (let i = 0; i < 3; i++) kit.controllersOf(`a${i}`)[0].name(sliderName(state.order, state.kind, i));
      views.update();
    },
    readout() {
      readout();
      views.readout();
    },
    describe: () => describeGimbal({ order: state.order, kind: state.kind, angles: fig.sliderAngles(), demo: state.demo }, fig.model),
    render(renderer, w, h) {
      const more = stage.render(renderer, w, h);
      fig.placeLabels(stage.camera, w, h);
      return more;
    },
    theme() {
      fig.theme();
      kit.changed(false);
    },
  };
});
