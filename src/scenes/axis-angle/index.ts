// Scene `axis-angle`: Rodrigues' rotation, drawn as the slides decompose it. p = a + b with a
// along the axis (stays) and b across it (turns by θ in the plane ⟂ r̂, on the circle drawn there),
// the rotated p′, and R(p, r̂, θ) = cos θ p + (1 − cos θ)(p·r̂) r̂ + sin θ (r̂ × p) with live numbers.
// The axis tip and p's tip can be dragged; sliders do the same from the keyboard.
import { Vector3 } from 'three';
import type { MountScene } from '../types';
import { defineScene, type SceneKit } from '../kit/scene';
import { createStage3D, type Stage3D, type Stage3DOptions } from '../kit/3d/stage';
import { createDrag, type Drag3D } from '../kit/3d/drag';
import { DirectionSliders } from '../kit/3d/direction';
import { LabelLayer } from '../kit/labels';
import { setProse, texLines } from '../kit/tex';
import { fmtVec } from '../kit/format';
import { axisAngleModel, type AxisAngleModel } from './logic';
import { AxisAngleFigure, HANDLE_R } from './figure';
import { axisAngleText } from './text';
import { describeAxisAngle } from './describe';
import { tr } from '../../i18n/text';

/** The camera's first view and its limits. */
const VIEW: Stage3DOptions = { eye: [2.3, 2.1, 3.2], target: [0.25, 0.6, 0], grid: 4, axes: 0.7, minDistance: 1.5, maxDistance: 14 };

const PLAY_SECONDS = 2.5;
const P_LIMIT = 2;

/** The readout: the formula line, θ with a and b, and a note for degenerate cases (text.ts). */
function axisAngleReadout(parent: HTMLElement): (m: AxisAngleModel, thetaDeg: number) => void {
  const lines = texLines(parent, 3);
  lines.note.setAttribute('role', 'status');
  return (m, thetaDeg) => {
    const text = axisAngleText(m, thetaDeg);
    text.lines.forEach((l, i) => lines.line(i, l?.caption ?? '', l?.tex ?? null));
    setProse(lines.note, text.note);
    lines.note.hidden = !text.note;
  };
}

/** Dragging the axis tip (on a sphere) and p's tip (on a plane facing the camera). */
function addDrag(kit: SceneKit<'axis-angle'>, fig: AxisAngleFigure, dir: DirectionSliders, stage: Stage3D): Drag3D {
  const { state } = kit;
  const clamp = (x: number) => Math.round(Math.min(P_LIMIT, Math.max(-P_LIMIT, x)) * 100) / 100;
  const drag = createDrag(kit.host, {
    camera: stage.camera,
    orbit: stage.orbit,
    handles: [fig.axisHandle, fig.pHandle],
    names: [tr('회전축 r̂ 의 끝', 'Tip of the rotation axis r̂'), tr('벡터 p 의 끝', 'Tip of the vector p')],
    value: (i) =>
      i === 0 ? { now: state.axis[0], text: `r̂ = ${fmtVec(state.axis, 2)}` } : { now: state.p[0], text: `p = ${fmtVec(state.p, 2)}` },
    surface: (i) => (i === 0 ? { kind: 'sphere', center: new Vector3(), radius: HANDLE_R } : { kind: 'plane', normal: 'camera' }),
    onDrag: (i, pt) => {
      kit.stop();
      if (i === 0) {
        state.axis = [pt.x / HANDLE_R, pt.y / HANDLE_R, pt.z / HANDLE_R];
        dir.read(state.axis);
      } else state.p.splice(0, 3, clamp(pt.x), clamp(pt.y), clamp(pt.z));
      kit.changed();
    },
    // The camera reframes once the drag ends (moving it under the pointer would drag p further out).
    onEnd: () => kit.changed(),
  });
  return kit.own(drag);
}

export const mount: MountScene = defineScene('axis-angle', (kit) => {
  const { host, state, initial } = kit;
  const stage = kit.own(createStage3D(host, VIEW));
  const labels = kit.own(new LabelLayer(host.viewport));
  const fig = new AxisAngleFigure(host, stage.root, labels);
  const readout = axisAngleReadout(host.readout);

  /** θ drawn while the play button runs (null: the slider's θ). */
  let playing: number | null = null;
  const theta = () => playing ?? state.theta;
  const stop = () => kit.stop();
  kit.control('theta', { before: stop });
  const dir = new DirectionSliders(
    kit.gui,
    [tr('축 방위각 (°)', 'Axis azimuth (°)'), tr('축 고도 (°)', 'Axis elevation (°)')],
    1,
    () => state.axis,
    (d) => {
      stop();
      state.axis = [...d];
      kit.changed();
    },
  );
  kit.control('p', { before: stop });
  kit.playButton(tr('재생: θ 를 0° 부터', 'Play: θ from 0°'), () => {
    const target = state.theta;
    return { seconds: PLAY_SECONDS, frame: (p) => (playing = target * p), end: () => (playing = null) };
  });
  const drag = addDrag(kit, fig, dir, stage);

  let model = axisAngleModel(state);
  return {
    update() {
      model = axisAngleModel({ ...state, theta: theta() });
      // The axis handle stays where the axis points (or at its sliders' direction when the axis is zero).
      fig.update(model, theta(), model.zeroAxis ? dir.direction : model.r);
      if (drag.active < 0) stage.keepInView(fig.inView);
    },
    readout: () => readout(model, theta()),
    describe: () => describeAxisAngle(model, theta()),
    render(renderer, w, h) {
      const more = stage.render(renderer, w, h);
      fig.placeLabels(model, theta(), stage.camera, w, h);
      return more;
    },
    theme: () => fig.theme(),
    reset: () => dir.read(initial.axis, 0),
  };
});
