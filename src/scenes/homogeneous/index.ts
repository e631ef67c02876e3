// Scene `homogeneous`: "3차원 포인트 (x, y, z, 1), 3차원 벡터 (x, y, z, 0)". One 4×4 matrix
// M = [R | t] acts on a point and on a vector: the point turns and moves, the vector only turns.
// The smallest complete scene: copy it to start a new one (src/scenes/README.md).
import { Mesh, MeshLambertMaterial, SphereGeometry, Vector3 } from 'three';
import type { MountScene } from '../types';
import { defineScene } from '../kit/scene';
import { homogeneousModel } from './logic';
import { createStage3D } from '../kit/3d/stage';
import { Arrow } from '../kit/arrow';
import { ACCENT, PURPLE, GREY } from '../kit/constants';
import { LabelLayer } from '../kit/labels';
import { renderTex, texBlock } from '../kit/tex';
import { fmt, texMatrix } from '../kit/format';
import type { Vec3 } from '../../math';

/** `M [v; w] = [out; w]` as TeX. */
const texProduct = (v: Vec3, out: Vec3, w: 0 | 1): string =>
  `M\\begin{bmatrix}${v.map((x) => fmt(x, 0)).join('\\\\')}\\\\ ${w}\\end{bmatrix} = ` +
  `\\begin{bmatrix}${out.map((x) => fmt(x, 2)).join('\\\\')}\\\\ ${w}\\end{bmatrix}`;

export const mount: MountScene = defineScene('homogeneous', (kit) => {
  const { host, state } = kit;
  const stage = kit.own(createStage3D(host, { eye: [3.2, 3.6, 5.6], target: [1.2, 0.3, 0], axes: 1.2 }));
  const sphere = new SphereGeometry(0.16, 20, 14);
  const pointBefore = new Mesh(sphere, new MeshLambertMaterial({ color: GREY, transparent: true, opacity: 0.6 }));
  const pointAfter = new Mesh(sphere, new MeshLambertMaterial({ color: ACCENT }));
  const vectorBefore = new Arrow(GREY, 0.035, 0.22);
  const vectorAfter = new Arrow(PURPLE, 0.045, 0.26);
  const translation = new Arrow('#57606a', 0.02, 0.16);
  stage.root.add(pointBefore, pointAfter, vectorBefore, vectorAfter, translation);

  const labels = kit.own(new LabelLayer(host.viewport));
  const colorLabels = () => {
    const muted = host.colors().muted;
    labels.set('p', 'p (w=1)', muted);
    labels.set('pp', 'Mp: 이동 + 회전', ACCENT);
    labels.set('v', 'v (w=0)', muted);
    labels.set('vv', 'Mv: 회전만', PURPLE);
  };
  colorLabels();
  const texM = texBlock(host.readout, 'M = [R | t] (y축 회전 + 이동)');
  const texP = texBlock(host.readout, '점: w = 1 → t 가 더해짐');
  const texV = texBlock(host.readout, '벡터: w = 0 → t 가 사라짐');
  kit.controls('angle', 'translate');

  const o = new Vector3();
  const tip = new Vector3();
  let model = homogeneousModel(state);

  return {
    update() {
      model = homogeneousModel(state);
      pointBefore.position.set(...model.point);
      pointAfter.position.set(...model.pointOut);
      vectorBefore.set(o.set(0, 0, 0), tip.set(...model.vector));
      vectorAfter.set(o.set(0, 0, 0), tip.set(...model.vectorOut));
      translation.set(o.set(0, 0, 0), tip.set(...state.translate));
    },
    readout() {
      renderTex(texM, `M = ${texMatrix(model.m, 4, 2)}`);
      renderTex(texP, texProduct(model.point, model.pointOut, 1));
      renderTex(texV, texProduct(model.vector, model.vectorOut, 0));
    },
    render(renderer, w, h) {
      const more = stage.render(renderer, w, h);
      const cam = stage.camera;
      const [px, py, pz] = model.pointOut;
      const [vx, vy, vz] = model.vectorOut;
      labels.place('p', ...model.point, cam, w, h);
      labels.place('pp', px, py + 0.4, pz, cam, w, h);
      labels.place('v', model.vector[0] * 0.6, model.vector[1] - 0.35, model.vector[2], cam, w, h);
      labels.place('vv', vx * 1.1, vy + 0.35, vz * 1.1, cam, w, h);
      return more;
    },
    theme: colorLabels,
  };
});
