// Scene `slerp-movers`: @slide slerp-movers, slerp-movers-ui, slerp-movers-init. Movers A (fixed), C (fixed) and B between them:
// orientation slerp(A, C, v), position B = C·t + A(1 − t), v on the slider (MyGlWindow::testValue).
// Compare modes: slerp, normalized lerp, entrywise matrix lerp (not a rotation: the box shrinks and
// skews) and Euler-angle lerp; a grey outline keeps slerp's B for comparison. The flip toggle drops
// the "A·C < 0 → −C" rule; since A·C = 0.75 here, "−C" offers the same orientation with dot < 0.
import { BoxGeometry, BufferAttribute, BufferGeometry, EdgesGeometry, Line, LineBasicMaterial, LineSegments } from 'three';
import type { MountScene } from '../types';
import { defineScene } from '../kit/scene';
import { createStage3D } from '../kit/3d/stage';
import { Mover, setObjectMatrix } from '../kit/3d/mover';
import { ACCENT } from '../kit/constants';
import { LabelLayer } from '../kit/labels';
import { renderTex, setProse, texBlock } from '../kit/tex';
import { A_POS, C_POS, slerpMoversModel } from './logic';
import { formula, note, values } from './text';
import { describeSlerpMovers } from './describe';
import { tr } from '../../i18n/text';

const FIXED_BOX = '#b9c1cb';
const B_BOX = '#f3b27a';
const LABEL_OFFSET = 2.4;
const PLAY_SECONDS = 3;

/** Slerp's B as an outline (shown when another mode is selected) and B's straight path from A to C. */
function guides(muted: string): { outline: LineSegments; path: Line } {
  const box = new BoxGeometry(3, 3, 3);
  const outline = new LineSegments(new EdgesGeometry(box), new LineBasicMaterial({ color: muted }));
  box.dispose();
  outline.matrixAutoUpdate = false;
  const pathGeometry = new BufferGeometry();
  pathGeometry.setAttribute('position', new BufferAttribute(new Float32Array([...A_POS, ...C_POS]), 3));
  const path = new Line(pathGeometry, new LineBasicMaterial({ color: ACCENT }));
  return { outline, path };
}

export const mount: MountScene = defineScene('slerp-movers', (kit) => {
  const { host, state } = kit;
  const stage = kit.own(
    createStage3D(host, { eye: [14.5, 10.8, 14.5], target: [0, 6.0, 0], axes: 2, grid: 12, minDistance: 8, maxDistance: 60 }),
  );
  const a = new Mover(FIXED_BOX).addTo(stage.root);
  const c = new Mover(FIXED_BOX).addTo(stage.root);
  const b = new Mover(B_BOX).addTo(stage.root);
  const { outline, path } = guides(host.colors().muted);
  stage.root.add(outline, path);

  const labels = kit.own(new LabelLayer(host.viewport));
  const colorLabels = () => {
    const col = host.colors();
    (outline.material as LineBasicMaterial).color.set(col.muted);
    labels.set('A', tr('A (고정)', 'A (fixed)'), col.foreground);
    labels.set('C', tr('C (고정)', 'C (fixed)'), col.foreground);
  };
  colorLabels();
  labels.set('B', 'B', ACCENT);

  const texMain = texBlock(host.readout, 'slerp');
  const captionMain = texMain.parentElement!.querySelector('.readout-caption') as HTMLElement;
  const texValues = texBlock(host.readout);
  const noteEl = Object.assign(document.createElement('p'), { className: 'readout-caption' });
  noteEl.setAttribute('aria-live', 'polite');
  host.readout.append(noteEl);

  kit.control('t', { before: () => kit.stop() });
  kit.controls('mode', 'flip', 'negate');
  kit.playButton(tr('▶ 재생 (v: 0 → 1)', '▶ Play (v: 0 → 1)'), () => ({ seconds: PLAY_SECONDS, frame: (p) => (state.t = p) }));

  let model = slerpMoversModel(state);
  return {
    update() {
      model = slerpMoversModel(state);
      a.setMatrix(model.aMatrix);
      c.setMatrix(model.cMatrix);
      b.setMatrix(model.bMatrix);
      setObjectMatrix(outline, slerpMoversModel({ ...state, mode: 'slerp', flip: true }).bMatrix);
      outline.visible = state.mode !== 'slerp' || (state.negate && !state.flip);
    },
    readout() {
      const f = formula(state, model);
      setProse(captionMain, f.caption);
      renderTex(texMain, f.tex);
      renderTex(texValues, values(state, model));
      const text = note(state, model);
      setProse(noteEl, text);
    },
    describe: () => describeSlerpMovers(state, model),
    render(renderer, w, h) {
      const more = stage.render(renderer, w, h);
      const cam = stage.camera;
      labels.place('A', LABEL_OFFSET, A_POS[1], -LABEL_OFFSET, cam, w, h);
      labels.place('C', LABEL_OFFSET, C_POS[1], -LABEL_OFFSET, cam, w, h);
      labels.place('B', -LABEL_OFFSET, model.bPos[1], LABEL_OFFSET, cam, w, h);
      return more;
    },
    theme: colorLabels,
  };
});
