// Scene `quaternion-box`: the cyclone Mover (3×3×3 box, red/green/blue axis lines, flat shadow)
// oriented by the unit quaternion q = (cos θ/2, sin θ/2·r̂) from axis + angle; its 4×4 matrix
// (setOrientationAndPos done right) with live numbers; q vs −q (same box, same matrix); and a
// vector p turned by q p q⁻¹.
import type { MountScene } from '../types';
import { defineScene } from '../kit/scene';
import { createStage3D, type Stage3DOptions } from '../kit/3d/stage';
import { ACCENT, PURPLE } from '../kit/constants';
import { LabelLayer } from '../kit/labels';
import { setProse, texLines } from '../kit/tex';
import type { Vec3 } from '../../math';
import { quaternionBoxModel, type QuaternionBoxModel, type QuaternionBoxState } from './logic';
import { boxLabels, boxLines } from './text';
import { QuaternionBoxFigure } from './figure';
import { describeBox } from './describe';
import { tr } from '../../i18n/text';

/** The camera's first view and its limits. */
const VIEW: Stage3DOptions = { eye: [7, 6.2, 9.4], target: [0, 2.4, 0], grid: 12, axes: 1.5, minDistance: 5, maxDistance: 40 };

/** Examples from the slides (axis, angle). */
const PRESETS: Record<string, { axis: Vec3; angle: number }> = {
  [tr('z축 90°', '90° about z')]: { axis: [0, 0, 1], angle: 90 },
  [tr('y축 45°', '45° about y')]: { axis: [0, 1, 0], angle: 45 },
  [tr('y축 60°', '60° about y')]: { axis: [0, 1, 0], angle: 60 },
  [tr('z축 120°', '120° about z')]: { axis: [0, 0, 1], angle: 120 },
  [tr('x축 180°', '180° about x')]: { axis: [1, 0, 0], angle: 180 },
  [tr('(1, 0, −1) 60°', '60° about (1, 0, −1)')]: { axis: [1, 0, -1], angle: 60 },
};

/** The readout: q (or −q), the matrix M, p′ (text.ts), and a note for a zero axis. */
function boxReadout(parent: HTMLElement): (m: QuaternionBoxModel, s: QuaternionBoxState) => void {
  const lines = texLines(parent, 3);
  lines.note.setAttribute('role', 'status');
  return (m, s) => {
    boxLines(m, s).forEach((l, i) => lines.line(i, l.caption, l.tex));
    setProse(lines.note, m.note);
    lines.note.hidden = !m.note;
  };
}

export const mount: MountScene = defineScene('quaternion-box', (kit) => {
  const { host, state } = kit;
  const stage = kit.own(createStage3D(host, VIEW));
  const labels = kit.own(new LabelLayer(host.viewport));
  const fig = new QuaternionBoxFigure(stage.root, labels);
  const readout = boxReadout(host.readout);
  let model = quaternionBoxModel(state);
  const setLabels = () => {
    const text = boxLabels(model, state);
    labels.set('r', text.axis, PURPLE);
    labels.set('p', 'p', host.colors().muted);
    labels.set('pp', text.turned, ACCENT);
  };
  setLabels();

  kit.controls('angle', 'axis', 'negate');
  const ui = { preset: '' };
  kit.gui
    .add(ui, 'preset', ['', ...Object.keys(PRESETS)])
    .name(tr('슬라이드 예제', 'Examples from the slides'))
    .onChange((key: string) => {
      const p = PRESETS[key];
      if (!p) return;
      state.axis.splice(0, 3, ...p.axis);
      state.angle = p.angle;
      kit.changed();
    });

  return {
    update() {
      model = quaternionBoxModel(state);
      fig.update(model, state.negate);
    },
    readout() {
      readout(model, state);
      setLabels();
    },
    describe: () => describeBox(model, state),
    render(renderer, w, h) {
      const more = stage.render(renderer, w, h);
      fig.placeLabels(model, state.negate, stage.camera, w, h);
      return more;
    },
    theme: setLabels,
    reset: () => (ui.preset = ''),
  };
});
