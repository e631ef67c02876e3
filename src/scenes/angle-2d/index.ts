// Scene `angle-2d`: one angle is a 2D orientation. Two views, one per kind of slide:
// "결합" (concat.ts) — the frame turned by θ then φ lands where φ then θ lands; "보간" (lerp.ts)
// — the naive lerp from 30° to 390° spins a whole turn although both are one orientation.
// Both share the figure (figure.ts): the reference and turned frames and the θ, φ knobs,
// which can be dragged round and round (turns accumulate).
import type { MountScene } from '../types';
import { defineScene, PLAY } from '../kit/scene';
import { createStage2D, wholeViewport } from '../kit/2d/stage';
import { angleValue, createDragger, dragAngleDeg, type DragHandle } from '../kit/2d/drag';
import { RAD } from '../kit/constants';
import { Views } from '../kit/views';
import { angle2dModel } from './logic';
import { Figure } from './figure';
import { ConcatView } from './concat';
import { LerpView } from './lerp';
import { tr } from '../../i18n/text';

const SYMBOL = { theta: 'θ', phi: 'φ' } as const;

export const mount: MountScene = defineScene('angle-2d', (kit) => {
  const { host, state } = kit;
  const stage = kit.own(createStage2D(host, { extent: { cx: 0, cy: 0, hw: 1.4, hh: 1.4 }, unitCircle: true }));
  const fig = new Figure(kit, stage);
  const lerp = new LerpView(fig);
  const views = new Views(
    () => state.mode,
    { concat: new ConcatView(fig), lerp },
    (k) => kit.controllersOf(k),
  );
  stage.region = (w, h, out) => (state.mode === 'lerp' ? lerp.region(w, h, out) : wholeViewport(w, h, out));

  kit.control('mode', { before: () => kit.stop() });
  kit.controls('theta', 'phi', 't', 'shortest');
  kit.playButton(PLAY, () => views.play());

  /** A knob on the unit circle for angle `key`, dragged round and round (turns accumulate); the arrows turn it. */
  const angleHandle = (key: 'theta' | 'phi', enabled?: () => boolean): DragHandle => ({
    name: tr(`각도 ${SYMBOL[key]} 의 손잡이`, `Handle of the angle ${SYMBOL[key]}`),
    value: () => angleValue(SYMBOL[key], state[key]),
    key: 'turn',
    pos: (o) => {
      o[0] = Math.cos(state[key] * RAD);
      o[1] = Math.sin(state[key] * RAD);
    },
    drag: (x, y) => {
      state[key] = Math.round(dragAngleDeg(state[key], x, y, -720, 720));
      kit.changed();
    },
    enabled,
    start: () => kit.stop(),
  });
  // In priority order: where handles sit on one spot (φ = 0 puts the end frame on θ) the first is
  // dragged, θ, the one slide 12 talks about; a click on the spot hands the next drag to the next.
  const handles = [angleHandle('theta'), angleHandle('phi', () => state.mode === 'lerp' || state.phi !== 0), ...views.handles()];
  kit.own(createDragger(host, stage, handles));

  return {
    update() {
      fig.model = angle2dModel(state);
      views.update();
    },
    readout: () => views.readout(),
    describe: () => views.describe(),
    render: (renderer, w, h) => stage.render(renderer, w, h, fig.spots.list),
  };
});
