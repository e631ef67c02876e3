// Scene `sphere-paths` (issue 10, part 2): two to four key orientations, and the paths the tips
// of the body's x, y, z axes trace on the unit sphere for Euler-angle lerp, matrix lerp (and the
// same re-orthonormalised), nlerp, slerp and squad, each in its own colour and toggled on its own;
// one t slider scrubs all; a plot of each method's angular speed over t; "먼 길" (q₁ → −q₁) sends
// the quaternion methods round the other side. Drag a key's axis tip to turn that key.
import { Vector3 } from 'three';
import type { MountScene } from '../types';
import { defineScene, type SceneKit } from '../kit/scene';
import { createStage3D } from '../kit/3d/stage';
import { createDrag } from '../kit/3d/drag';
import { refreshGui } from '../kit/gui';
import { quat, rotationVector, toDegrees, toRadians, type Quat, type Vec3 } from '../../math';
import { keyQuats, matrixAt, METHODS, tipOf, tipPaths } from './logic';
import { R, SphereFigure } from './figure';
import { PathsReadout } from './readout';
import { describeSpherePaths } from './describe';
import { tr } from '../../i18n/text';

type Kit = SceneKit<'sphere-paths'>;
const KEYS = ['k0', 'k1', 'k2', 'k3'] as const;
const PLAY_SECONDS = 4;
const SPHERE = { kind: 'sphere', center: new Vector3(0, 0, 0), radius: R } as const;
/** The drag handles' names: key k's axis a is handle 3k + a (figure.ts). */
const HANDLE_NAMES = KEYS.flatMap((_, k) =>
  ['x', 'y', 'z'].map((a) => tr(`키 q${'₀₁₂₃'[k]} 의 ${a}축 끝`, `Tip of key q${'₀₁₂₃'[k]}'s ${a} axis`)),
);

/** Key k's quaternion as the state gives it (before the long way's sign change). */
const stateQuat = (v: Vec3): Quat => rotationVector.toQuat([toRadians(v[0]), toRadians(v[1]), toRadians(v[2])]);

/** The controls: t and play, the method toggles, then (a closed folder) re-orthonormalised lerp, the long way, the Euler order and the keys. */
function addControls(kit: Kit, edited: () => void): () => void {
  kit.control('t', { before: () => kit.stop() });
  kit.playButton(tr('▶ 재생 (t: 0 → 1)', '▶ Play (t: 0 → 1)'), () => ({
    seconds: PLAY_SECONDS,
    frame: (p) => {
      kit.state.t = p;
    },
  }));
  for (const m of METHODS) if (m !== 'ortho') kit.control(m)[0].onFinishChange(edited);
  // The rest in a closed folder, so the panel's controls fit at 16 px.
  const folder = kit.gui.addFolder(tr('직교화 · 먼 길 · 순서 · 키', 'Long way, order, keys'));
  folder.close();
  for (const k of ['ortho', 'long', 'order'] as const) kit.control(k, { parent: folder })[0].onFinishChange(edited);
  kit.control('keys', { parent: folder })[0].onFinishChange(edited);
  for (const k of KEYS) kit.control(k, { parent: folder }).forEach((c) => c.onFinishChange(edited));
  /** Only the keys in use have sliders. */
  return () => {
    KEYS.forEach((k, i) => kit.controllersOf(k).forEach((c) => c.show(i < kit.state.keys)));
    refreshGui(folder);
  };
}

export const mount: MountScene = defineScene('sphere-paths', (kit) => {
  const { host, state } = kit;
  const stage = kit.own(createStage3D(host, { eye: [3.7, 2.9, 5], grid: 0, axes: 0, minDistance: 4, maxDistance: 20 }));
  const fig = new SphereFigure(kit, stage);
  const readout = new PathsReadout(kit);
  let dirty = true;
  const edited = () => {
    dirty = true;
    kit.changed();
  };
  const showKeys = addControls(kit, edited);
  const grab = new Vector3();

  kit.own(
    createDrag(host, {
      camera: stage.camera,
      orbit: stage.orbit,
      handles: () => fig.handles,
      names: HANDLE_NAMES,
      surface: () => SPHERE,
      onDrag: (i, p) => {
        const v = state[KEYS[Math.floor(i / 3)]];
        const q = stateQuat(v);
        const tip = tipOf(quat.toMat3(q), i % 3);
        grab.copy(p).normalize();
        const turned = quat.mul(quat.fromUnitVectors(tip, [grab.x, grab.y, grab.z]), q);
        const r = rotationVector.fromQuat(turned).map(toDegrees);
        for (let c = 0; c < 3; c++) v[c] = Math.max(-180, Math.min(180, r[c]));
        edited();
      },
    }),
  );

  /** Paths and plot: only after a key, a toggle, the order or the long way changed (not on t). */
  function redraw(keys: readonly Quat[]): void {
    for (const m of METHODS) fig.setPaths(m, state[m] ? tipPaths(m, keys, state.order, state.long) : null);
    fig.setKeys(keys.map((q) => quat.toMat3(q)));
    readout.drawPlot(keys);
    showKeys();
  }

  return {
    update() {
      const keys = keyQuats(state);
      if (dirty) redraw(keys);
      dirty = false;
      for (const m of METHODS) fig.setDots(state[m] ? matrixAt(m, keys, state.order, state.long, state.t) : null, m);
      fig.setBody(matrixAt('slerp', keys, state.order, state.long, state.t)!);
      readout.mark();
    },
    readout: () => readout.show(keyQuats(state)),
    describe: () => describeSpherePaths(state, keyQuats(state)),
    render(renderer, w, h) {
      readout.fit();
      const more = stage.render(renderer, w, h);
      fig.placeLabels(stage.camera, w, h);
      return more;
    },
    theme: () => fig.theme(),
    reset() {
      dirty = true;
    },
  };
});
