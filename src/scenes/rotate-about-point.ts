// Scene `rotate-about-point`: slides "특정 점을 중심으로 회전 하려면?" / "한꺼번에 하면 안되나요?".
// The cyclone box turned about its lower-left corner edge by m2·m = R·T (translate so the corner sits
// on the y axis, then rotate about the origin) against setOrientationAndPos(c, (1.5, 0, 1.5)) =
// [R | t] = T·R "at once" (rotate about the box's own centre, then translate). The unrotated box m
// stays as a ghost; arcs show what swings where.
import {
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  CylinderGeometry,
  EdgesGeometry,
  Group,
  Line,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  type WebGLRenderer,
} from 'three';
import type { SceneParams } from './catalog';
import type { SceneHost } from './types';
import { ARC_POINTS, CORNER_LOCAL, HALF, rotateAboutPointModel, type RotateAboutPointModel } from './logic/rotate-about-point';
import { createStage3D } from './kit/3d/stage';
import { Mover, setObjectMatrix } from './kit/3d/mover';
import { ACCENT, PURPLE } from './kit/constants';
import { createGui, addReset } from './kit/gui';
import { LabelLayer } from './kit/labels';
import { renderTex, texBlock } from './kit/tex';
import { fmt, texMatrix } from './kit/format';
import { mat4, type Vec3 } from '../math';

type Mode = 'composed' | 'at-once' | 'both';
const MODE_NAMES: Record<string, Mode> = {
  '나눠서: m2 · m = R·T': 'composed',
  '한꺼번에: [R | t] = T·R': 'at-once',
  '둘 다 겹쳐 보기': 'both',
};
const COMPOSED_BOX = '#f3b27a';
const AT_ONCE_BOX = '#c4b0f0';
const CORNER_COLOR = '#24292f';

/** A line strip with a fixed number of points, updated in place. */
function polyline(count: number, color: string): { line: Line; set(points: readonly Vec3[]): void; material: LineBasicMaterial } {
  const geometry = new BufferGeometry();
  const attr = new BufferAttribute(new Float32Array(count * 3), 3);
  geometry.setAttribute('position', attr);
  const material = new LineBasicMaterial({ color });
  const line = new Line(geometry, material);
  line.frustumCulled = false;
  return {
    line,
    material,
    set(points) {
      const a = attr.array as Float32Array;
      for (let i = 0; i < count; i++) a.set(points[Math.min(i, points.length - 1)], i * 3);
      attr.needsUpdate = true;
    },
  };
}

const texVec = (v: Vec3) => `(${v.map((c) => fmt(c, 2)).join(',\\ ')})`;

export function mount(host: SceneHost, params: SceneParams) {
  const initial = { angle: params.angle as number, mode: params.mode as Mode };
  const state = { ...initial };
  const stage = createStage3D(host, {
    eye: [3.6, 9.6, 8.4],
    target: [0.7, -0.4, 1.2],
    axes: 4.8,
    grid: 12,
    minDistance: 5,
    maxDistance: 40,
    minHorizontalFov: 60,
  });
  const { root } = stage;

  // Shared corner-edge marker (the "왼쪽 아래 꼭지점" as seen from above: the vertical edge at x = z = −1.5).
  const cornerGeometry = new CylinderGeometry(0.08, 0.08, 2 * HALF + 0.06, 10);
  const cornerMaterial = new MeshBasicMaterial({ color: CORNER_COLOR });
  const addCorner = (parent: Group) => {
    const c = new Mesh(cornerGeometry, cornerMaterial);
    c.position.set(CORNER_LOCAL[0], 0, CORNER_LOCAL[2]);
    parent.add(c);
  };

  const composed = new Mover(COMPOSED_BOX).addTo(root);
  const atOnce = new Mover(AT_ONCE_BOX).addTo(root);
  for (const m of [composed, atOnce]) {
    addCorner(m.body);
    m.shadow.visible = false; // the box straddles the ground (y from −1.5 to 1.5, as in the slide code)
  }

  // Ghost: the box after m only (translated, not rotated).
  const ghost = new Group();
  ghost.matrixAutoUpdate = false;
  const ghostBox = new BoxGeometry(2 * HALF, 2 * HALF, 2 * HALF);
  const ghostEdges = new EdgesGeometry(ghostBox);
  const ghostFill = new MeshLambertMaterial({ color: '#8c959f', transparent: true, opacity: 0.18, depthWrite: false });
  const ghostLine = new LineBasicMaterial({ color: host.colors().muted });
  ghost.add(new Mesh(ghostBox, ghostFill), new LineSegments(ghostEdges, ghostLine));
  addCorner(ghost);
  root.add(ghost);

  const arcComposed = polyline(ARC_POINTS, ACCENT);
  const arcAtOnce = polyline(ARC_POINTS, PURPLE);
  // The two pivots: the world y axis (R·T) and the vertical through the box centre t (T·R).
  const pivotComposed = polyline(2, ACCENT);
  const pivotAtOnce = polyline(2, PURPLE);
  root.add(arcComposed.line, arcAtOnce.line, pivotComposed.line, pivotAtOnce.line);

  const labels = new LabelLayer(host.viewport);
  const muted = host.colors().muted;
  labels.set('ghost', 'm (이동만)', muted);
  labels.set('rt', 'm2·m = R·T', ACCENT);
  labels.set('tr', '[R | t] = T·R', PURPLE);
  labels.set('pivot', '회전축 (원점)', ACCENT);

  const texMain = texBlock(host.readout, 'm2 * m');
  const captionMain = texMain.parentElement!.querySelector('.readout-caption') as HTMLElement;
  const note = document.createElement('p');
  note.className = 'readout-caption';
  note.setAttribute('aria-live', 'polite');
  const noteCyclone = document.createElement('p');
  noteCyclone.className = 'readout-caption';
  noteCyclone.textContent = '※ cyclone 원본 setOrientationAndPos 는 R 대신 Rᵀ 를 써서 반대로 돕니다. 이 장면은 올바른 R_q 를 씁니다.';
  host.readout.append(note, noteCyclone);

  // The arcs are drawn just above the boxes' top faces (y = 1.5), where they are not hidden.
  const arcTop1: [number, number, number][] = Array.from({ length: ARC_POINTS }, () => [0, 0, 0]);
  const arcTop2: [number, number, number][] = Array.from({ length: ARC_POINTS }, () => [0, 0, 0]);
  const lift = (src: readonly Vec3[], dst: [number, number, number][]) => {
    src.forEach((p, i) => {
      dst[i][0] = p[0];
      dst[i][1] = HALF + 0.04;
      dst[i][2] = p[2];
    });
    return dst;
  };
  let model: RotateAboutPointModel = rotateAboutPointModel(state.angle);
  let shownAngle = state.angle;

  function update(): void {
    model = rotateAboutPointModel(shownAngle);
    const showRT = state.mode !== 'at-once';
    const showTR = state.mode !== 'composed';
    composed.setMatrix(model.composed);
    atOnce.setMatrix(model.atOnce);
    composed.body.visible = showRT;
    atOnce.body.visible = showTR;
    setObjectMatrix(ghost, model.m);
    arcComposed.set(lift(model.arcComposed, arcTop1));
    arcAtOnce.set(lift(model.arcAtOnce, arcTop2));
    arcComposed.line.visible = pivotComposed.line.visible = showRT;
    arcAtOnce.line.visible = pivotAtOnce.line.visible = showTR;
    pivotComposed.set([
      [0, -2, 0],
      [0, 2.8, 0],
    ]);
    const c = model.centerAtOnce;
    pivotAtOnce.set([
      [c[0], -2, c[2]],
      [c[0], 2.8, c[2]],
    ]);
    labels.show('rt', showRT);
    labels.show('pivot', showRT);
    labels.show('tr', showTR);

    const caption =
      state.mode === 'composed'
        ? 'm2 * m = R·T: 먼저 T (꼭지점 → 원점), 그다음 원점 기준 R'
        : state.mode === 'at-once'
          ? 'setOrientationAndPos(c, t) = [R | t] = T·R: 먼저 R (박스 중심), 그다음 T'
          : '회전 부분 R 은 같고, 마지막 열(이동)만 다름: R t 대 t';
    if (captionMain.textContent !== caption) captionMain.textContent = caption;
    if (state.mode === 'composed') renderTex(texMain, `m_2\\,m = R\\,T = ${texMatrix(model.composed, 4, 2)}`);
    else if (state.mode === 'at-once') renderTex(texMain, `[R \\mid \\mathbf t] = T\\,R = ${texMatrix(model.atOnce, 4, 2)}`);
    else {
      // Two full 4×4 matrices do not fit the panel: they share R, so show the columns that differ.
      renderTex(
        texMain,
        `R = ${texMatrix(mat4.getMat3(model.m2), 3, 2)} \\quad \\begin{aligned} R\\,T &= [R \\mid R\\mathbf t] \\\\ T\\,R &= [R \\mid \\mathbf t] \\end{aligned} \\\\ R\\mathbf t = ${texVec(model.rotatedT)},\\ \\ \\mathbf t = ${texVec(mat4.getTranslation(model.atOnce))}`,
      );
    }
    const text = model.same
      ? 'θ = 0 이면 회전이 없으므로 두 결과가 같습니다. 각도를 바꿔 보세요.'
      : 'R·T 는 꼭지점이 원점에, T·R 은 중심이 t 에 남아 서로 다릅니다. 한 번에 하려면 위치에 R t 를 넣으세요: setOrientationAndPos(c, R t).';
    if (note.textContent !== text) note.textContent = text;
    host.requestRender();
  }

  let stopPlay: (() => void) | null = null;
  const stop = () => {
    stopPlay?.();
    stopPlay = null;
  };
  const save = () => host.saveState({ angle: state.angle, mode: state.mode });
  const gui = createGui(host);
  gui
    .add(state, 'angle', -180, 180, 1)
    .name('y축 회전 θ (°)')
    .onChange(() => {
      stop();
      shownAngle = state.angle;
      update();
      save();
    });
  gui
    .add(state, 'mode', MODE_NAMES)
    .name('보기')
    .onChange(() => {
      update();
      save();
    });
  gui
    .add(
      {
        play: () => {
          stop();
          if (host.reducedMotion) {
            shownAngle = state.angle;
            update();
            return;
          }
          let time = 0;
          const target = state.angle;
          shownAngle = 0;
          update();
          stopPlay = host.animate((dt) => {
            time += dt;
            const u = Math.min(1, time / 2);
            shownAngle = target * (u * u * (3 - 2 * u));
            update();
            if (u >= 1) {
              stopPlay = null;
              return false;
            }
            return true;
          });
        },
      },
      'play',
    )
    .name('▶ 재생 (0° → θ)');
  addReset(gui, () => {
    stop();
    Object.assign(state, initial);
    shownAngle = state.angle;
    stage.orbit.reset();
    update();
    save();
  });
  update();

  return {
    render(renderer: WebGLRenderer, w: number, h: number) {
      const more = stage.render(renderer, w, h);
      const cam = stage.camera;
      const g = model.centerGhost,
        rt = model.centerComposed,
        tr = model.centerAtOnce;
      labels.place('ghost', g[0] + 0.3, g[1] + 2.1, g[2] + 1.4, cam, w, h);
      labels.place('rt', rt[0], rt[1] + 2.5, rt[2], cam, w, h);
      labels.place('tr', tr[0] + 0.6, tr[1] + 2.5, tr[2] - 0.6, cam, w, h);
      labels.place('pivot', -0.2, 3.1, 0, cam, w, h);
      return more;
    },
    onThemeChange() {
      stage.applyTheme();
      const c = host.colors();
      ghostLine.color.set(c.muted);
      labels.set('ghost', 'm (이동만)', c.muted);
    },
    dispose() {
      stop();
      gui.destroy();
      labels.dispose();
      composed.dispose();
      atOnce.dispose();
      for (const p of [arcComposed, arcAtOnce, pivotComposed, pivotAtOnce]) {
        p.line.geometry.dispose();
        p.material.dispose();
      }
      cornerGeometry.dispose();
      cornerMaterial.dispose();
      ghostBox.dispose();
      ghostEdges.dispose();
      ghostFill.dispose();
      ghostLine.dispose();
      stage.dispose();
    },
  };
}
