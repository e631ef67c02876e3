// Scene `rotation-2d`: the vector p = (x, y) rotated by θ. The basis (1, 0) → (cos θ, sin θ) (red)
// and (0, 1) → (−sin θ, cos θ) (green) are the columns of the live 2×2 matrix R, and
// R p = x·(cos θ, sin θ) + y·(−sin θ, cos θ) is drawn as that sum (figure.ts); R⁻¹ = Rᵀ in the
// readout. Drag p, R p or either basis tip; sliders do the same.
import type { MountScene } from '../types';
import { defineScene, type SceneKit } from '../kit/scene';
import { createStage2D } from '../kit/2d/stage';
import { angleValue, createDragger, dragAngleDeg, type DragHandle } from '../kit/2d/drag';
import { ACCENT, AXIS_X, AXIS_Y } from '../kit/constants';
import { renderTex, setProse, texBlock } from '../kit/tex';
import { fmt, texAngle, texMatrix } from '../kit/format';
import { rotation2dModel, type Rotation2DModel } from './logic';
import { extentFor, Figure } from './figure';
import { DIGITS, rotation2dNote } from './text';
import { describeRotation2D } from './describe';
import { tr } from '../../i18n/text';

const LIMIT = 1.5;

/** The readout: R p with R's columns coloured as the basis, R⁻¹ = Rᵀ, and a note. */
function readout(host: HTMLElement): (kit: SceneKit<'rotation-2d'>, m: Rotation2DModel) => void {
  const texR = texBlock(host);
  const texInv = texBlock(host);
  const note = host.appendChild(Object.assign(document.createElement('p'), { className: 'readout-caption' }));
  // The result on a row of its own: on one row it ran past the panel for negative entries.
  const c = (v: number) => fmt(v, DIGITS);
  return ({ state }, m) => {
    const r = m.r;
    renderTex(
      texR,
      `\\begin{aligned} R(${texAngle(state.theta)})\\,p &= \\begin{bmatrix} \\color{${AXIS_X}}{${c(r[0])}} & \\color{${AXIS_Y}}{${c(r[1])}} \\\\ \\color{${AXIS_X}}{${c(r[2])}} & \\color{${AXIS_Y}}{${c(r[3])}} \\end{bmatrix} \\begin{bmatrix} ${c(state.x)} \\\\ ${c(state.y)} \\end{bmatrix} \\\\ &= \\color{${ACCENT}}{\\begin{bmatrix} ${c(m.pOut[0])} \\\\ ${c(m.pOut[1])} \\end{bmatrix}} \\end{aligned}`,
    );
    // RᵀR is computed (always I for a rotation, which it says so rather than spelling the matrix past the panel's edge).
    const rtr = m.orthogonal ? 'I' : texMatrix(m.rtr, 2, DIGITS);
    renderTex(texInv, `R^{-1} = R^T = ${texMatrix(m.rt, 2, DIGITS)},\\quad R^TR = ${rtr}`);
    setProse(note, rotation2dNote(state, m));
  };
}

export const mount: MountScene = defineScene('rotation-2d', (kit) => {
  const { host, state } = kit;
  const stage = kit.own(createStage2D(host, { extent: extentFor(0), grid: 0.5, gridExtent: 6, unitCircle: true }));
  const fig = new Figure(stage);
  const show = readout(host.readout);
  kit.controls('theta', 'x', 'y');
  let model = rotation2dModel(state);
  let draggingP = false;

  const clampP = (v: number) => Math.round(Math.min(LIMIT, Math.max(-LIMIT, v)) * 100) / 100;
  const setTheta = (deg: number) => {
    state.theta = Math.round(Math.min(360, Math.max(-360, deg)));
    kit.changed();
  };
  /** A handle on a tip at angle `offset` from θ (x′: 0°, y′: 90°, R p: p's angle) that turns θ (so do the arrows). */
  const turning = (name: string, tip: () => readonly number[], offset: () => number, enabled?: () => boolean): DragHandle => ({
    name,
    value: () => angleValue('θ', state.theta),
    key: 'turn',
    pos: (o) => {
      o[0] = tip()[0];
      o[1] = tip()[1];
    },
    enabled,
    drag: (x, y) => setTheta(dragAngleDeg(state.theta + offset(), x, y) - offset()),
  });
  const handleP: DragHandle = {
    name: tr('점 p', 'Point p'),
    value: () => ({ now: state.x, text: `p = (${fmt(state.x, 2)}, ${fmt(state.y, 2)})` }),
    pos: (o) => {
      o[0] = state.x;
      o[1] = state.y;
    },
    drag: (x, y) => {
      state.x = clampP(x);
      state.y = clampP(y);
      kit.changed();
    },
    start: () => (draggingP = true),
    end: () => {
      draggingP = false;
      kit.changed();
    },
  };
  kit.own(
    createDragger(host, stage, [
      handleP,
      turning(
        tr('회전한 점 Rp', 'Rotated point Rp'),
        () => model.pOut,
        () => model.pAngle,
        () => !model.atOrigin,
      ),
      turning(
        tr('회전한 x축의 끝 x′', 'Tip of the rotated x axis, x′'),
        () => model.ex,
        () => 0,
      ),
      turning(
        tr('회전한 y축의 끝 y′', 'Tip of the rotated y axis, y′'),
        () => model.ey,
        () => 90,
      ),
    ]),
  );

  return {
    update() {
      model = rotation2dModel(state);
      if (!draggingP) fig.fit(model.radius);
      fig.draw(state, model);
    },
    readout: () => show(kit, model),
    describe: () => describeRotation2D(state, model),
    render: (renderer, w, h) => stage.render(renderer, w, h, fig.spots.list),
  };
});
