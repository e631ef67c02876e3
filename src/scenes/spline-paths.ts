// Scene `spline-paths`: "위치 lerp 이 best 일까?". Five draggable keyframe positions joined by a
// polyline (linear), a Hermite spline (its tangents are draggable too), one Bézier curve over all
// points, a uniform cubic B-spline or a Catmull-Rom spline; a box moves along at t, oriented by
// piecewise slerp or by squad of the keyframe orientations (small axis triads at the keys). The
// plot under the scene shows |dp/dt| and |ω| over t: the polyline's speed jumps at every key, and
// piecewise slerp's angular speed jumps too; the splines and squad are continuous.
import {
  BufferAttribute,
  BufferGeometry,
  Line,
  LineBasicMaterial,
  LineDashedMaterial,
  Mesh,
  MeshLambertMaterial,
  SphereGeometry,
  Vector3,
  type WebGLRenderer,
} from 'three';
import type { SceneParams } from './catalog';
import type { SceneHost } from './types';
import {
  BOUNDS,
  CURVES,
  CURVE_SAMPLES,
  DEFAULT_POINTS,
  DEFAULT_TANGENTS,
  KEY_QUATS,
  PLOT_SAMPLES,
  angularSpeedJumps,
  clampPoint,
  interpolates,
  joints,
  kinks,
  pose,
  sampleCurve,
  speedProfile,
  type CurveKind,
  type OrientKind,
  type Pose,
  type SpeedProfile,
} from './logic/spline-paths';
import { createStage3D } from './kit/3d/stage';
import { Mover } from './kit/3d/mover';
import { Arrow } from './kit/arrow';
import { ACCENT, AXIS_COLORS, PURPLE } from './kit/constants';
import { addReset, createGui, refreshGui } from './kit/gui';
import { playFor } from './kit/play';
import { LabelLayer } from './kit/labels';
import { createDrag } from './kit/3d/drag';
import { renderTex, texBlock } from './kit/tex';
import { fmt } from './kit/format';
import { quat, type Vec3 } from '../math';

const CURVE_NAMES: Record<string, CurveKind> = {
  'linear (lerp)': 'linear',
  Hermite: 'hermite',
  'Bézier (4차)': 'bezier',
  '균일 3차 B-spline': 'bspline',
  'Catmull-Rom': 'catmull-rom',
};
const ORIENT_NAMES: Record<string, OrientKind> = { '구간별 slerp': 'slerp', squad: 'squad' };
const CAPTIONS: Record<CurveKind, string> = {
  linear: 'linear: 키프레임을 직선으로 잇기 (B = C·t + A(1 − t) 를 구간마다)',
  hermite: 'Hermite: 위치와 접선 m_i 로 (보라색 화살표 끝을 드래그)',
  bezier: 'Bézier (de Casteljau): 양 끝만 지나고 안쪽 제어점은 끌어당기기만',
  bspline: '균일 3차 B-spline: 제어점을 지나지 않지만 C² 로 매끄러움',
  'catmull-rom': 'Catmull-Rom: 이웃 점으로 접선을 자동으로 정한 Hermite (키프레임을 지남)',
};
const FORMULAS: Record<CurveKind, string> = {
  linear: 'p(t) = (1-u)\\,p_i + u\\,p_{i+1}',
  hermite: 'p = h_{00}\\,p_i + h_{10}\\,m_i + h_{01}\\,p_{i+1} + h_{11}\\,m_{i+1}',
  bezier: 'p(t) = \\textstyle\\sum_{k=0}^{4} \\binom{4}{k}(1-t)^{4-k}t^k\\,p_k',
  bspline: 'p(u) = \\tfrac16\\big[(1-u)^3p_i + \\dots + u^3p_{i+3}\\big]',
  'catmull-rom': 'm_i = \\tfrac12(p_{i+1} - p_{i-1})',
};
const SVG_NS = 'http://www.w3.org/2000/svg';
const PLOT_W = 320;
const PLOT_H = 74;
const TRIAD = 0.9;
const POINT_COLOR = '#57606a';

type V3 = [number, number, number];
const HORIZONTAL = { kind: 'plane', normal: new Vector3(0, 1, 0) } as const;

/** A line strip with a fixed number of points, updated in place. */
function strip(count: number, material: LineBasicMaterial | LineDashedMaterial): { line: Line; set(points: readonly Vec3[]): void } {
  const geometry = new BufferGeometry();
  const attr = new BufferAttribute(new Float32Array(count * 3), 3);
  geometry.setAttribute('position', attr);
  const line = new Line(geometry, material);
  line.frustumCulled = false;
  return {
    line,
    set(points) {
      const a = attr.array as Float32Array;
      for (let i = 0; i < count; i++) a.set(points[Math.min(i, points.length - 1)], i * 3);
      attr.needsUpdate = true;
      if (material instanceof LineDashedMaterial) line.computeLineDistances();
    },
  };
}

function svg<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Record<string, string | number>): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  return el;
}

const PLAY_SECONDS = 5;

export function mount(host: SceneHost, params: SceneParams) {
  const initial = { curve: params.curve as CurveKind, orient: params.orient as OrientKind, t: params.t as number };
  const state = { ...initial, others: false };
  let points: V3[] = DEFAULT_POINTS.map((p) => [p[0], p[1], p[2]]);
  let tangents: V3[] = DEFAULT_TANGENTS.map((m) => [m[0], m[1], m[2]]);
  const n = points.length;

  const stage = createStage3D(host, {
    eye: [0.6, 9.2, 9.6],
    target: [0, 0.4, 0.4],
    axes: 1.2,
    grid: 16,
    minDistance: 5,
    maxDistance: 50,
    minHorizontalFov: 72,
  });
  const { root, camera } = stage;

  // Curves: the chosen one in accent, the others (optional) faint.
  const curveMaterial = new LineBasicMaterial({ color: ACCENT });
  const otherMaterial = new LineBasicMaterial({ color: host.colors().muted, transparent: true, opacity: 0.55 });
  const curves = new Map<CurveKind, ReturnType<typeof strip>>();
  for (const k of CURVES) {
    const s = strip(CURVE_SAMPLES + 1, otherMaterial);
    curves.set(k, s);
    root.add(s.line);
  }
  const polygonMaterial = new LineDashedMaterial({ color: host.colors().muted, dashSize: 0.25, gapSize: 0.18 });
  const polygon = strip(n, polygonMaterial);
  root.add(polygon.line);

  // Keyframe handles, their orientation triads, Hermite tangent handles.
  const handleGeometry = new SphereGeometry(0.26, 18, 12);
  const tipGeometry = new SphereGeometry(0.18, 14, 10);
  const handleMaterial = new MeshLambertMaterial({ color: POINT_COLOR });
  const activeMaterial = new MeshLambertMaterial({ color: ACCENT });
  const tipMaterial = new MeshLambertMaterial({ color: PURPLE });
  const handles = points.map(() => new Mesh(handleGeometry, handleMaterial));
  const tips = points.map(() => new Mesh(tipGeometry, tipMaterial));
  const tangentArrows = points.map(() => new Arrow(PURPLE, 0.03, 0.2));
  const triads = points.map(() => AXIS_COLORS.map((c) => new Arrow(c, 0.025, 0.14)));
  root.add(...handles, ...tips, ...tangentArrows, ...triads.flat());

  // The moving box and its velocity.
  const mover = new Mover('#f3b27a', 1.2, 1.5).addTo(root);
  const velocityArrow = new Arrow(host.colors().foreground, 0.035, 0.22);
  root.add(velocityArrow);

  const labels = new LabelLayer(host.viewport);
  points.forEach((_, i) => labels.set(`p${i}`, `p${i}`, host.colors().foreground));

  // Readout: caption, formula, live numbers, a note, the speed plot.
  const texFormula = texBlock(host.readout, CAPTIONS[state.curve]);
  const caption = texFormula.parentElement!.querySelector('.readout-caption') as HTMLElement;
  const texValues = texBlock(host.readout);
  const note = document.createElement('p');
  note.className = 'readout-caption';
  note.setAttribute('aria-live', 'polite');
  const plot = svg('svg', { width: PLOT_W, height: PLOT_H + 14, viewBox: `0 0 ${PLOT_W} ${PLOT_H + 14}`, role: 'img' });
  plot.style.display = 'block';
  plot.style.maxWidth = '100%';
  plot.style.overflow = 'visible';
  const plotTitle = svg('title', {});
  const frame = svg('path', { d: `M0 0V${PLOT_H}H${PLOT_W}`, fill: 'none', stroke: 'currentColor', 'stroke-opacity': 0.5 });
  const ticks = svg('path', { d: '', stroke: 'currentColor', 'stroke-opacity': 0.25, 'stroke-dasharray': '2 3' });
  const speedLine = svg('polyline', { fill: 'none', stroke: ACCENT, 'stroke-width': 2, points: '' });
  const angularLine = svg('polyline', { fill: 'none', stroke: PURPLE, 'stroke-width': 1.5, 'stroke-dasharray': '4 2', points: '' });
  const cursor = svg('line', { x1: 0, x2: 0, y1: 0, y2: PLOT_H, stroke: 'currentColor', 'stroke-width': 1 });
  const legend = svg('text', { x: 4, y: PLOT_H + 12, 'font-size': 11, fill: 'currentColor' });
  const legendSpeed = svg('tspan', { fill: ACCENT });
  const legendAngular = svg('tspan', { fill: PURPLE, dx: 10 });
  legend.append(legendSpeed, legendAngular);
  plot.append(plotTitle, frame, ticks, speedLine, angularLine, cursor, legend);
  plot.style.color = 'var(--muted, #6e7781)';
  host.readout.append(note, plot);

  let profile: SpeedProfile = speedProfile(state.curve, points, tangents, state.orient);
  let current: Pose = pose(state.curve, state.orient, points, tangents, state.t);
  let selected = 0;
  const v0 = new Vector3();
  const v1 = new Vector3();

  /** Geometry that depends on the points, the tangents or the curve choice. */
  function rebuild(): void {
    for (const k of CURVES) {
      const s = curves.get(k)!;
      const on = k === state.curve || state.others;
      s.line.visible = on;
      if (!on) continue;
      s.set(sampleCurve(k, points, tangents));
      s.line.material = k === state.curve ? curveMaterial : otherMaterial;
      s.line.renderOrder = k === state.curve ? 1 : 0;
    }
    polygon.set(points);
    polygon.line.visible = state.curve === 'bezier' || state.curve === 'bspline';
    const hermite = state.curve === 'hermite';
    points.forEach((p, i) => {
      handles[i].position.set(p[0], p[1], p[2]);
      handles[i].material = i === selected ? activeMaterial : handleMaterial;
      const m = tangents[i];
      tips[i].position.set(p[0] + m[0] / 3, p[1] + m[1] / 3, p[2] + m[2] / 3);
      tips[i].visible = hermite;
      tangentArrows[i].visible = hermite;
      if (hermite) tangentArrows[i].set(v0.set(p[0], p[1], p[2]), tips[i].position);
      // The keyframe orientation's axes at the point.
      const r = quat.toMat3(KEY_QUATS[i]);
      triads[i].forEach((arrow, k) => {
        arrow.set(v0.set(p[0], p[1], p[2]), v1.set(p[0] + r[k] * TRIAD, p[1] + r[3 + k] * TRIAD, p[2] + r[6 + k] * TRIAD));
      });
    });
    profile = speedProfile(state.curve, points, tangents, state.orient);
    const y = (v: number, max: number) => fmt(PLOT_H - 4 - (max > 0 ? v / max : 0) * (PLOT_H - 10), 1);
    const x = (i: number) => fmt((i / PLOT_SAMPLES) * PLOT_W, 1);
    speedLine.setAttribute('points', profile.speed.map((v, i) => `${x(i)},${y(v, profile.maxSpeed)}`).join(' '));
    angularLine.setAttribute('points', profile.angular.map((v, i) => `${x(i)},${y(v, profile.maxAngular)}`).join(' '));
    const keyTicks = new Set<number>([...joints(state.curve, n), ...Array.from({ length: n - 2 }, (_, i) => (i + 1) / (n - 1))]);
    ticks.setAttribute('d', [...keyTicks].map((t) => `M${fmt(t * PLOT_W, 1)} 0V${PLOT_H}`).join(''));
    legendSpeed.textContent = `— |dp/dt| (최대 ${fmt(profile.maxSpeed, 1)})`;
    legendAngular.textContent = `- - |ω| (최대 ${fmt(profile.maxAngular, 0)}°/t)`;
    plotTitle.textContent = `속도 그래프: ${state.curve}, ${state.orient}`;
    if (caption.textContent !== CAPTIONS[state.curve]) caption.textContent = CAPTIONS[state.curve];
    renderTex(texFormula, FORMULAS[state.curve]);

    const ks = kinks(state.curve, points, tangents);
    const maxTurn = Math.max(0, ...ks.map((k) => k.turnDeg));
    const maxJump = Math.max(0, ...ks.map((k) => Math.abs(k.speedJump)));
    const aj = Math.max(0, ...angularSpeedJumps(state.orient, KEY_QUATS).map(Math.abs));
    const posText =
      state.curve === 'bezier'
        ? 'Bézier 는 한 조각이라 이음매가 없음.'
        : maxTurn > 0.5 || maxJump > 0.01
          ? `키프레임에서 진행 방향이 최대 ${fmt(maxTurn, 1)}° 꺾이고 속도가 ${fmt(maxJump, 2)} 만큼 튐.`
          : `이음매에서 방향·속도 연속${interpolates(state.curve) ? ' (키프레임을 지남)' : ' (키프레임을 지나지 않음)'}.`;
    const oriText =
      state.orient === 'slerp'
        ? ` 구간별 slerp: 키에서 각속도가 최대 ${fmt(aj, 0)}°/t 튐 → squad 로 바꿔 보세요.`
        : ' squad: 각속도도 연속.';
    const text = posText + oriText;
    if (note.textContent !== text) note.textContent = text;
  }

  /** What depends on t only. While playing, the KaTeX readout is refreshed ~10 times a second (it is the costly part). */
  let texAge = Infinity;
  function place(dt = Infinity): void {
    current = pose(state.curve, state.orient, points, tangents, state.t);
    mover.setMatrix(current.matrix);
    const p = current.position;
    const v = current.velocity;
    velocityArrow.set(v0.set(p[0], p[1], p[2]), v1.set(p[0] + v[0] * 0.12, p[1] + v[1] * 0.12, p[2] + v[2] * 0.12));
    const cx = fmt(current.t * PLOT_W, 1);
    cursor.setAttribute('x1', cx);
    cursor.setAttribute('x2', cx);
    texAge += dt;
    if (texAge >= 0.1 || current.t >= 1) {
      texAge = 0;
      renderTex(
        texValues,
        `t = ${fmt(current.t, 2)}:\\ p = (${p.map((c) => fmt(c, 2)).join(',\\ ')}) \\\\ |\\tfrac{dp}{dt}| = ${fmt(current.speed, 2)},\\ \\ |\\omega| = ${fmt(current.angularSpeed, 0)}^\\circ/t`,
      );
    }
    host.requestRender();
  }

  const save = () => host.saveState({ curve: state.curve, orient: state.orient, t: state.t });
  let stopPlay: (() => void) | null = null;
  const stop = () => {
    stopPlay?.();
    stopPlay = null;
  };

  const gui = createGui(host);
  gui
    .add(state, 'curve', CURVE_NAMES)
    .name('위치 곡선')
    .onChange(() => {
      rebuild();
      place();
      save();
    });
  gui
    .add(state, 'orient', ORIENT_NAMES)
    .name('오리엔테이션')
    .onChange(() => {
      rebuild();
      place();
      save();
    });
  const tCtl = gui
    .add(state, 't', 0, 1, 0.005)
    .name('t')
    .onChange(() => {
      stop();
      place();
      save();
    });
  gui
    .add(
      {
        play: () => {
          stop();
          const step = (p: number) => {
            const dt = (p - state.t) * PLAY_SECONDS;
            state.t = p;
            tCtl.updateDisplay();
            place(dt > 0 ? dt : Infinity);
          };
          stopPlay = playFor(host, PLAY_SECONDS, step, () => {
            stopPlay = null;
            save();
          });
        },
      },
      'play',
    )
    .name('▶ 재생 (t: 0 → 1)');
  gui
    .add(state, 'others')
    .name('다른 곡선도 흐리게')
    .onChange(() => {
      rebuild();
      host.requestRender();
    });

  // Keyboard equivalents of dragging: pick a point, move it with sliders.
  const edit = { index: 0, x: points[0][0], y: points[0][1], z: points[0][2], mx: tangents[0][0], mz: tangents[0][2] };
  const folder = gui.addFolder('제어점 (키보드로 이동)');
  folder.close();
  const syncEdit = () => {
    const i = edit.index;
    edit.x = points[i][0];
    edit.y = points[i][1];
    edit.z = points[i][2];
    edit.mx = tangents[i][0];
    edit.mz = tangents[i][2];
    refreshGui(folder);
  };
  const fromEdit = () => {
    const i = edit.index;
    points[i] = clampPoint([edit.x, edit.y, edit.z]) as V3;
    tangents[i] = [edit.mx, tangents[i][1], edit.mz];
    selected = i;
    rebuild();
    place();
  };
  folder
    .add(edit, 'index', 0, n - 1, 1)
    .name('점 p_i 의 i')
    .onChange(() => {
      selected = edit.index;
      syncEdit();
      rebuild();
      host.requestRender();
    });
  folder.add(edit, 'x', BOUNDS.x[0], BOUNDS.x[1], 0.1).name('x').onChange(fromEdit);
  folder.add(edit, 'y', BOUNDS.y[0], BOUNDS.y[1], 0.1).name('y (높이)').onChange(fromEdit);
  folder.add(edit, 'z', BOUNDS.z[0], BOUNDS.z[1], 0.1).name('z').onChange(fromEdit);
  folder.add(edit, 'mx', -12, 12, 0.1).name('Hermite 접선 m_x').onChange(fromEdit);
  folder.add(edit, 'mz', -12, 12, 0.1).name('Hermite 접선 m_z').onChange(fromEdit);

  addReset(gui, () => {
    stop();
    Object.assign(state, initial, { others: false });
    points = DEFAULT_POINTS.map((p) => [p[0], p[1], p[2]]);
    tangents = DEFAULT_TANGENTS.map((m) => [m[0], m[1], m[2]]);
    selected = 0;
    edit.index = 0;
    syncEdit();
    stage.orbit.reset();
    rebuild();
    place();
    save();
  });

  // Direct manipulation: drag a keyframe (or a Hermite tangent tip) on its horizontal plane.
  const drag = createDrag(host, {
    camera,
    orbit: stage.orbit,
    handles: () => [...handles, ...tips],
    surface: () => HORIZONTAL,
    onStart: (i) => {
      selected = i % n;
      edit.index = selected;
    },
    onDrag: (i, p) => {
      if (i < n) {
        points[i] = clampPoint([p.x, points[i][1], p.z]) as V3;
      } else {
        const k = i - n;
        const q = points[k];
        tangents[k] = [Math.max(-12, Math.min(12, 3 * (p.x - q[0]))), tangents[k][1], Math.max(-12, Math.min(12, 3 * (p.z - q[2])))];
      }
      syncEdit();
      rebuild();
      place();
    },
  });

  rebuild();
  place();

  return {
    render(renderer: WebGLRenderer, w: number, h: number) {
      const more = stage.render(renderer, w, h);
      points.forEach((p, i) => labels.place(`p${i}`, p[0], p[1] + 0.6, p[2], camera, w, h));
      return more;
    },
    onThemeChange() {
      stage.applyTheme();
      const c = host.colors();
      otherMaterial.color.set(c.muted);
      velocityArrow.material.color.set(c.foreground);
      polygonMaterial.color.set(c.muted);
      points.forEach((_, i) => labels.set(`p${i}`, `p${i}`, c.foreground));
    },
    dispose() {
      stop();
      drag.dispose();
      gui.destroy();
      labels.dispose();
      plot.remove();
      mover.dispose();
      velocityArrow.dispose();
      tangentArrows.forEach((a) => a.dispose());
      triads.flat().forEach((a) => a.dispose());
      for (const s of curves.values()) s.line.geometry.dispose();
      polygon.line.geometry.dispose();
      curveMaterial.dispose();
      otherMaterial.dispose();
      polygonMaterial.dispose();
      handleGeometry.dispose();
      tipGeometry.dispose();
      handleMaterial.dispose();
      activeMaterial.dispose();
      tipMaterial.dispose();
      stage.dispose();
    },
  };
}
