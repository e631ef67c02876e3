// Scene `spline-paths`: @slide splines. Five draggable keyframe positions joined by a
// polyline (linear), a Hermite spline (its tangents are draggable too), one Bézier curve over all
// points, a uniform cubic B-spline or a Catmull-Rom spline; a box moves along at t, oriented by
// piecewise slerp or by squad of the keyframe orientations (small axis triads at the keys). The
// plot under the numbers shows |dp/dt| and |ω| over t: the polyline's speed jumps at every key, and
// piecewise slerp's angular speed jumps too; the splines and squad are continuous.
import { Vector3 } from 'three';
import type { MountScene } from '../types';
import { defineScene, type SceneKit } from '../kit/scene';
import { createStage3D, type Stage3DOptions } from '../kit/3d/stage';
import { createDrag } from '../kit/3d/drag';
import { refreshGui } from '../kit/gui';
import { renderTex, setProse, texBlock } from '../kit/tex';
import { BOUNDS, clampPoint, pose, type Pose } from './logic';
import { SplineFigure, type SplineShape } from './figure';
import { SpeedPlot } from './speed-plot';
import { CAPTIONS, FORMULAS, seamNote, texValues } from './text';
import { describeSpline } from './describe';
import { tr } from '../../i18n/text';

type Kit = SceneKit<'spline-paths'>;
type V3 = [number, number, number];
const PLAY_SECONDS = 5;
const VIEW: Stage3DOptions = { eye: [0.6, 9.2, 9.6], target: [0, 0.4, 0.4], axes: 1.2, grid: 16 };
const HORIZONTAL = { kind: 'plane', normal: new Vector3(0, 1, 0) } as const;
const TANGENT_MAX = 12;

/** The keyframes as the figure reads them: the state's points, tangents and curve choice, and the selected key. */
class Keyframes implements SplineShape {
  selected = 0;
  constructor(private readonly state: Kit['state']) {}
  get curve() {
    return this.state.curve;
  }
  get others() {
    return this.state.others;
  }
  get points() {
    return this.state.points;
  }
  get tangents() {
    return this.state.tangents;
  }
}

/** The readout: caption, formula, live numbers, the seam note and the speed plot. */
function splineReadout(kit: Kit) {
  const { host } = kit;
  const formula = texBlock(host.readout, ' ');
  const caption = formula.previousElementSibling as HTMLElement;
  const values = texBlock(host.readout);
  const note = Object.assign(document.createElement('p'), { className: 'readout-caption' });
  note.setAttribute('aria-live', 'polite');
  host.readout.append(note);
  return { formula, caption, values, note, plot: new SpeedPlot(kit) };
}

export const mount: MountScene = defineScene('spline-paths', (kit) => {
  const { host, state } = kit;
  const keys = new Keyframes(state);
  const n = keys.points.length;
  const stage = kit.own(createStage3D(host, { ...VIEW, minDistance: 5, maxDistance: 50, minHorizontalFov: 72 }));
  const fig = new SplineFigure(kit, stage, n);
  const ro = splineReadout(kit);

  let drawnFor = '';
  let dirty = true;
  let current: Pose = pose(state.curve, state.orient, keys.points, keys.tangents, state.t);
  /** The keyframes changed: redraw the curves and the plot at the next update. */
  const edited = () => {
    dirty = true;
    kit.changed();
  };

  const edit = addEditControls(kit, keys, edited);
  const names = [
    ...keys.points.map((_, i) => tr(`키프레임 p${i}`, `Keyframe p${i}`)),
    ...keys.points.map((_, i) => tr(`p${i} 의 접선 끝`, `Tip of p${i}'s tangent`)),
  ];
  kit.own(
    createDrag(host, {
      camera: stage.camera,
      orbit: stage.orbit,
      handles: [...fig.handles, ...fig.tips],
      names,
      surface: () => HORIZONTAL,
      onStart: (i) => edit.select(i % n),
      onDrag: (i, p) => {
        if (i < n) keys.points[i] = clampPoint([p.x, keys.points[i][1], p.z]) as V3;
        else dragTangent(keys, i - n, p.x, p.z);
        edit.sync();
        edited();
      },
    }),
  );

  return {
    update() {
      const key = `${state.curve}|${state.orient}|${state.others}|${keys.selected}`;
      if (dirty || key !== drawnFor) {
        fig.draw(keys);
        ro.plot.draw(keys, state.orient);
      }
      dirty = false;
      drawnFor = key;
      current = pose(state.curve, state.orient, keys.points, keys.tangents, state.t);
      fig.place(current);
      ro.plot.mark(current);
    },
    readout() {
      setProse(ro.caption, CAPTIONS[state.curve]);
      renderTex(ro.formula, FORMULAS[state.curve]);
      renderTex(ro.values, texValues(current));
      const text = seamNote(state.curve, state.orient, keys.points, keys.tangents);
      setProse(ro.note, text);
    },
    describe: () => describeSpline(state.curve, state.orient, current),
    render(renderer, w, h) {
      ro.plot.fit();
      const more = stage.render(renderer, w, h);
      fig.placeLabels(keys.points, stage.camera, w, h);
      return more;
    },
    theme: () => fig.theme(),
    reset() {
      keys.selected = 0;
      edit.sync();
      dirty = true;
    },
  };
});

/** Tangent k from its dragged tip at (x, z): the tip sits at p + m/3. */
function dragTangent(keys: Keyframes, k: number, x: number, z: number): void {
  const q = keys.points[k];
  const clampM = (v: number) => Math.max(-TANGENT_MAX, Math.min(TANGENT_MAX, v));
  keys.tangents[k] = [clampM(3 * (x - q[0])), keys.tangents[k][1], clampM(3 * (z - q[2]))];
}

/** The play button, "다른 곡선도 흐리게" and the keyboard equivalents of dragging: pick a point, move it with sliders. */
function addEditControls(kit: Kit, keys: Keyframes, edited: () => void) {
  kit.controls('curve', 'orient');
  kit.control('t', { before: () => kit.stop() });
  kit.playButton(tr('▶ 재생 (t: 0 → 1)', '▶ Play (t: 0 → 1)'), () => ({
    seconds: PLAY_SECONDS,
    frame: (p) => {
      kit.state.t = p;
    },
  }));
  kit.control('others')[0].onChange(edited);
  const e = { index: 0, x: 0, y: 0, z: 0, mx: 0, mz: 0 };
  const folder = kit.gui.addFolder(tr('제어점 (키보드로 이동)', 'Move control points'));
  folder.close();
  const sync = () => {
    const i = (e.index = keys.selected);
    [e.x, e.y, e.z] = keys.points[i];
    [e.mx, , e.mz] = keys.tangents[i];
    refreshGui(folder);
  };
  const fromEdit = () => {
    const i = (keys.selected = e.index);
    keys.points[i] = clampPoint([e.x, e.y, e.z]) as V3;
    keys.tangents[i] = [e.mx, keys.tangents[i][1], e.mz];
    edited();
  };
  const select = (i: number) => {
    keys.selected = i;
    sync();
    edited();
  };
  folder
    .add(e, 'index', 0, keys.points.length - 1, 1)
    .name(tr('점 pᵢ 의 i', 'Point index i (pᵢ)'))
    .onChange((i: number) => select(i));
  folder.add(e, 'x', BOUNDS.x[0], BOUNDS.x[1], 0.1).name('x').onChange(fromEdit);
  folder.add(e, 'y', BOUNDS.y[0], BOUNDS.y[1], 0.1).name(tr('y (높이)', 'y (height)')).onChange(fromEdit);
  folder.add(e, 'z', BOUNDS.z[0], BOUNDS.z[1], 0.1).name('z').onChange(fromEdit);
  folder.add(e, 'mx', -TANGENT_MAX, TANGENT_MAX, 0.1).name(tr('Hermite 접선 m 의 x', 'Hermite tangent m: x')).onChange(fromEdit);
  folder.add(e, 'mz', -TANGENT_MAX, TANGENT_MAX, 0.1).name(tr('Hermite 접선 m 의 z', 'Hermite tangent m: z')).onChange(fromEdit);
  sync();
  return { sync, select };
}
