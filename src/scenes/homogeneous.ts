// Scene `homogeneous`: "3차원 포인트 (x, y, z, 1), 3차원 벡터 (x, y, z, 0)". One 4×4 matrix
// M = [R | t] acts on a point and on a vector: the point turns and moves, the vector only turns.
import { Mesh, MeshLambertMaterial, SphereGeometry, Vector3 } from 'three';
import type { SceneParams } from './catalog';
import type { SceneHost } from './types';
import { homogeneousModel, type HomogeneousState } from './logic/homogeneous';
import { createStage3D } from './kit/stage3d';
import { Arrow } from './kit/arrow';
import { ACCENT, PURPLE, GREY } from './kit/colors';
import { createGui, addReset } from './kit/gui';
import { LabelLayer } from './kit/labels';
import { renderTex, texBlock } from './kit/tex';
import { fmt, texMatrix } from './kit/format';
import type { Vec3 } from '../math';

export function mount(host: SceneHost, params: SceneParams) {
  const initial = {
    angle: params.angle as number,
    tx: (params.translate as Vec3)[0],
    ty: (params.translate as Vec3)[1],
    tz: (params.translate as Vec3)[2],
  };
  const state = { ...initial };
  const stage = createStage3D(host, { eye: [3.2, 3.6, 5.6], target: [1.2, 0.3, 0], axes: 1.2 });

  const pointMat = new MeshLambertMaterial({ color: ACCENT });
  const ghostMat = new MeshLambertMaterial({ color: GREY, transparent: true, opacity: 0.6 });
  const sphere = new SphereGeometry(0.16, 20, 14);
  const pointBefore = new Mesh(sphere, ghostMat);
  const pointAfter = new Mesh(sphere, pointMat);
  const vectorBefore = new Arrow(GREY, 0.035, 0.22);
  const vectorAfter = new Arrow(PURPLE, 0.045, 0.26);
  const translation = new Arrow('#57606a', 0.02, 0.16);
  stage.root.add(pointBefore, pointAfter, vectorBefore, vectorAfter, translation);
  const labels = new LabelLayer(host.viewport);
  const c = host.colors();
  labels.set('p', 'p (w=1)', c.muted);
  labels.set('pp', 'Mp: 이동 + 회전', ACCENT);
  labels.set('v', 'v (w=0)', c.muted);
  labels.set('vv', 'Mv: 회전만', PURPLE);

  const texM = texBlock(host.readout, 'M = [R | t] (y축 회전 + 이동)');
  const texP = texBlock(host.readout, '점: w = 1 → t 가 더해짐');
  const texV = texBlock(host.readout, '벡터: w = 0 → t 가 사라짐');
  const o = new Vector3();
  const tip = new Vector3();

  let model = homogeneousModel(toState());
  function toState(): HomogeneousState {
    return { angle: state.angle, translate: [state.tx, state.ty, state.tz] };
  }
  function update(): void {
    model = homogeneousModel(toState());
    const [px, py, pz] = model.pointOut;
    pointBefore.position.set(...model.point);
    pointAfter.position.set(px, py, pz);
    vectorBefore.set(o.set(0, 0, 0), tip.set(...model.vector));
    vectorAfter.set(o.set(0, 0, 0), tip.set(...model.vectorOut));
    translation.set(o.set(0, 0, 0), tip.set(state.tx, state.ty, state.tz));
    renderTex(texM, `M = ${texMatrix(model.m, 4, 2)}`);
    const p = model.point;
    const v = model.vector;
    renderTex(
      texP,
      `M\\begin{bmatrix}${p.map((x) => fmt(x, 0)).join('\\\\')}\\\\ 1\\end{bmatrix} = \\begin{bmatrix}${model.pointOut.map((x) => fmt(x, 2)).join('\\\\')}\\\\ 1\\end{bmatrix}`,
    );
    renderTex(
      texV,
      `M\\begin{bmatrix}${v.map((x) => fmt(x, 0)).join('\\\\')}\\\\ 0\\end{bmatrix} = \\begin{bmatrix}${model.vectorOut.map((x) => fmt(x, 2)).join('\\\\')}\\\\ 0\\end{bmatrix}`,
    );
    host.saveState({ angle: state.angle, translate: [state.tx, state.ty, state.tz] });
    host.requestRender();
  }

  const gui = createGui(host);
  gui.add(state, 'angle', -180, 180, 1).name('y축 회전 θ (°)').onChange(update);
  gui.add(state, 'tx', -4, 4, 0.1).name('이동 t_x').onChange(update);
  gui.add(state, 'ty', -2, 4, 0.1).name('이동 t_y').onChange(update);
  gui.add(state, 'tz', -4, 4, 0.1).name('이동 t_z').onChange(update);
  addReset(gui, () => {
    Object.assign(state, initial);
    stage.orbit.reset();
    update();
  });
  update();

  return {
    render(renderer: import('three').WebGLRenderer, w: number, h: number) {
      const more = stage.render(renderer, w, h);
      const cam = stage.camera;
      labels.place('p', ...model.point, cam, w, h);
      labels.place('pp', model.pointOut[0], model.pointOut[1] + 0.4, model.pointOut[2], cam, w, h);
      labels.place('v', model.vector[0] * 0.6, model.vector[1] - 0.35, model.vector[2], cam, w, h);
      labels.place('vv', model.vectorOut[0] * 1.1, model.vectorOut[1] + 0.35, model.vectorOut[2] * 1.1, cam, w, h);
      return more;
    },
    onThemeChange() {
      stage.applyTheme();
    },
    dispose() {
      gui.destroy();
      labels.dispose();
      vectorBefore.dispose();
      vectorAfter.dispose();
      translation.dispose();
      sphere.dispose();
      pointMat.dispose();
      ghostMat.dispose();
      stage.dispose();
    },
  };
}
