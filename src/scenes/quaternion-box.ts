// Scene `quaternion-box`: the cyclone Mover (3×3×3 box, red/green/blue axis lines, flat shadow)
// oriented by the unit quaternion q = (cos θ/2, sin θ/2·r̂) from axis + angle; its 4×4 matrix
// (setOrientationAndPos done right) with live numbers; q vs −q (same box, same matrix); and a
// vector p turned by q p q⁻¹.
import { CylinderGeometry, Mesh, MeshBasicMaterial, Quaternion, Vector3, type WebGLRenderer } from 'three';
import type { SceneParams } from './catalog';
import type { SceneHost } from './types';
import { BOX_POSITION, quaternionBoxModel, type QuaternionBoxModel } from './logic/quaternion-box';
import { createStage3D } from './kit/3d/stage';
import { Mover } from './kit/3d/mover';
import { Arrow } from './kit/arrow';
import { ACCENT, GREY, PURPLE } from './kit/constants';
import { addReset, createGui, refreshGui } from './kit/gui';
import { LabelLayer } from './kit/labels';
import { renderTex, texBlock } from './kit/tex';
import { fmtDeg, fmtShort, texMatrix } from './kit/format';
import { throttleTrailing } from './kit/3d/drag';

const short = (x: number, d = 3): string => fmtShort(x, d);
import type { Vec3 } from '../math';

/** Examples from the slides (axis, angle). */
const PRESETS: Record<string, { axis: Vec3; angle: number }> = {
  'z축 90°': { axis: [0, 0, 1], angle: 90 },
  'y축 45°': { axis: [0, 1, 0], angle: 45 },
  'y축 60°': { axis: [0, 1, 0], angle: 60 },
  'z축 120°': { axis: [0, 0, 1], angle: 120 },
  'x축 180°': { axis: [1, 0, 0], angle: 180 },
  '(1, 0, −1) 60°': { axis: [1, 0, -1], angle: 60 },
};

const UP = new Vector3(0, 1, 0);

export function mount(host: SceneHost, params: SceneParams) {
  const axis0 = params.axis as Vec3;
  const initial = { angle: params.angle as number, ax: axis0[0], ay: axis0[1], az: axis0[2], negate: params.negate as boolean, preset: '' };
  const state = { ...initial };
  const [bx, by, bz] = BOX_POSITION;
  const stage = createStage3D(host, { eye: [7, 6.2, 9.4], target: [0, 2.4, 0], grid: 12, axes: 1.5, minDistance: 5, maxDistance: 40 });

  const mover = new Mover('#e5534b').addTo(stage.root);
  // The rotation axis through the box's centre, and r̂ as an arrow.
  const axisMat = new MeshBasicMaterial({ color: PURPLE, transparent: true, opacity: 0.55 });
  const axisGeo = new CylinderGeometry(0.025, 0.025, 1, 8);
  const axisLine = new Mesh(axisGeo, axisMat);
  const rArrow = new Arrow(PURPLE, 0.045, 0.3);
  const pBefore = new Arrow(GREY, 0.045, 0.3);
  const pAfter = new Arrow(ACCENT, 0.06, 0.34);
  stage.root.add(axisLine, rArrow, pBefore, pAfter);

  const labels = new LabelLayer(host.viewport);
  const setLabelColors = () => {
    labels.set('r', state.negate ? `−r̂, ${fmtDeg(360 - state.angle, 0)}` : `r̂, ${fmtDeg(state.angle, 0)}`, PURPLE);
    labels.set('p', 'p', host.colors().muted);
    labels.set('pp', 'p′ = q p q⁻¹', ACCENT);
  };
  setLabelColors();

  const texQ = texBlock(host.readout, ' ');
  const captionQ = texQ.previousElementSibling as HTMLElement | null;
  const texM = texBlock(host.readout, ' ');
  const captionM = texM.previousElementSibling as HTMLElement | null;
  const texP = texBlock(host.readout, 'p = (2.5, 2.5, 0): 박스와 함께 돎');
  const note = document.createElement('p');
  note.className = 'readout-caption';
  note.setAttribute('role', 'status');
  host.readout.append(note);

  const c = new Vector3();
  const tip = new Vector3();
  const dir = new Vector3();
  const q3 = new Quaternion();
  let model: QuaternionBoxModel = quaternionBoxModel(toState());

  function toState() {
    return { angle: state.angle, axis: [state.ax, state.ay, state.az] as Vec3, negate: state.negate };
  }

  /** The readout for the current model (throttled while a slider is dragged). */
  function readout(): void {
    const q = model.shown;
    const name = state.negate ? '(-q)' : 'q';
    if (captionQ) {
      captionQ.textContent = state.negate
        ? `−q = (cos((2π − θ)/2), sin((2π − θ)/2)·(−r̂)): 축 −r̂ 으로 ${fmtDeg(360 - state.angle, 0)}, 같은 회전`
        : `q = (cos θ/2, sin θ/2·r̂), θ/2 = ${fmtDeg(state.angle / 2)}, r̂ = (${model.rHat.map((x) => short(x)).join(', ')})`;
    }
    renderTex(texQ, `${state.negate ? '-q' : 'q'} = (w, x, y, z) = (${[q.w, q.x, q.y, q.z].map((x) => short(x)).join(',\\ ')})`);
    if (captionM) {
      captionM.textContent = state.negate
        ? `R(−q) = R(q): 최대 차이 ${short(model.negateDifference)} (모든 항이 2차식)`
        : 'M = setOrientationAndPos(q, (0, 3, 0)) = [R_q | 위치]';
    }
    renderTex(texM, `M = ${texMatrix(model.m, 4, 3)}`);
    renderTex(texP, `p' = ${name}\\,p\\,${name}^{-1} = (${model.pRot.map((x) => short(x)).join(',\\ ')})`);
    setLabelColors();
    note.textContent = model.note;
    note.hidden = !model.note;
  }
  const readoutSoon = throttleTrailing(readout);

  function update(save = true): void {
    model = quaternionBoxModel(toState());
    mover.setMatrix(model.m);
    c.set(bx, by, bz);
    const [rx, ry, rz] = model.rHat;
    axisLine.visible = !model.zeroAxis;
    if (!model.zeroAxis) {
      dir.set(rx, ry, rz);
      axisLine.position.copy(c);
      axisLine.quaternion.copy(q3.setFromUnitVectors(UP, dir));
      axisLine.scale.set(1, 9, 1);
      if (state.negate) dir.negate(); // −q = rotation by 2π − θ about −r̂
      rArrow.set(tip.copy(c).addScaledVector(dir, 2.2), dir.multiplyScalar(4.2).add(c));
    } else rArrow.visible = false;
    pBefore.set(c, tip.set(bx + model.p[0], by + model.p[1], bz + model.p[2]));
    pAfter.set(c, tip.set(bx + model.pRot[0], by + model.pRot[1], bz + model.pRot[2]));

    readoutSoon();
    if (save) host.saveState({ angle: state.angle, axis: [state.ax, state.ay, state.az], negate: state.negate });
    host.requestRender();
  }

  const gui = createGui(host);
  const refresh = () => refreshGui(gui);
  gui
    .add(state, 'angle', -360, 360, 1)
    .name('각도 θ (°)')
    .onChange(() => update());
  gui
    .add(state, 'ax', -1, 1, 0.01)
    .name('축 r_x')
    .onChange(() => update());
  gui
    .add(state, 'ay', -1, 1, 0.01)
    .name('축 r_y')
    .onChange(() => update());
  gui
    .add(state, 'az', -1, 1, 0.01)
    .name('축 r_z')
    .onChange(() => update());
  gui
    .add(state, 'negate')
    .name('−q 사용 (q ↔ −q)')
    .onChange(() => update());
  gui
    .add(state, 'preset', ['', ...Object.keys(PRESETS)])
    .name('슬라이드 예제')
    .onChange((key: string) => {
      const p = PRESETS[key];
      if (!p) return;
      [state.ax, state.ay, state.az] = p.axis;
      state.angle = p.angle;
      refresh();
      update();
    });
  addReset(gui, () => {
    Object.assign(state, initial);
    stage.orbit.reset();
    update();
  });
  update(false);

  return {
    render(renderer: WebGLRenderer, w: number, h: number) {
      const more = stage.render(renderer, w, h);
      const cam = stage.camera;
      const k = state.negate ? -4.6 : 4.6;
      const [rx, ry, rz] = model.rHat;
      labels.show('r', !model.zeroAxis);
      labels.place('r', bx + rx * k, by + ry * k, bz + rz * k, cam, w, h);
      labels.place('p', bx + model.p[0] * 1.12, by + model.p[1] * 1.12 + 0.2, bz + model.p[2] * 1.12, cam, w, h);
      labels.place('pp', bx + model.pRot[0] * 1.15, by + model.pRot[1] * 1.15 + 0.3, bz + model.pRot[2] * 1.15, cam, w, h);
      return more;
    },
    onThemeChange() {
      stage.applyTheme();
      setLabelColors();
    },
    dispose() {
      readoutSoon.cancel();
      gui.destroy();
      labels.dispose();
      mover.dispose();
      rArrow.dispose();
      pBefore.dispose();
      pAfter.dispose();
      axisGeo.dispose();
      axisMat.dispose();
      stage.dispose();
    },
  };
}
