// Scene `quaternion-compose`: "Y축으로 45도로 회전한 후에 x축으로 90도 회전" against the reverse
// order, side by side (two sub-viewports of one canvas, one shared camera): q_x q_y (Y first) on
// the left, q_y q_x (X first) on the right. Step 0 → 1 → 2 applies one rotation at a time about the
// fixed world axes (drawn through the box centre), with the previous state as a ghost.
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  ConeGeometry,
  EdgesGeometry,
  BoxGeometry,
  Float32BufferAttribute,
  Line,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  Quaternion,
  Vector3,
  type WebGLRenderer,
} from 'three';
import type { SceneParams } from './catalog';
import type { SceneHost } from './types';
import { ARC_POINTS, CENTER, composeModel, stepArc, type ComposeModel, type ComposeSide } from './logic/quaternion-compose';
import { createStage3D } from './kit/3d/stage';
import { Mover, setObjectMatrix } from './kit/3d/mover';
import { ACCENT, AXIS_COLORS, AXIS_X, AXIS_Y, PURPLE } from './kit/constants';
import { createGui, addReset } from './kit/gui';
import { LabelLayer } from './kit/labels';
import { renderTex, texBlock } from './kit/tex';
import { fmt, fmtDeg } from './kit/format';
import type { Quat } from '../math';

const AXIS_LEN = 4.2;
const BOX_COLORS = ['#f3b27a', '#c4b0f0'] as const;
const UP = new Vector3(0, 1, 0);

interface SideView {
  readonly mover: Mover;
  readonly ghost: LineSegments;
  readonly arc: Line;
  readonly arcPositions: BufferAttribute;
  readonly head: Mesh;
  readonly arcMaterial: LineBasicMaterial;
  readonly headMaterial: MeshBasicMaterial;
}

const texQuat = (q: Quat): string => `(${[q.w, q.x, q.y, q.z].map((c) => fmt(c, 3)).join(',\\ ')})`;

/** "q_x(90°) q_y(45°)" for the factors applied so far (right to left). */
function texProduct(s: ComposeSide): string {
  const f = (axis: string, deg: number) => `q_${axis}(${fmt(deg, deg % 1 ? 1 : 0)}^\\circ)`;
  if (s.first.deg === 0) return 'q';
  if (s.second.deg === 0) return f(s.first.axis, s.first.deg);
  return `${f(s.second.axis, s.second.deg)}\\,${f(s.first.axis, s.first.deg)}`;
}

export function mount(host: SceneHost, params: SceneParams) {
  const initialStep = Math.round(params.step as number);
  const state = { step: initialStep };
  let progress = initialStep;
  const stage = createStage3D(host, {
    eye: [11, 9.2, 14.3],
    target: [CENTER[0], CENTER[1] - 0.3, CENTER[2]],
    axes: 0,
    grid: 10,
    minDistance: 6,
    maxDistance: 40,
  });
  const { root, camera } = stage;

  // The fixed world axes through the box centre (thin lines, x red / y green / z blue).
  const axisGeometry = new BufferGeometry();
  const axisPos: number[] = [];
  const axisCol: number[] = [];
  AXIS_COLORS.forEach((hex, i) => {
    const c = new Color(hex);
    const d = [0, 0, 0];
    d[i] = AXIS_LEN;
    axisPos.push(CENTER[0] - d[0], CENTER[1] - d[1], CENTER[2] - d[2], CENTER[0] + d[0], CENTER[1] + d[1], CENTER[2] + d[2]);
    axisCol.push(c.r, c.g, c.b, c.r, c.g, c.b);
  });
  axisGeometry.setAttribute('position', new Float32BufferAttribute(axisPos, 3));
  axisGeometry.setAttribute('color', new Float32BufferAttribute(axisCol, 3));
  const fixedAxes = new LineSegments(axisGeometry, new LineBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.75 }));
  root.add(fixedAxes);

  const boxForEdges = new BoxGeometry(3, 3, 3);
  const ghostGeometry = new EdgesGeometry(boxForEdges);
  boxForEdges.dispose();
  const headGeometry = new ConeGeometry(0.16, 0.45, 12);
  const ghostMaterial = new LineBasicMaterial({ color: host.colors().muted, transparent: true, opacity: 0.8 });
  const sides: SideView[] = [0, 1].map((i) => {
    const mover = new Mover(BOX_COLORS[i]).addTo(root);
    const ghost = new LineSegments(ghostGeometry, ghostMaterial);
    ghost.matrixAutoUpdate = false;
    const arcGeometry = new BufferGeometry();
    const arcPositions = new BufferAttribute(new Float32Array(ARC_POINTS * 3), 3);
    arcGeometry.setAttribute('position', arcPositions);
    const arcMaterial = new LineBasicMaterial({ color: AXIS_Y });
    const arc = new Line(arcGeometry, arcMaterial);
    arc.frustumCulled = false;
    const headMaterial = new MeshBasicMaterial({ color: AXIS_Y });
    const head = new Mesh(headGeometry, headMaterial);
    root.add(ghost, arc, head);
    return { mover, ghost, arc, arcPositions, head, arcMaterial, headMaterial };
  });

  // Captions of the two halves and a divider (HTML, crisp in any theme).
  const labels = new LabelLayer(host.viewport);
  const divider = document.createElement('div');
  divider.style.cssText = 'position:absolute;background:var(--border, #d0d7de);pointer-events:none';
  divider.setAttribute('aria-hidden', 'true');
  host.viewport.append(divider);
  const captions = [labels.set('cap0', 'q_x q_y : Y 45° → X 90°', ACCENT), labels.set('cap1', 'q_y q_x : X 90° → Y 45°', PURPLE)];
  for (const c of captions) c.style.transform = 'translate(8px, 6px)';
  const axisNames = ['X', 'Y', 'Z'];
  const axisLabels = [0, 1].map((s) => axisNames.map((n, i) => labels.set(`ax${s}${n}`, n, AXIS_COLORS[i])));
  const arcLabels = [0, 1].map((s) => labels.set(`arc${s}`, ''));

  const texL = texBlock(host.readout, '왼쪽: Y축 45° 먼저, 그다음 X축 90° (고정된 월드 축)');
  const texR = texBlock(host.readout, '오른쪽: 반대 순서 (X축 90° 먼저, 그다음 Y축 45°)');
  const note = document.createElement('p');
  note.className = 'readout-caption';
  note.setAttribute('aria-live', 'polite');
  host.readout.append(note);
  const captionEls = host.readout.querySelectorAll<HTMLElement>('.readout-caption');
  captionEls[0].style.color = ACCENT;
  captionEls[1].style.color = PURPLE;

  let model: ComposeModel = composeModel(progress);
  /** Where each half's "Y축 45°" label sits (the middle of its arc), set in update(). */
  const arcAnchors = [new Vector3(), new Vector3()];
  const v0 = new Vector3();
  const v1 = new Vector3();
  const qScratch = new Quaternion();

  function setSide(view: SideView, s: ComposeSide): void {
    view.mover.setMatrix(s.matrix);
    setObjectMatrix(view.ghost, s.beforeMatrix);
    view.ghost.visible = s.active !== null;
    const a = s.active;
    view.arc.visible = view.head.visible = a !== null && a.deg > 0.01;
    if (a && a.deg > 0.01) {
      const arc = stepArc(a.axis, a.deg);
      const arr = view.arcPositions.array as Float32Array;
      arc.points.forEach((p, i) => arr.set(p, i * 3));
      view.arcPositions.needsUpdate = true;
      const color = a.axis === 'x' ? AXIS_X : AXIS_Y;
      view.arcMaterial.color.set(color);
      view.headMaterial.color.set(color);
      const end = arc.points[arc.points.length - 1];
      view.head.position.set(end[0], end[1], end[2]);
      view.head.quaternion.copy(qScratch.setFromUnitVectors(UP, v0.set(...arc.endTangent).normalize()));
    }
  }

  function update(): void {
    model = composeModel(progress);
    setSide(sides[0], model.yThenX);
    setSide(sides[1], model.xThenY);
    [model.yThenX, model.xThenY].forEach((s, i) => {
      const a = s.active;
      labels.set(`arc${i}`, a ? `${a.axis.toUpperCase()}축 ${fmtDeg(a.deg, a.deg % 1 ? 1 : 0)}` : '', a?.axis === 'x' ? AXIS_X : AXIS_Y);
      if (a) {
        const mid = stepArc(a.axis, a.deg / 2).points[ARC_POINTS - 1];
        arcAnchors[i].set(mid[0] * 1.22, mid[1] + (a.axis === 'y' ? 0.7 : 0.1), mid[2] * 1.22);
      }
    });
    renderTex(texL, `${texProduct(model.yThenX)} = ${texQuat(model.yThenX.q)}`);
    renderTex(texR, `${texProduct(model.xThenY)} = ${texQuat(model.xThenY.q)}`);
    let text: string;
    if (model.progress === 0) text = '단계 0: 두 박스 모두 항등 사원수 (1, 0, 0, 0), 아직 회전 없음.';
    else if (model.progress <= 1) text = `단계 1: 첫 번째 회전만 적용 (왼쪽 q_y, 오른쪽 q_x). 두 박스 차이 ${fmtDeg(model.differenceDeg)}.`;
    else if (model.progress < 2)
      text = `단계 2 진행 중: 두 번째 회전을 왼쪽에 곱함 (먼저 적용한 것이 오른쪽). 차이 ${fmtDeg(model.differenceDeg)}.`;
    else
      text = `q_x q_y ≠ q_y q_x: z 성분의 부호만 다르지만 다른 회전 (두 박스 사이 ${fmtDeg(model.differenceDeg)}). cyclone: q = qx; q *= qy;`;
    if (note.textContent !== text) note.textContent = text;
    host.requestRender();
  }

  let stopPlay: (() => void) | null = null;
  const stop = () => {
    stopPlay?.();
    stopPlay = null;
  };
  const save = () => host.saveState({ step: state.step });
  const gui = createGui(host);
  const stepCtl = gui
    .add(state, 'step', 0, 2, 1)
    .name('단계 step (0·1·2)')
    .onChange(() => {
      stop();
      progress = state.step;
      update();
      save();
    });
  gui
    .add(
      {
        next: () => {
          stop();
          state.step = (Math.floor(progress) + 1) % 3;
          progress = state.step;
          stepCtl.updateDisplay();
          update();
          save();
        },
      },
      'next',
    )
    .name('다음 단계 ▸');
  gui
    .add(
      {
        play: () => {
          stop();
          state.step = 2;
          stepCtl.updateDisplay();
          save();
          if (host.reducedMotion) {
            progress = 2;
            update();
            return;
          }
          // 0 → 1 (1.6 s), hold 0.5 s, 1 → 2 (1.6 s).
          let time = 0;
          progress = 0;
          update();
          stopPlay = host.animate((dt) => {
            time += dt;
            progress = time < 1.6 ? time / 1.6 : time < 2.1 ? 1 : Math.min(2, 1 + (time - 2.1) / 1.6);
            update();
            if (progress >= 2) {
              stopPlay = null;
              return false;
            }
            return true;
          });
        },
      },
      'play',
    )
    .name('▶ 재생 (0 → 1 → 2)');
  addReset(gui, () => {
    stop();
    state.step = initialStep;
    progress = initialStep;
    stepCtl.updateDisplay();
    stage.orbit.reset();
    update();
    save();
  });
  update();

  const pv = new Vector3();
  let dividerKey = NaN;
  function place(el: HTMLElement, x: number, y: number, z: number, ox: number, oy: number, w: number, h: number): void {
    pv.set(x, y, z).project(camera);
    // Only inside this half (a label must not spill into the other one).
    const visible = pv.z > -1 && pv.z < 1 && Math.abs(pv.x) < 0.96 && Math.abs(pv.y) < 0.96 && el.textContent !== '';
    el.style.display = visible ? '' : 'none';
    if (visible) el.style.transform = `translate(${ox + ((pv.x + 1) / 2) * w}px, ${oy + ((1 - pv.y) / 2) * h}px) translate(-50%, -50%)`;
  }

  return {
    render(renderer: WebGLRenderer, w: number, h: number) {
      const moving = stage.orbit.update();
      const horizontal = w >= h * 0.9;
      const hw = horizontal ? Math.floor(w / 2) : w;
      const hh = horizontal ? h : Math.floor(h / 2);
      const aspect = hw / Math.max(1, hh);
      if (camera.aspect !== aspect) {
        camera.aspect = aspect;
        camera.updateProjectionMatrix();
      }
      const key = horizontal ? hw : -hh;
      if (key !== dividerKey) {
        dividerKey = key;
        divider.style.cssText = horizontal
          ? `position:absolute;pointer-events:none;background:var(--border, #d0d7de);left:${hw}px;top:0;width:1px;height:100%`
          : `position:absolute;pointer-events:none;background:var(--border, #d0d7de);left:0;top:${hh}px;width:100%;height:1px`;
      }
      renderer.setScissorTest(true);
      for (let i = 0; i < 2; i++) {
        const ox = horizontal ? i * hw : 0;
        const oyCss = horizontal ? 0 : i * hh;
        const glY = horizontal ? 0 : h - (i + 1) * hh; // GL's y runs bottom-up
        const widthI = horizontal && i === 1 ? w - hw : hw;
        const heightI = !horizontal && i === 1 ? h - hh : hh;
        sides.forEach((s, j) => {
          const on = j === i;
          s.mover.visible = on;
          s.ghost.visible = on && (j === 0 ? model.yThenX : model.xThenY).active !== null;
          const active = (j === 0 ? model.yThenX : model.xThenY).active;
          s.arc.visible = s.head.visible = on && active !== null && active.deg > 0.01;
        });
        renderer.setViewport(ox, glY, widthI, heightI);
        renderer.setScissor(ox, glY, widthI, heightI);
        renderer.render(stage.scene, camera);
        captions[i].style.transform = `translate(${ox + 8}px, ${oyCss + 6}px)`;
        axisNames.forEach((_, k) => {
          v1.set(CENTER[0], CENTER[1], CENTER[2]);
          v1.setComponent(k, v1.getComponent(k) + AXIS_LEN + 0.35);
          place(axisLabels[i][k], v1.x, v1.y, v1.z, ox, oyCss, widthI, heightI);
        });
        if ((i === 0 ? model.yThenX : model.xThenY).active)
          place(arcLabels[i], arcAnchors[i].x, arcAnchors[i].y, arcAnchors[i].z, ox, oyCss, widthI, heightI);
        else arcLabels[i].style.display = 'none';
      }
      renderer.setScissorTest(false);
      renderer.setViewport(0, 0, w, h);
      return moving;
    },
    onThemeChange() {
      stage.applyTheme();
      ghostMaterial.color.set(host.colors().muted);
    },
    dispose() {
      stop();
      gui.destroy();
      labels.dispose();
      divider.remove();
      for (const s of sides) {
        s.mover.dispose();
        s.arc.geometry.dispose();
        s.arcMaterial.dispose();
        s.headMaterial.dispose();
      }
      ghostGeometry.dispose();
      ghostMaterial.dispose();
      headGeometry.dispose();
      axisGeometry.dispose();
      (fixedAxes.material as LineBasicMaterial).dispose();
      stage.dispose();
    },
  };
}
