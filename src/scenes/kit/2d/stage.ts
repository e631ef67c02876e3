// A 2D stage for the planar scenes (angles, 2×2 matrices, the complex plane): an orthographic
// camera looking down −z at the z = 0 plane, fitted to a world extent inside a region of the
// viewport (the rest can hold a plot, kit/plot.ts), with the decor (kit/2d/decor.ts) under the
// figure and HTML labels over it (kit/2d/label-layout.ts). The pieces drawn on it are in
// kit/2d/shapes.ts, dragging in kit/2d/drag.ts.
import { Color, Group, OrthographicCamera, Scene, type ColorRepresentation, type Object3D, type WebGLRenderer } from 'three';
import { ContrastInks } from '../contrast';
import { disposeObject } from '../dispose';
import { LabelLayer, addLabelObstacles, arrowLines, type ObstacleSink } from '../labels';
import type { Rect } from '../plot';
import type { SceneHost } from '../../types';
import { Decor, type DecorOptions } from './decor';
import type { LabelSpot } from './label-layout';
import { Knob, type Zoom } from './shapes';

/** The world rectangle that must be visible: centre and half sizes. */
export interface Extent {
  readonly cx: number;
  readonly cy: number;
  readonly hw: number;
  readonly hh: number;
}

export interface Stage2DOptions extends DecorOptions {
  readonly extent: Extent;
  /** Padding around the extent, CSS px. */
  readonly margin?: number;
}

/** The theme's colours as three.js colours (updated in place by applyTheme). */
export interface StageColors {
  readonly background: Color;
  readonly foreground: Color;
  readonly grid: Color;
  readonly muted: Color;
}

const scratch = [0, 0];

/** Whether `o` is drawn: it and all its parents visible, up to `scene`. */
function shownIn(o: Object3D, scene: Scene): boolean {
  for (let x: Object3D | null = o; x; x = x.parent) {
    if (!x.visible) return false;
    if (x === scene) return true;
  }
  return false;
}

/** The whole w × h viewport as the figure's region (Stage2D.region's default). */
export function wholeViewport(w: number, h: number, out: Rect): void {
  out.x = 0;
  out.y = 0;
  out.w = w;
  out.h = h;
}

export class Stage2D {
  readonly scene = new Scene();
  readonly camera = new OrthographicCamera(-1, 1, 1, -1, -50, 50);
  /** Objects added here are disposed with the stage. */
  readonly root = new Group();
  readonly labels: LabelLayer;
  /** World units per nominal pixel at the design size (a 300 px tall figure): for line widths. */
  readonly u: number;
  /** Zoom against the initial extent; strokes, knobs and aim() keep their pixel size. */
  readonly zoom: Zoom = { k: 1 };
  readonly colors: StageColors = { background: new Color(), foreground: new Color(), grid: new Color(), muted: new Color() };
  /** The figure's region in the viewport for a w × h viewport (default: all of it); a plot beside it is placed here too. */
  region: (w: number, h: number, out: Rect) => void = wholeViewport;
  /** The region of the last frame, and the viewport size then. */
  readonly figure: Rect = { x: 0, y: 0, w: 1, h: 1 };
  readonly size = { w: 1, h: 1 };
  /** Pixels per world unit in the last frame. */
  scale = 1;
  private extent: Extent;
  private left = -1;
  private top = 1;
  private readonly margin: number;
  private readonly decor: Decor;
  private readonly knobs: Knob[] = [];
  /** Drawn since the last label layout (its arrows and knobs are where labels must not go). */
  private drawn = false;
  private readonly unobstacles: () => void;
  private readonly inks: ContrastInks;

  constructor(
    private readonly host: SceneHost,
    private readonly opts: Stage2DOptions,
  ) {
    this.camera.position.set(0, 0, 10);
    this.camera.lookAt(0, 0, 0);
    this.labels = new LabelLayer(host.viewport);
    this.unobstacles = addLabelObstacles(host.viewport, (sink) => this.obstacles(sink));
    this.extent = opts.extent;
    this.u = (2 * opts.extent.hh) / 300;
    this.margin = opts.margin ?? 14;
    this.decor = new Decor(opts, Math.max(opts.extent.hw, opts.extent.hh), this.u, this.zoom, this.labels);
    this.scene.add(this.decor.group, this.root);
    this.decor.draw();
    this.inks = new ContrastInks(host.viewport);
    if (this.inks.on) this.scene.onBeforeRender = () => this.inks.apply(this.scene);
    this.applyTheme();
  }

  /** Shows another world extent (redraw strokes afterwards: their widths follow the zoom). */
  setExtent(e: Extent): void {
    this.extent = e;
    this.zoom.k = e.hh / this.opts.extent.hh;
    this.decor.draw();
  }

  /** A drag knob of radius r whose hole follows the theme's background (add it under the root yourself). */
  knob(r: number, color: ColorRepresentation, z = 0.8, zoom: Zoom | null = null): Knob {
    const k = new Knob(r, color, this.colors.background, z, zoom);
    this.knobs.push(k);
    return k;
  }

  /** Sets label `key` (kit/labels.ts). */
  label(key: string, text: string, color?: string): void {
    this.labels.set(key, text, color);
  }

  /** Shows or hides a label. */
  showLabel(key: string, on: boolean): void {
    this.labels.show(key, on);
  }

  /** Gives the labels their anchors in priority order (the label layer then moves any that would overlap). */
  placeLabels(entries: readonly LabelSpot[]): void {
    this.labelFrame();
    for (const e of entries) {
      this.toPixels(e.x, e.y, scratch);
      const pushed = e.push !== undefined;
      // World y up, pixels y down: the push direction flips its y.
      this.labels.atPixel(e.key, scratch[0], scratch[1], e.dx, e.dy, pushed ? e.ux : 0, pushed ? -(e.uy ?? 0) : 0, e.push);
    }
  }

  /** The label layer's frame: this stage's camera over the viewport, labels kept inside the figure's region. */
  private labelFrame(): void {
    const f = this.figure;
    this.labels.frame(this.camera, this.size.w, this.size.h).clip(f.x, f.y, f.w, f.h);
  }

  /** The drawn arrows and knobs, where labels must not go. */
  private obstacles(sink: ObstacleSink): void {
    if (!this.drawn) return;
    this.drawn = false;
    arrowLines(sink, this.root, this.camera);
    for (const k of this.knobs) {
      if (!shownIn(k, this.scene)) continue;
      k.pos(scratch);
      this.toPixels(scratch[0], scratch[1], scratch);
      const r = k.radius * (k.zoom?.k ?? 1) * this.scale;
      sink.box(scratch[0] - r, scratch[1] - r, scratch[0] + r, scratch[1] + r);
    }
  }

  /** Fits the camera for a w × h viewport (render does this; call it to convert before the first frame). */
  fit(w: number, h: number): void {
    const { figure, extent, margin } = this;
    this.size.w = w;
    this.size.h = h;
    this.region(w, h, figure);
    const fw = Math.max(1, figure.w - 2 * margin);
    const fh = Math.max(1, figure.h - 2 * margin);
    this.scale = Math.min(fw / (2 * extent.hw), fh / (2 * extent.hh));
    this.left = extent.cx - (figure.x + figure.w / 2) / this.scale;
    this.top = extent.cy + (figure.y + figure.h / 2) / this.scale;
    this.setCamera(this.left, this.left + w / this.scale, this.top, this.top - h / this.scale);
    const s = this.scale;
    this.decor.clip(
      this.left + (figure.x + 4) / s,
      this.left + (figure.x + figure.w - 4) / s,
      this.top - (figure.y + figure.h - 4) / s,
      this.top - (figure.y + 4) / s,
      this.zoom.k,
    );
  }

  private setCamera(left: number, right: number, top: number, bottom: number): void {
    const c = this.camera;
    if (c.left === left && c.right === right && c.top === top && c.bottom === bottom) return;
    c.left = left;
    c.right = right;
    c.top = top;
    c.bottom = bottom;
    c.updateProjectionMatrix();
  }

  /** Draws a frame: fits the camera, places `labels` (in priority order), then renders. */
  render(renderer: WebGLRenderer, width: number, height: number, labels?: readonly LabelSpot[]): void {
    this.fit(width, height);
    if (labels) this.placeLabels(labels);
    if (this.decor.hasAxes) {
      this.place('__ax', this.decor.ends.x1, 0, -12, -12);
      this.place('__ay', 0, this.decor.ends.y1, 14, 8);
    }
    renderer.render(this.scene, this.camera);
    this.drawn = true;
  }

  /** Client coordinates → viewport CSS pixels into `out`. */
  toViewport(clientX: number, clientY: number, out: number[]): void {
    const rect = this.host.viewport.getBoundingClientRect();
    const k = rect.width > 0 ? this.host.viewport.clientWidth / rect.width : 1;
    out[0] = (clientX - rect.left) * k;
    out[1] = (clientY - rect.top) * k;
  }

  /** Client (pointer) coordinates → world (x, y) into `out`. */
  toWorld(clientX: number, clientY: number, out: number[]): void {
    this.toViewport(clientX, clientY, out);
    out[0] = this.left + out[0] / this.scale;
    out[1] = this.top - out[1] / this.scale;
  }

  /** World → viewport CSS pixels into `out`. */
  toPixels(x: number, y: number, out: number[]): void {
    out[0] = (x - this.left) * this.scale;
    out[1] = (this.top - y) * this.scale;
  }

  /** Places label `key` at world (x, y), nudged by (dx, dy) CSS px. */
  place(key: string, x: number, y: number, dx = 0, dy = 0): void {
    this.labelFrame();
    this.toPixels(x, y, scratch);
    this.labels.atPixel(key, scratch[0], scratch[1], dx, dy);
  }

  /** Re-reads the theme's colours (grid, circle, background). */
  applyTheme(): void {
    const c = this.host.colors();
    this.colors.background.set(c.background);
    this.colors.foreground.set(c.foreground);
    this.colors.grid.set(c.grid);
    this.colors.muted.set(c.muted);
    this.scene.background = this.colors.background;
    this.decor.applyTheme(this.colors.grid, this.colors.muted);
    for (const k of this.knobs) k.setBackground(this.colors.background);
    this.inks.refresh();
  }

  dispose(): void {
    this.unobstacles();
    this.labels.dispose();
    disposeObject(this.decor.group);
    disposeObject(this.root);
    this.knobs.length = 0;
    this.scene.clear();
  }
}

/** A stage in `host` showing `opts.extent` (the class's constructor, for symmetry with createStage3D). */
export const createStage2D = (host: SceneHost, opts: Stage2DOptions): Stage2D => new Stage2D(host, opts);
