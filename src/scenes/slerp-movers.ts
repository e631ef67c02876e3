// Scene `slerp-movers`: the slides' "Slerp 연습". Movers A (fixed), C (fixed) and B between them:
// orientation slerp(A, C, v), position B = C·t + A(1 − t), v on the slider (MyGlWindow::testValue).
// Compare modes: slerp, normalized lerp, entrywise matrix lerp (not a rotation: the box shrinks and
// skews) and Euler-angle lerp; a grey outline keeps slerp's B for comparison. The flip toggle drops
// the "A·C < 0 → −C" rule; since A·C = 0.75 here, "−C" offers the same orientation with dot < 0.
import {
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  EdgesGeometry,
  Group,
  Line,
  LineBasicMaterial,
  LineSegments,
  type WebGLRenderer,
} from 'three';
import type { SceneParams } from './catalog';
import type { SceneHost } from './types';
import { A_POS, C_POS, slerpMoversModel, type SlerpMode, type SlerpMoversModel } from './logic/slerp-movers';
import { createStage3D } from './kit/3d/stage';
import { Mover, setObjectMatrix } from './kit/3d/mover';
import { ACCENT } from './kit/constants';
import { createGui, addReset } from './kit/gui';
import { playFor } from './kit/play';
import { LabelLayer } from './kit/labels';
import { renderTex, texBlock } from './kit/tex';
import { fmt, fmtDeg } from './kit/format';
import { quat, type Quat } from '../math';

const FIXED_BOX = '#b9c1cb';
const B_BOX = '#f3b27a';
const MODE_NAMES: Record<string, SlerpMode> = {
  'slerp (구면 선형)': 'slerp',
  'nlerp (lerp 후 정규화)': 'nlerp',
  '행렬 lerp': 'matrix-lerp',
  'Euler 각 lerp (x-y-z)': 'euler-lerp',
};
const LABEL_OFFSET = 2.4;

const texQuat = (q: Quat, d = 3) => `(${[q.w, q.x, q.y, q.z].map((c) => fmt(c, d)).join(',\\ ')})`;
const texDeg3 = (v: readonly number[]) => `(${v.map((c) => `${fmt(c, 1)}^\\circ`).join(',\\ ')})`;

export function mount(host: SceneHost, params: SceneParams) {
  const initial = {
    t: params.t as number,
    mode: params.mode as SlerpMode,
    flip: params.flip as boolean,
    negate: (params.negate as boolean | undefined) ?? false,
  };
  const state = { ...initial };
  const stage = createStage3D(host, { eye: [14.5, 10.8, 14.5], target: [0, 6.0, 0], axes: 2, grid: 12, minDistance: 8, maxDistance: 60 });
  const { root } = stage;

  const a = new Mover(FIXED_BOX).addTo(root);
  const c = new Mover(FIXED_BOX).addTo(root);
  const b = new Mover(B_BOX).addTo(root);

  // Slerp's B as an outline, shown when another mode is selected.
  const edgesSource = new BoxGeometry(3, 3, 3);
  const edges = new EdgesGeometry(edgesSource);
  edgesSource.dispose();
  const outlineMaterial = new LineBasicMaterial({ color: host.colors().muted });
  const outline = new LineSegments(edges, outlineMaterial);
  outline.matrixAutoUpdate = false;
  // The straight path of B's position (the lerp of A's and C's positions).
  const pathGeometry = new BufferGeometry();
  pathGeometry.setAttribute('position', new BufferAttribute(new Float32Array([...A_POS, ...C_POS]), 3));
  const pathMaterial = new LineBasicMaterial({ color: ACCENT, transparent: true, opacity: 0.6 });
  const path = new Line(pathGeometry, pathMaterial);
  const group = new Group();
  group.add(outline, path);
  root.add(group);

  const labels = new LabelLayer(host.viewport);
  const fg = host.colors().foreground;
  labels.set('A', 'A (고정)', fg);
  labels.set('C', 'C (고정)', fg);
  labels.set('B', 'B', ACCENT);

  const texMain = texBlock(host.readout, 'slerp');
  const captionMain = texMain.parentElement!.querySelector('.readout-caption') as HTMLElement;
  const texValues = texBlock(host.readout);
  const note = document.createElement('p');
  note.className = 'readout-caption';
  note.setAttribute('aria-live', 'polite');
  host.readout.append(note);

  let model: SlerpMoversModel = slerpMoversModel(state);

  function update(): void {
    model = slerpMoversModel(state);
    a.setMatrix(model.aMatrix);
    c.setMatrix(model.cMatrix);
    b.setMatrix(model.bMatrix);
    const ref = slerpMoversModel({ ...state, mode: 'slerp', flip: true });
    setObjectMatrix(outline, ref.bMatrix);
    outline.visible = state.mode !== 'slerp' || (state.negate && !state.flip);

    const cName = state.negate ? '(-C)' : 'C';
    const cUsed = model.flipped ? (state.negate ? 'C' : '(-C)') : cName;
    let caption: string;
    let main: string;
    switch (state.mode) {
      case 'slerp':
        caption = 'slerp: 두 사원수 사이의 호를 같은 각속도로';
        main = `q_B = \\tfrac{\\sin(1-t)\\alpha}{\\sin\\alpha}A + \\tfrac{\\sin t\\alpha}{\\sin\\alpha}${cUsed},\\ \\ \\alpha = ${fmt((model.alpha * 180) / Math.PI, 1)}^\\circ`;
        break;
      case 'nlerp':
        caption = 'nlerp: 직선으로 섞은 뒤 길이를 1로 (같은 길, 속도는 일정하지 않음)';
        main = `q_B = \\frac{(1-t)A + t${cUsed}}{\\lVert (1-t)A + t${cUsed} \\rVert}`;
        break;
      case 'matrix-lerp':
        caption = '행렬 lerp: 성분마다 섞기 (회전 행렬이 아님)';
        main = `M_B = (1-t)R_A + t\\,R_C`;
        break;
      default:
        caption = 'Euler 각 lerp (x-y-z Euler): 각도 세 개를 각각 섞기';
        main = `\\begin{aligned} \\mathbf e_B &= (1-t)\\,\\mathbf e_A + t\\,\\mathbf e_C = ${texDeg3(model.eulerB)} \\\\ \\mathbf e_A &= ${texDeg3(model.eulerA)} \\\\ \\mathbf e_C &= ${texDeg3(model.eulerC)} \\end{aligned}`;
    }
    if (captionMain.textContent !== caption) captionMain.textContent = caption;
    renderTex(texMain, main);
    const pos = `p_B = C\\,t + A(1-t) = (${model.bPos.map((x) => fmt(x, 2)).join(',\\ ')})`;
    if (state.mode === 'matrix-lerp') {
      const l = model.columnLengths;
      renderTex(
        texValues,
        `t = ${fmt(model.t, 2)}:\\ \\det M_B = ${fmt(model.det, 3)},\\ \\angle(x', y') = ${fmt(model.xyAngleDeg, 1)}^\\circ \\\\ (|x'|, |y'|, |z'|) = (${l.map((x) => fmt(x, 2)).join(',\\ ')}) \\\\ ${pos}`,
      );
    } else {
      renderTex(texValues, `t = ${fmt(model.t, 2)}:\\ q_B = ${texQuat(model.bQuat ?? quat.identity())} \\\\ ${pos}`);
    }

    let text: string;
    if (state.mode === 'matrix-lerp') {
      text = model.isRotation
        ? '양 끝 (t = 0, 1) 에서는 회전 행렬입니다. t 를 움직이면 박스가 줄어들고 찌그러집니다 (q 와 −q 는 같은 행렬이라 flip 과 무관).'
        : `회전이 아님: det = ${fmt(model.det, 2)} ≠ 1, 축 길이 ≠ 1, 축 사이 각 ≠ 90° → 박스가 줄고 찌그러짐. 회색 윤곽은 slerp 의 B.`;
    } else if (state.mode === 'euler-lerp') {
      text = `Euler 각 lerp 는 다른 길로 돕니다: slerp 의 B (회색 윤곽) 와 ${fmtDeg(model.vsSlerpDeg)} 차이. flip 은 사원수에만 해당.`;
    } else if (!state.negate) {
      text = `A·C = ${fmt(model.dot, 3)} ≥ 0: 뒤집을 필요가 없어 이 값에서는 flip 토글이 차이를 만들지 않습니다. "C 대신 −C" 를 켜 보세요 (같은 방향, 내적 < 0).`;
    } else if (model.flipped) {
      text = `A·(−C) = ${fmt(model.dot, 3)} < 0 → −(−C) = C 로 바꿔 짧은 길 (전체 ${fmtDeg(model.pathDeg)}) 로 보간.`;
    } else {
      text = `A·(−C) = ${fmt(model.dot, 3)} < 0 인데 뒤집지 않음 → 먼 길: 전체 ${fmtDeg(model.pathDeg)} 중 ${fmtDeg(model.travelledDeg)} 돌았음 (회색 윤곽 = 짧은 길).`;
    }
    if (state.mode === 'nlerp' && !(state.negate && !state.flip)) {
      text = `nlerp 은 slerp 과 같은 길이지만 속도가 다름: 같은 t 에서 ${fmtDeg(model.vsSlerpDeg, 2)} 차이 (${state.negate ? 'A·(−C)' : 'A·C'} = ${fmt(model.dot, 3)}).`;
    }
    if (note.textContent !== text) note.textContent = text;
    host.requestRender();
  }

  let stopPlay: (() => void) | null = null;
  const stop = () => {
    stopPlay?.();
    stopPlay = null;
  };
  const save = () => host.saveState({ t: state.t, mode: state.mode, flip: state.flip, negate: state.negate });
  const gui = createGui(host);
  const tCtl = gui
    .add(state, 't', 0, 1, 0.01)
    .name('v (testValue)')
    .onChange(() => {
      stop();
      update();
      save();
    });
  gui
    .add(state, 'mode', MODE_NAMES)
    .name('보간 방법')
    .onChange(() => {
      update();
      save();
    });
  gui
    .add(state, 'flip')
    .name('내적 < 0 이면 −q (flip)')
    .onChange(() => {
      update();
      save();
    });
  gui
    .add(state, 'negate')
    .name('C 대신 −C (같은 방향)')
    .onChange(() => {
      update();
      save();
    });
  gui
    .add(
      {
        play: () => {
          stop();
          const frame = (p: number) => {
            state.t = p;
            tCtl.updateDisplay();
            update();
          };
          stopPlay = playFor(host, 3, frame, () => {
            stopPlay = null;
            save();
          });
        },
      },
      'play',
    )
    .name('▶ 재생 (v: 0 → 1)');
  addReset(gui, () => {
    stop();
    Object.assign(state, initial);
    stage.orbit.reset();
    update();
    save();
  });
  update();

  return {
    render(renderer: WebGLRenderer, w: number, h: number) {
      const more = stage.render(renderer, w, h);
      const cam = stage.camera;
      labels.place('A', LABEL_OFFSET, A_POS[1], -LABEL_OFFSET, cam, w, h);
      labels.place('C', LABEL_OFFSET, C_POS[1], -LABEL_OFFSET, cam, w, h);
      labels.place('B', -LABEL_OFFSET, model.bPos[1], LABEL_OFFSET, cam, w, h);
      return more;
    },
    onThemeChange() {
      stage.applyTheme();
      const col = host.colors();
      outlineMaterial.color.set(col.muted);
      labels.set('A', 'A (고정)', col.foreground);
      labels.set('C', 'C (고정)', col.foreground);
    },
    dispose() {
      stop();
      gui.destroy();
      labels.dispose();
      a.dispose();
      b.dispose();
      c.dispose();
      edges.dispose();
      outlineMaterial.dispose();
      pathGeometry.dispose();
      pathMaterial.dispose();
      stage.dispose();
    },
  };
}
