// Scene `circle-lerp-slerp`: the slides' two frames, M₀ at −45° (red) and M₁ at 90° (blue), one
// view per slide: "행렬 lerp" (lerp.ts) (1 − t)M₀ + tM₁ shrinks the basis; "현 나누기" (chord.ts)
// the chord cut into n equal parts gives unequal angles; "호 나누기" (slerp.ts) the arc cut into
// n equal angles; "slerp 단계" (steps.ts) M = M₁M₀⁻¹, θ = atan2(M₁₀, M₀₀), M_tθ M₀. A plot beside
// the circle (plot.ts). Drag the frames' x tips (their angles), the orange point (t), or along the
// plot; play runs t to 1.
import type { MountScene } from '../types';
import { defineScene, PLAY } from '../kit/scene';
import { createStage2D, wholeViewport } from '../kit/2d/stage';
import { createDragger } from '../kit/2d/drag';
import { Views } from '../kit/views';
import { circleModel } from './logic';
import { Figure } from './figure';
import { LerpView } from './lerp';
import { ChordView } from './chord';
import { SlerpView } from './slerp';
import { StepsView } from './steps';

export const mount: MountScene = defineScene('circle-lerp-slerp', (kit) => {
  const { host, state } = kit;
  const stage = kit.own(createStage2D(host, { extent: { cx: 0, cy: 0, hw: 1.22, hh: 1.22 }, unitCircle: true, margin: 16 }));
  const fig = new Figure(kit, stage);
  const views = new Views(
    () => state.mode,
    { lerp: new LerpView(fig), chord: new ChordView(fig), slerp: new SlerpView(fig), steps: new StepsView(fig) },
    (k) => kit.controllersOf(k),
  );
  stage.region = (w, h, out) => (state.mode !== 'steps' ? fig.plot.region(w, h, out) : wholeViewport(w, h, out));

  kit.controls('mode', 't', 'n', 'a0', 'a1', 'printed');
  kit.playButton(PLAY, () => {
    if (state.t >= 1) state.t = 0;
    const t0 = state.t;
    return { seconds: Math.max(0.3, 2.6 * (1 - t0)), frame: (p) => (state.t = Math.round((t0 + (1 - t0) * p) * 1e4) / 1e4) };
  });
  kit.own(
    createDragger(host, stage, fig.handles(), {
      background: (vx, vy) => state.mode !== 'steps' && fig.pressPlot(vx, vy),
    }),
  );

  return {
    update() {
      fig.model = circleModel(state);
      fig.hide();
      views.update();
    },
    readout: () => views.readout(),
    describe: () => views.describe(),
    render: (renderer, w, h) => stage.render(renderer, w, h, fig.spots.list),
  };
});
