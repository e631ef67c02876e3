// Scene `hypersphere` (issue 26): the unit quaternions S³ seen by stereographic projection from −1,
// as eater.net builds up to it. Views (the `view` parameter, one file each): the warm-ups (the unit
// circle onto a line, S² onto a plane; warmup.ts), S³ in 3D with the double cover and q / −q (s3.ts),
// slerp and nlerp arcs between sphere-paths' keys (paths.ts), left vs right multiplication's circles
// (multiply.ts) and the belt trick (belt.ts). Every number from src/math through logic.ts.
import type { MountScene } from '../types';
import { defineScene, PLAY } from '../kit/scene';
import { createStage3D } from '../kit/3d/stage';
import { LabelLayer } from '../kit/labels';
import { Views } from '../kit/views';
import type { Ctx } from './context';
import { S3View } from './s3';
import { PathsView } from './paths';
import { CircleView, SphereView } from './warmup';
import { MultiplyView } from './multiply';
import { BeltView } from './belt';
import { tr } from '../../i18n/text';

type ViewName = 'circle' | 'sphere' | 's3' | 'paths' | 'multiply' | 'belt';

/** Each view's camera: eye and target. */
const CAMERAS: Readonly<Record<ViewName, readonly [readonly [number, number, number], readonly [number, number, number]]>> = {
  circle: [
    [0.3, 0.5, 7.2],
    [0, 0, 0],
  ],
  sphere: [
    [5.2, 3.4, 7],
    [0, 0, 0],
  ],
  s3: [
    [3.4, 2.4, 4.8],
    [0, 0.2, 0],
  ],
  paths: [
    [3.4, 2.4, 4.8],
    [0, 0, 0],
  ],
  multiply: [
    [4.4, 3.2, 6.4],
    [0, 0, 0],
  ],
  belt: [
    [1.2, 3.4, 8.4],
    [-0.2, 0, 0],
  ],
};

export const mount: MountScene = defineScene('hypersphere', (kit) => {
  const { host, state } = kit;
  const stage = kit.own(
    createStage3D(host, {
      eye: CAMERAS.s3[0],
      target: CAMERAS.s3[1],
      grid: 0,
      axes: 0,
      minDistance: 3,
      maxDistance: 30,
      minHorizontalFov: 60,
    }),
  );
  const labels = kit.own(new LabelLayer(host.viewport));
  const ctx: Ctx = { kit, stage, labels };
  const s3 = new S3View(ctx);
  const paths = new PathsView(ctx);
  const circle = new CircleView(ctx);
  const sphere = new SphereView(ctx);
  const multiply = new MultiplyView(ctx);
  const belt = new BeltView(ctx);
  const all = { circle, sphere, s3, paths, multiply, belt };
  const views = new Views(
    () => state.view,
    all,
    (k) => kit.controllersOf(k),
  );

  const stop = () => kit.stop();
  kit.control('view', { before: stop });
  // Moving θ or the axis goes back from a typed q to the sliders.
  const toSliders = () => {
    kit.stop();
    state.q = '';
  };
  kit.control('theta', { before: toSliders });
  kit.control('axis', { before: toSliders });
  kit.controls('q', 'both', 'side', 'untwist', 't', 'long');
  const keys = kit.gui.addFolder(tr('키 q₀, q₁', 'Keys q₀, q₁'));
  keys.close();
  kit.control('k0', { parent: keys, before: stop });
  kit.control('k1', { parent: keys, before: stop });
  kit.playButton(PLAY, () => views.play());
  const untwist = kit.playButton(tr('풀기 (θ = ±360°, ±720°)', 'Untwist (θ = ±360°, ±720°)'), () => belt.untwist());

  let cameraFor: ViewName | null = null;
  /** A new view gets its own camera (and Reset puts it back). */
  const placeCamera = () => {
    if (cameraFor === state.view) return;
    cameraFor = state.view;
    const [eye, target] = CAMERAS[state.view];
    stage.camera.position.set(...eye);
    stage.orbit.controls.target.set(...target);
    stage.orbit.controls.update();
  };

  return {
    update() {
      placeCamera();
      views.update();
      keys.show(state.view === 'paths');
      untwist.show(state.view === 'belt');
    },
    readout: () => views.readout(),
    describe: () => views.describe(),
    render(renderer, w, h) {
      const more = stage.render(renderer, w, h);
      (views.current as (typeof all)[ViewName]).placeLabels(w, h);
      return more;
    },
    theme() {
      for (const v of Object.values(all)) v.theme();
    },
    reset() {
      cameraFor = null;
    },
  };
});
