// Scene `homogeneous` (@slide cyclone-why-4x4): "3차원 포인트 (x, y, z, 1), 3차원 벡터 (x, y, z, 0)". One 4×4 matrix
// M = [R | d] acts on a point and on a vector: the point turns and moves, the vector only turns.
// The smallest complete scene: copy it to start a new one (src/scenes/README.md).
import { Mesh, MeshLambertMaterial, SphereGeometry, Vector3 } from 'three';
import type { MountScene } from '../types';
import { defineScene } from '../kit/scene';
import { homogeneousModel, type HomogeneousModel } from './logic';
import { createStage3D } from '../kit/3d/stage';
import { Arrow } from '../kit/arrow';
import { ACCENT, PURPLE, GREY } from '../kit/constants';
import { LabelLayer } from '../kit/labels';
import { renderTex, texBlock } from '../kit/tex';
import { fmt, texMatrix } from '../kit/format';
import type { Vec3 } from '../../math';
import { DIGITS, describeHomogeneous } from './describe';
import { tr } from '../../i18n/text';

/** Two columns, the point's (h = 1) and the vector's (h = 0), as a bmatrix; `color` paints each column. */
function texColumns(p: Vec3, v: Vec3, digits: number, color?: readonly [string, string]): string {
  const paint = (x: string, i: number) => (color ? `\\textcolor{${color[i]}}{${x}}` : x);
  const rows = [0, 1, 2].map((k) => `${paint(fmt(p[k], digits), 0)} & ${paint(fmt(v[k], digits), 1)}`);
  return `\\begin{bmatrix}${[...rows, `${paint('1', 0)} & ${paint('0', 1)}`].join('\\\\')}\\end{bmatrix}`;
}

/** M [p v] = [Mp Mv]: both products in one block, so the h = 0 row is never cut off. */
const texProducts = (m: HomogeneousModel): string =>
  `M${texColumns(m.point, m.vector, 0)} = ${texColumns(m.pointOut, m.vectorOut, DIGITS, [ACCENT, PURPLE])}`;

export const mount: MountScene = defineScene('homogeneous', (kit) => {
  const { host, state } = kit;
  const stage = kit.own(createStage3D(host, { eye: [3.2, 3.6, 5.6], target: [1.2, 0.3, 0], axes: 1.2 }));
  const sphere = new SphereGeometry(0.16, 20, 14);
  const pointBefore = new Mesh(sphere, new MeshLambertMaterial({ color: GREY, transparent: true, opacity: 0.6 }));
  const pointAfter = new Mesh(sphere, new MeshLambertMaterial({ color: ACCENT }));
  const vectorBefore = new Arrow(GREY, 0.035, 0.22);
  const vectorAfter = new Arrow(PURPLE, 0.045, 0.26);
  // The translation d in the theme's muted ink (3:1 or more on either background, unlike one fixed grey).
  const translation = new Arrow(host.colors().muted, 0.02, 0.16);
  stage.root.add(pointBefore, pointAfter, vectorBefore, vectorAfter, translation);

  const labels = kit.own(new LabelLayer(host.viewport));
  const themed = () => {
    const muted = host.colors().muted;
    translation.material.color.set(muted);
    labels.set('p', 'p (h=1)', muted);
    labels.set('pp', tr('Mp: 이동 + 회전', 'Mp: translated + rotated'), ACCENT);
    labels.set('v', 'v (h=0)', muted);
    labels.set('vv', tr('Mv: 회전만', 'Mv: rotated only'), PURPLE);
  };
  themed();
  const texM = texBlock(
    host.readout,
    tr('$M = [R \\mid d]$ ($y$축 회전 + 이동 $d$)', '$M = [R \\mid d]$ (rotation about $y$ + translation $d$)'),
  );
  const texPV = texBlock(
    host.readout,
    tr(
      '점 $p$ $(h = 1)$: $d$ 가 더해짐 · 벡터 $v$ $(h = 0)$: $d$ 가 사라짐',
      'Point $p$ $(h = 1)$: $d$ is added · vector $v$ $(h = 0)$: $d$ drops out',
    ),
  );
  kit.controls('angle', 'translate');

  const o = new Vector3();
  const tip = new Vector3();
  // What must stay in the frame: both points with their labels, both vectors' tips (a large translation backs the camera off).
  const inView = Array.from({ length: 5 }, () => new Vector3());
  let model = homogeneousModel(state);

  return {
    update() {
      model = homogeneousModel(state);
      pointBefore.position.set(...model.point);
      pointAfter.position.set(...model.pointOut);
      vectorBefore.set(o.set(0, 0, 0), tip.set(...model.vector));
      vectorAfter.set(o.set(0, 0, 0), tip.set(...model.vectorOut));
      translation.set(o.set(0, 0, 0), tip.set(...state.translate));
      inView[0].set(...model.point);
      inView[1].set(...model.pointOut).y += 0.4;
      inView[2].set(...model.vector);
      inView[3].set(...model.vectorOut);
      inView[4].set(...state.translate);
      stage.keepInView(inView);
    },
    readout() {
      renderTex(texM, `M = ${texMatrix(model.m, 4, DIGITS)}`);
      renderTex(texPV, texProducts(model));
    },
    describe: () => describeHomogeneous(state, model),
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
    theme: themed,
  };
});
