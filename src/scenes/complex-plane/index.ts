// Scene `complex-plane`: unit complex numbers on the complex plane (Re red, Im green), one view per
// kind of slide: "곱셈 = 회전" (multiply.ts) e^{iθ}·e^{iφ} = e^{i(θ+φ)}; "켤레와 역" (conjugate.ts)
// z*, z⁻¹ = z*/r²; "slerp 구성" (slerp.ts) q₀, its orthogonal q₁′ and q_t = cos(tα) q₀ + sin(tα) q₁′
// against the normalized lerp, with a plot of angle against t; "half-angle" (half-angle.ts) q and
// −q turn p to the same q p q (double cover). Drag the points; sliders do the same.
import type { MountScene } from '../types';
import { defineScene, PLAY } from '../kit/scene';
import { createStage2D, wholeViewport } from '../kit/2d/stage';
import { createDragger } from '../kit/2d/drag';
import { Views } from '../kit/views';
import { complexModel } from './logic';
import { BASE, Figure } from './figure';
import { MultiplyView } from './multiply';
import { ConjugateView } from './conjugate';
import { SlerpView } from './slerp';
import { HalfAngleView } from './half-angle';

export const mount: MountScene = defineScene('complex-plane', (kit) => {
  const { host, state } = kit;
  const stage = kit.own(
    createStage2D(host, { extent: { cx: 0, cy: 0, hw: BASE, hh: BASE }, axes: 2.6, axisNames: ['Re', 'Im'], unitCircle: true, margin: 22 }),
  );
  const fig = new Figure(kit, stage);
  const conjugate = new ConjugateView(fig);
  const slerp = new SlerpView(fig);
  const views = new Views(
    () => state.view,
    { multiply: new MultiplyView(fig), conjugate, slerp, 'half-angle': new HalfAngleView(fig) },
    (k) => kit.controllersOf(k),
  );
  stage.region = (w, h, out) => (state.view === 'slerp' ? slerp.region(w, h, out) : wholeViewport(w, h, out));

  kit.control('view', { before: () => kit.stop() });
  kit.controls('theta', 'phi', 'r', 't');
  const play = kit.playButton(PLAY, () => views.play());
  kit.own(
    createDragger(host, stage, views.handles(), {
      background: (vx, vy) => state.view === 'slerp' && slerp.pressPlot(vx, vy),
    }),
  );

  return {
    update() {
      fig.model = complexModel(state);
      fig.zoomFor(state.view === 'conjugate' ? conjugate.reach() : 0);
      fig.hideLabels();
      views.update();
      play.show(views.current.play !== undefined);
    },
    readout: () => views.readout(),
    describe: () => views.describe(),
    render: (renderer, w, h) => stage.render(renderer, w, h, fig.spots.list),
  };
});
