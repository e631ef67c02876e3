// The two halves of the `quaternion-compose` scene in one canvas: two sub-viewports (side by side,
// or stacked on a tall panel) drawn with one shared camera, each with its own box, its caption, the
// fixed world axes' names and the label of the step being turned; a divider between them.
import {
  BoxGeometry,
  Color,
  ConeGeometry,
  EdgesGeometry,
  Float32BufferAttribute,
  BufferGeometry,
  LineBasicMaterial,
  LineSegments,
  Vector3,
  type WebGLRenderer,
} from 'three';
import type { Stage3D } from '../kit/3d/stage';
import { ACCENT, AXIS_COLORS, PURPLE } from '../kit/constants';
import type { LabelLayer } from '../kit/labels';
import type { SceneHost } from '../types';
import { CENTER, type ComposeModel } from './logic';
import { BoxSide } from './side';

const AXIS_LEN = 4.2;
const AXIS_NAMES = ['X', 'Y', 'Z'] as const;

/** The fixed world axes through the box centre (thin lines, x red / y green / z blue). */
function fixedAxes(): LineSegments {
  const geometry = new BufferGeometry();
  const pos: number[] = [];
  const col: number[] = [];
  AXIS_COLORS.forEach((hex, i) => {
    const c = new Color(hex);
    const d = [0, 0, 0];
    d[i] = AXIS_LEN;
    pos.push(CENTER[0] - d[0], CENTER[1] - d[1], CENTER[2] - d[2], CENTER[0] + d[0], CENTER[1] + d[1], CENTER[2] + d[2]);
    col.push(c.r, c.g, c.b, c.r, c.g, c.b);
  });
  geometry.setAttribute('position', new Float32BufferAttribute(pos, 3));
  geometry.setAttribute('color', new Float32BufferAttribute(col, 3));
  return new LineSegments(geometry, new LineBasicMaterial({ vertexColors: true }));
}

/** One half's rectangle: CSS px from the top left (left, top) and GL's bottom-up y. */
interface Half {
  left: number;
  top: number;
  glY: number;
  w: number;
  h: number;
}

export class ComposeFigure {
  readonly sides: readonly [BoxSide, BoxSide];
  private readonly ghostMaterial: LineBasicMaterial;
  private readonly captions: readonly HTMLElement[];
  private readonly divider: HTMLElement;
  private dividerKey = NaN;
  private readonly half: Half = { left: 0, top: 0, glY: 0, w: 0, h: 0 };
  private readonly pv = new Vector3();

  constructor(
    private readonly host: SceneHost,
    private readonly stage: Stage3D,
    private readonly labels: LabelLayer,
  ) {
    const { root } = stage;
    root.add(fixedAxes());
    const boxForEdges = new BoxGeometry(3, 3, 3);
    const ghostGeometry = new EdgesGeometry(boxForEdges);
    boxForEdges.dispose();
    this.ghostMaterial = new LineBasicMaterial({ color: host.colors().muted, transparent: true, opacity: 0.8 });
    const parts = { ghostGeometry, ghostMaterial: this.ghostMaterial, headGeometry: new ConeGeometry(0.16, 0.45, 12) };
    this.sides = [new BoxSide(0, root, parts), new BoxSide(1, root, parts)];
    this.divider = host.viewport.appendChild(document.createElement('div'));
    this.divider.style.cssText = 'position:absolute;background:var(--border, #d0d7de);pointer-events:none';
    this.divider.setAttribute('aria-hidden', 'true');
    this.captions = [labels.set('cap0', 'q_x q_y : Y 45° → X 90°', ACCENT), labels.set('cap1', 'q_y q_x : X 90° → Y 45°', PURPLE)];
    for (const c of this.captions) c.style.transform = 'translate(8px, 6px)';
    for (const s of [0, 1]) AXIS_NAMES.forEach((n, i) => labels.set(`ax${s}${n}`, n, AXIS_COLORS[i]));
    for (const s of [0, 1]) labels.set(`arc${s}`, '');
  }

  /** The boxes and arcs for model `m`. */
  update(m: ComposeModel): void {
    this.sides[0].update(m.yThenX);
    this.sides[1].update(m.xThenY);
    this.sides.forEach((s, i) => this.labels.set(`arc${i}`, s.label, s.labelColor));
  }

  /** The ghost's ink follows the theme. */
  theme(): void {
    this.ghostMaterial.color.set(this.host.colors().muted);
  }

  /** Draws both halves (side by side when the panel is wide, stacked when it is tall). */
  render(renderer: WebGLRenderer, w: number, h: number): boolean {
    const { camera } = this.stage;
    const moving = this.stage.orbit.update();
    const horizontal = w >= h * 0.9;
    const hw = horizontal ? Math.floor(w / 2) : w;
    const hh = horizontal ? h : Math.floor(h / 2);
    const aspect = hw / Math.max(1, hh);
    if (camera.aspect !== aspect) {
      camera.aspect = aspect;
      camera.updateProjectionMatrix();
    }
    this.placeDivider(horizontal, hw, hh);
    renderer.setScissorTest(true);
    for (let i = 0; i < 2; i++) {
      const half = this.layout(i, horizontal, w, h, hw, hh);
      this.sides.forEach((s, j) => s.show(j === i));
      renderer.setViewport(half.left, half.glY, half.w, half.h);
      renderer.setScissor(half.left, half.glY, half.w, half.h);
      renderer.render(this.stage.scene, camera);
      this.placeLabels(i, half);
    }
    renderer.setScissorTest(false);
    renderer.setViewport(0, 0, w, h);
    return moving;
  }

  /** Half `i`'s rectangle. */
  private layout(i: number, horizontal: boolean, w: number, h: number, hw: number, hh: number): Half {
    const half = this.half;
    half.left = horizontal ? i * hw : 0;
    half.top = horizontal ? 0 : i * hh;
    half.glY = horizontal ? 0 : h - (i + 1) * hh; // GL's y runs bottom-up
    half.w = horizontal && i === 1 ? w - hw : hw;
    half.h = !horizontal && i === 1 ? h - hh : hh;
    return half;
  }

  private placeDivider(horizontal: boolean, hw: number, hh: number): void {
    const key = horizontal ? hw : -hh;
    if (key === this.dividerKey) return;
    this.dividerKey = key;
    this.divider.style.cssText = horizontal
      ? `position:absolute;pointer-events:none;background:var(--border, #d0d7de);left:${hw}px;top:0;width:1px;height:100%`
      : `position:absolute;pointer-events:none;background:var(--border, #d0d7de);left:0;top:${hh}px;width:100%;height:1px`;
  }

  /** Half `i`'s caption, axis names and step label, only inside that half (a label must not spill into the other one). */
  private placeLabels(i: number, half: Half): void {
    const { labels, pv } = this;
    // At the half's bottom left: the top left corner of the scene is the focus button's.
    const caption = this.captions[i];
    caption.style.transform = `translate(${half.left + 8}px, ${half.top + half.h - caption.offsetHeight - 6}px)`;
    labels.frame(this.stage.camera, half.w, half.h, { left: half.left, top: half.top, edge: 0.96 });
    AXIS_NAMES.forEach((n, k) => {
      pv.set(CENTER[0], CENTER[1], CENTER[2]);
      pv.setComponent(k, pv.getComponent(k) + AXIS_LEN + 0.35);
      labels.at(`ax${i}${n}`, pv.x, pv.y, pv.z);
    });
    const side = this.sides[i];
    labels.show(`arc${i}`, side.active);
    if (side.active) labels.at(`arc${i}`, side.anchor.x, side.anchor.y, side.anchor.z);
  }

  dispose(): void {
    this.divider.remove();
  }
}
