// Scene `two-vectors`: the quaternion that turns v1 onto v2
// (@slide quat-two-vectors, quat-two-vectors-parallel, quat-two-vectors-antiparallel). Both tips are dragged on the unit sphere; the readout shows the
// chosen formula with live numbers and how far q v1 q⁻¹ lands from v2 for all three. Presets show
// the nearly parallel and the (nearly) antiparallel cases, where the formulas differ.
import { Vector3 } from 'three';
import type { MountScene } from '../types';
import { defineScene } from '../kit/scene';
import { createStage3D, type Stage3DOptions } from '../kit/3d/stage';
import { createDrag } from '../kit/3d/drag';
import { DirectionSliders } from '../kit/3d/direction';
import { LabelLayer } from '../kit/labels';
import type { Vec3 } from '../../math';
import { twoVectorsModel } from './logic';
import { TwoVectorsFigure } from './figure';
import { twoVectorsText } from './text';
import { describeTwoVectors } from './describe';
import { setProse, texLines } from '../kit/tex';
import { fmtVec } from '../kit/format';
import type { TwoVectorsFormula, TwoVectorsModel } from './logic';
import { tr } from '../../i18n/text';

/** The camera's first view and its limits. */
const VIEW: Stage3DOptions = { eye: [2.2, 1.9, 3.1], target: [0, 0.15, 0], grid: 4, axes: 0, minDistance: 1.8, maxDistance: 12 };

/** The presets' buttons: the nearly parallel, the antiparallel and the nearly antiparallel case. */
const PRESETS: readonly { name: string; v1: Vec3; v2: Vec3 }[] = [
  { name: tr('거의 평행 (0.0057°)', 'Nearly parallel (0.0057°)'), v1: [1, 0, 0], v2: [1, 0.0001, 0] },
  { name: tr('반대 방향', 'Opposite'), v1: [1, 0, 0], v2: [-1, 0, 0] },
  { name: tr('거의 반대', 'Nearly opposite'), v1: [1, 0, 0], v2: [-1, 0.0001, 0] },
];

/** The readout in `parent` (text.ts); returns the function that shows model `m` computed by formula `f`. */
function twoVectorsReadout(parent: HTMLElement): (m: TwoVectorsModel, f: TwoVectorsFormula) => void {
  const lines = texLines(parent, 2);
  const check = Object.assign(document.createElement('p'), { className: 'readout-caption' });
  lines.note.before(check);
  lines.note.setAttribute('role', 'status');
  return (m, f) => {
    const text = twoVectorsText(m, f);
    text.lines.forEach((l, i) => lines.line(i, l.caption, l.tex));
    setProse(check, text.check);
    check.hidden = !text.check;
    setProse(lines.note, text.note);
    lines.note.hidden = !text.note;
  };
}

export const mount: MountScene = defineScene('two-vectors', (kit) => {
  const { host, state } = kit;
  const stage = kit.own(createStage3D(host, VIEW));
  const labels = kit.own(new LabelLayer(host.viewport));
  const fig = new TwoVectorsFigure(host, stage.root, labels);
  const readout = twoVectorsReadout(host.readout);

  kit.control('formula');
  const SLIDERS = [
    ['v1', [tr('v₁ 방위각 (°)', 'v₁ azimuth (°)'), tr('v₁ 고도 (°)', 'v₁ elevation (°)')]],
    ['v2', [tr('v₂ 방위각 (°)', 'v₂ azimuth (°)'), tr('v₂ 고도 (°)', 'v₂ elevation (°)')]],
  ] as const;
  const sliders = SLIDERS.map(
    ([key, names]) =>
      new DirectionSliders(
        kit.gui,
        names,
        0.5,
        () => state[key],
        (d) => {
          state[key] = [...d];
          kit.changed();
        },
      ),
  );
  /** The sliders' angles for the vectors (at a pole the azimuth stays). */
  const syncSliders = () => SLIDERS.forEach(([key], i) => sliders[i].read(state[key]));
  const preset = (p: (typeof PRESETS)[number]) => () => {
    state.v1 = [...p.v1];
    state.v2 = [...p.v2];
    syncSliders();
    kit.changed();
  };
  for (const p of PRESETS) kit.gui.add({ preset: preset(p) }, 'preset').name(p.name);
  kit.own(
    createDrag(host, {
      camera: stage.camera,
      orbit: stage.orbit,
      handles: fig.handles,
      names: [tr('벡터 v₁ 의 끝', 'Tip of vector v₁'), tr('벡터 v₂ 의 끝', 'Tip of vector v₂')],
      value: (i) => {
        const v = i === 0 ? state.v1 : state.v2;
        return { now: v[0], text: `v${i === 0 ? '₁' : '₂'} = ${fmtVec(v, 2)}` };
      },
      surface: () => ({ kind: 'sphere', center: new Vector3(), radius: 1 }),
      onDrag: (i, p) => {
        if (i === 0) state.v1 = [p.x, p.y, p.z];
        else state.v2 = [p.x, p.y, p.z];
        syncSliders();
        kit.changed();
      },
    }),
  );

  let model = twoVectorsModel(state);
  return {
    update() {
      model = twoVectorsModel(state);
      fig.update(model);
    },
    readout: () => readout(model, state.formula),
    describe: () => describeTwoVectors(model, state.formula),
    render(renderer, w, h) {
      const more = stage.render(renderer, w, h);
      fig.placeLabels(model, stage.camera, w, h);
      return more;
    },
    theme: () => fig.theme(),
    reset: syncSliders,
  };
});
