// A 2D stage for the planar scenes (angles, 2×2 matrices, the complex plane): an orthographic
// camera looking down −z at the z = 0 plane, fitted to a world extent inside a region of the
// viewport (the rest can hold a plot), optional grid, x/y axes (x red, y green) and unit circle.
// Also the 2D drawing pieces those scenes share: thick strokes (solid or dashed), filled
// sectors, discs and drag handles, pointer dragging in world coordinates, and a small SVG plot.
// Everything updates in place (preallocated buffers): nothing is allocated while drawing.
import {
  BufferAttribute,
  BufferGeometry,
  CircleGeometry,
  Color,
  Group,
  Mesh,
  MeshBasicMaterial,
  OrthographicCamera,
  Scene,
  type ColorRepresentation,
  type WebGLRenderer,
} from 'three';
import { angle2d, toDegrees, toRadians } from '../../math';
import { AXIS_X, AXIS_Y } from './colors';
import { disposeObject } from './dispose';
import { LabelLayer } from './labels';
import type { SceneHost } from '../types';

/** A rectangle in the viewport's CSS pixels (x right, y down from the top-left corner). */
export { playFor } from './play';

export interface Rect {
  x: number;
  y: number;
  w: number;
  h: number;
}

/**
 * Splits a w × h viewport between the figure (`figure`) and a plot (`plot`): the plot stands
 * beside the figure on a wide panel (`width` of it, 190–`maxPlot` px) and under it on a narrow one.
 */
export function splitForPlot(w: number, h: number, figure: Rect, plot: Rect, share = 0.42, maxPlot = 280): void {
  figure.x = 0;
  figure.y = 0;
  if (w / h >= 1.25) {
    const pw = Math.min(maxPlot, Math.max(190, w * share));
    figure.w = w - pw;
    figure.h = h;
    plot.x = w - pw;
    plot.y = 6;
    plot.w = pw - 6;
    plot.h = h - 12;
  } else {
    const fh = Math.round(h * 0.62);
    figure.w = w;
    figure.h = fh;
    plot.x = 6;
    plot.y = fh;
    plot.w = w - 12;
    plot.h = h - fh - 4;
  }
}

/** The world rectangle that must be visible: centre and half sizes. */
export interface Extent {
  readonly cx: number;
  readonly cy: number;
  readonly hw: number;
  readonly hh: number;
}

/** The stage's zoom factor, shared with the pieces drawn on it. */
export interface Zoom {
  k: number;
}

/** A label to place: key, world anchor, pixel nudge. */
export interface LabelSpot {
  key: string;
  x: number;
  y: number;
  dx?: number;
  dy?: number;
  /** Pushes the label out along the world direction (ux, uy) so that its near edge is `push` px from the anchor. */
  ux?: number;
  uy?: number;
  push?: number;
}

export interface Stage2DOptions {
  readonly extent: Extent;
  /** Grid spacing in world units (0: no grid) and its half size. */
  readonly grid?: number;
  readonly gridExtent?: number;
  /** Half length of the x (red) and y (green) axes through the origin (0: none). */
  readonly axes?: number;
  /** Names written at the axes' ends. */
  readonly axisNames?: readonly [string, string];
  /** Draws the unit circle. */
  readonly unitCircle?: boolean;
  /** Padding around the extent, CSS px. */
  readonly margin?: number;
}

export interface Stage2D {
  readonly scene: Scene;
  readonly camera: OrthographicCamera;
  /** Objects added here are disposed with the stage. */
  readonly root: Group;
  readonly labels: LabelLayer;
  /** World units per nominal pixel at the design size (a 300 px tall figure): for line widths. */
  readonly u: number;
  /** Zoom against the initial extent (k = 2: twice as much world in view); strokes, knobs and aim() keep their pixel size. */
  readonly zoom: Zoom;
  /** Shows another world extent (redraw strokes afterwards: their widths follow the zoom). */
  setExtent(e: Extent): void;
  /** Sets label `key` (kit/labels.ts) and remembers it for placeLabels. */
  label(key: string, text: string, color?: string): void;
  /** Shows or hides a label. */
  showLabel(key: string, on: boolean): void;
  /**
   * Places labels in priority order at world anchors (nudged by dx, dy px); a label that would
   * overlap one placed before it moves up or down until it is clear.
   */
  placeLabels(entries: readonly LabelSpot[]): void;
  /** The figure's region in the viewport for a w × h viewport (default: all of it). */
  region: (w: number, h: number, out: Rect) => void;
  /** The region of the last frame, and the viewport size then. */
  readonly figure: Readonly<Rect>;
  readonly size: { readonly w: number; readonly h: number };
  /** Pixels per world unit in the last frame. */
  readonly scale: number;
  /** Fits the camera for a w × h viewport (render does this; call it to convert before the first frame). */
  fit(w: number, h: number): void;
  render(renderer: WebGLRenderer, width: number, height: number): void;
  /** Client (pointer) coordinates → world (x, y) into `out`. */
  toWorld(clientX: number, clientY: number, out: number[]): void;
  /** Client coordinates → viewport CSS pixels into `out`. */
  toViewport(clientX: number, clientY: number, out: number[]): void;
  /** World → viewport CSS pixels into `out`. */
  toPixels(x: number, y: number, out: number[]): void;
  /** Places label `key` at world (x, y), nudged by (dx, dy) CSS px. */
  place(key: string, x: number, y: number, dx?: number, dy?: number): void;
  /** Re-reads the theme's colours (grid, circle, background). */
  applyTheme(): void;
  /** The theme's colours now. */
  readonly colors: { background: Color; foreground: Color; grid: Color; muted: Color };
  dispose(): void;
}

export function createStage2D(host: SceneHost, opts: Stage2DOptions): Stage2D {
  const scene = new Scene();
  const camera = new OrthographicCamera(-1, 1, 1, -1, -50, 50);
  camera.position.set(0, 0, 10);
  camera.lookAt(0, 0, 0);
  const root = new Group();
  const decor = new Group();
  scene.add(decor, root);
  const labels = new LabelLayer(host.viewport);
  let extent = opts.extent;
  const u = (2 * extent.hh) / 300;
  const zoom: Zoom = { k: 1 };
  const margin = opts.margin ?? 14;
  const colors = { background: new Color(), foreground: new Color(), grid: new Color(), muted: new Color() };
  const readColors = () => {
    const c = host.colors();
    colors.background.set(c.background);
    colors.foreground.set(c.foreground);
    colors.grid.set(c.grid);
    colors.muted.set(c.muted);
  };
  readColors();

  // Decor: grid, axes, unit circle.
  let grid: Stroke | null = null;
  const gridPts: number[] = [];
  let axisX: Stroke | null = null,
    axisY: Stroke | null = null;
  /** The axes span the figure region (not the plot beside it): redrawn when the region moves. */
  let axesKey = '';
  const axisEnds = { x0: 0, x1: 0, y0: 0, y1: 0 };
  if (opts.grid) {
    const g = opts.grid;
    const half = opts.gridExtent ?? Math.ceil(Math.max(extent.hw, extent.hh) * 2.5);
    const n = Math.floor(half / g);
    grid = new Stroke(2 * (4 * n + 2), colors.grid, u * 0.8, { z: -2, zoom });
    for (let i = -n; i <= n; i++) {
      if (i === 0 && opts.axes) continue;
      gridPts.push(i * g, -half, i * g, half, -half, i * g, half, i * g);
    }
    decor.add(grid);
  }
  if (opts.axes) {
    axisX = new Stroke(2, AXIS_X, u * 1.6, { z: -1.5, zoom });
    axisY = new Stroke(2, AXIS_Y, u * 1.6, { z: -1.5, zoom });
    decor.add(axisX, axisY);
    const [nx, ny] = opts.axisNames ?? ['x', 'y'];
    labels.set('__ax', nx, AXIS_X);
    labels.set('__ay', ny, AXIS_Y);
  }
  let circle: Stroke | null = null;
  if (opts.unitCircle) {
    circle = new Stroke(129, colors.muted, u * 1.4, { z: -1, zoom });
    decor.add(circle);
  }
  const drawDecor = () => {
    grid?.setSegments(gridPts, gridPts.length / 4);
    axesKey = '';
    circle?.setArc(0, 0, 1, 0, 2 * Math.PI, 128);
  };
  drawDecor();
  const labelEls = new Map<string, HTMLElement>();
  const sizes = new Map<string, { text: string; w: number; h: number }>();
  const placed: number[] = [];
  const lp = [0, 0];
  let measureCtx: CanvasRenderingContext2D | null = null;
  const measure = (el: HTMLElement, text: string): number => {
    if (!measureCtx) {
      measureCtx = document.createElement('canvas').getContext('2d');
      if (measureCtx) {
        const cs = getComputedStyle(el);
        measureCtx.font = `${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
      }
    }
    return measureCtx ? Math.ceil(measureCtx.measureText(text).width) : text.length * 8;
  };

  const figure: Rect = { x: 0, y: 0, w: 1, h: 1 };
  const size = { w: 1, h: 1 };
  let scale = 1;
  let left = -1,
    top = 1;

  const stage: Stage2D = {
    scene,
    camera,
    root,
    labels,
    u,
    zoom,
    setExtent(e) {
      extent = e;
      zoom.k = e.hh / opts.extent.hh;
      drawDecor();
    },
    label(key, text, color) {
      labelEls.set(key, labels.set(key, text, color));
    },
    showLabel(key, on) {
      labels.show(key, on);
    },
    placeLabels(entries) {
      placed.length = 0;
      for (const e of entries) {
        const el = labelEls.get(e.key);
        if (!el || el.hidden) continue;
        let sz = sizes.get(e.key);
        const text = el.textContent ?? '';
        if (!sz || sz.text !== text) {
          // Measured on a canvas, not with offsetWidth: reading layout while labels change every
          // frame would force a layout of the whole deck each frame.
          sz = { text, w: measure(el, text), h: 18 };
          sizes.set(e.key, sz);
        }
        stage.toPixels(e.x, e.y, lp);
        let cx = lp[0] + (e.dx ?? 0),
          cy0 = lp[1] + (e.dy ?? 0);
        const hw = sz.w / 2 + 2,
          hh = sz.h / 2;
        if (e.push !== undefined) {
          const len = Math.hypot(e.ux ?? 0, e.uy ?? 0);
          if (len > 1e-12) {
            const ux = (e.ux ?? 0) / len,
              uy = -(e.uy ?? 0) / len;
            // Distance from the centre to the box edge along (ux, uy), plus the push.
            const reach = Math.min(Math.abs(ux) > 1e-6 ? hw / Math.abs(ux) : Infinity, Math.abs(uy) > 1e-6 ? hh / Math.abs(uy) : Infinity);
            cx += ux * (reach + e.push);
            cy0 += uy * (reach + e.push);
          }
        }
        let cy = cy0;
        for (let step = 0; step < 9; step++) {
          const off = step === 0 ? 0 : Math.ceil(step / 2) * (step % 2 ? 1 : -1) * (sz.h * 0.9);
          cy = cy0 + off;
          let clear = true;
          for (let i = 0; i < placed.length; i += 4) {
            if (Math.abs(cx - placed[i]) < hw + placed[i + 2] && Math.abs(cy - placed[i + 1]) < hh + placed[i + 3]) {
              clear = false;
              break;
            }
          }
          if (clear) break;
          if (step === 8) cy = cy0;
        }
        placed.push(cx, cy, hw, hh);
        labels.place(e.key, left + cx / scale, top - cy / scale, 0, camera, size.w, size.h);
      }
    },
    region: (w, h, out) => {
      out.x = 0;
      out.y = 0;
      out.w = w;
      out.h = h;
    },
    figure,
    size,
    get scale() {
      return scale;
    },
    colors,
    fit(w, h) {
      size.w = w;
      size.h = h;
      stage.region(w, h, figure);
      const fw = Math.max(1, figure.w - 2 * margin),
        fh = Math.max(1, figure.h - 2 * margin);
      scale = Math.min(fw / (2 * extent.hw), fh / (2 * extent.hh));
      const cxp = figure.x + figure.w / 2,
        cyp = figure.y + figure.h / 2;
      left = extent.cx - cxp / scale;
      top = extent.cy + cyp / scale;
      const right = left + w / scale,
        bottom = top - h / scale;
      if (camera.left !== left || camera.right !== right || camera.top !== top || camera.bottom !== bottom) {
        camera.left = left;
        camera.right = right;
        camera.top = top;
        camera.bottom = bottom;
        camera.updateProjectionMatrix();
      }
      if (opts.axes) {
        const a = opts.axes;
        axisEnds.x0 = Math.max(-a, left + (figure.x + 4) / scale);
        axisEnds.x1 = Math.min(a, left + (figure.x + figure.w - 4) / scale);
        axisEnds.y1 = Math.min(a, top - (figure.y + 4) / scale);
        axisEnds.y0 = Math.max(-a, top - (figure.y + figure.h - 4) / scale);
        const key = `${axisEnds.x0}|${axisEnds.x1}|${axisEnds.y0}|${axisEnds.y1}|${zoom.k}`;
        if (key !== axesKey) {
          axesKey = key;
          axisX?.setLine(axisEnds.x0, 0, axisEnds.x1, 0);
          axisY?.setLine(0, axisEnds.y0, 0, axisEnds.y1);
        }
      }
    },
    render(renderer, width, height) {
      stage.fit(width, height);
      if (opts.axes) {
        stage.place('__ax', axisEnds.x1, 0, -12, -12);
        stage.place('__ay', 0, axisEnds.y1, 14, 8);
      }
      renderer.render(scene, camera);
    },
    toViewport(clientX, clientY, out) {
      const rect = host.viewport.getBoundingClientRect();
      const k = rect.width > 0 ? host.viewport.clientWidth / rect.width : 1;
      out[0] = (clientX - rect.left) * k;
      out[1] = (clientY - rect.top) * k;
    },
    toWorld(clientX, clientY, out) {
      stage.toViewport(clientX, clientY, out);
      out[0] = left + out[0] / scale;
      out[1] = top - out[1] / scale;
    },
    toPixels(x, y, out) {
      out[0] = (x - left) * scale;
      out[1] = (top - y) * scale;
    },
    place(key, x, y, dx = 0, dy = 0) {
      labels.place(key, x + dx / scale, y - dy / scale, 0, camera, size.w, size.h);
    },
    applyTheme() {
      readColors();
      scene.background = colors.background;
      grid?.material.color.copy(colors.grid);
      circle?.material.color.copy(colors.muted);
    },
    dispose() {
      labels.dispose();
      disposeObject(decor);
      disposeObject(root);
      scene.clear();
    },
  };
  scene.background = colors.background;
  return stage;
}

// ---------------------------------------------------------------------------------------------
// Drawing pieces.

export interface StrokeOptions {
  /** Dash pattern in world units: [on, off]. */
  readonly dash?: readonly [number, number];
  readonly opacity?: number;
  /** Layer: larger z is drawn over smaller z. */
  readonly z?: number;
  /** Quads available (default: the number of points; dashes need more). */
  readonly maxQuads?: number;
  /** The stage's zoom: width and dashes keep their pixel size when the extent changes. */
  readonly zoom?: Zoom;
}

const scratchPts: number[] = [];

/** A thick polyline (or separate segments) in the z = 0 plane, optionally dashed; updated in place. Setting points never changes `visible`. */
export class Stroke extends Mesh<BufferGeometry, MeshBasicMaterial> {
  private readonly pos: Float32Array;
  private readonly maxQuads: number;
  private readonly dash: readonly [number, number] | null;
  private quads = 0;
  private readonly layer: number;
  private readonly zoom: Zoom | null;

  constructor(
    maxPoints: number,
    color: ColorRepresentation,
    public width: number,
    opts: StrokeOptions = {},
  ) {
    const maxQuads = opts.maxQuads ?? Math.max(1, maxPoints);
    const pos = new Float32Array(maxQuads * 18);
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(pos, 3));
    const opacity = opts.opacity ?? 1;
    super(geometry, new MeshBasicMaterial({ color, transparent: opacity < 1, opacity, depthWrite: opacity >= 1 }));
    this.pos = pos;
    this.maxQuads = maxQuads;
    this.dash = opts.dash && opts.dash[0] > 0 && opts.dash[1] >= 0 ? opts.dash : null;
    this.layer = opts.z ?? 0;
    this.zoom = opts.zoom ?? null;
    this.frustumCulled = false;
    geometry.setDrawRange(0, 0);
  }

  private begin(): void {
    this.quads = 0;
  }

  private quad(x0: number, y0: number, x1: number, y1: number): void {
    if (this.quads >= this.maxQuads) return;
    const dx = x1 - x0,
      dy = y1 - y0;
    const len = Math.hypot(dx, dy);
    if (len < 1e-12) return;
    const h = (this.width * (this.zoom?.k ?? 1)) / 2;
    // Extend both ends by half the width (square caps) so joints close when opaque.
    const ext = this.material.transparent ? 0 : h;
    const ux = dx / len,
      uy = dy / len;
    const ax = x0 - ux * ext,
      ay = y0 - uy * ext,
      bx = x1 + ux * ext,
      by = y1 + uy * ext;
    const nx = -uy * h,
      ny = ux * h;
    const z = this.layer;
    const p = this.pos;
    let i = this.quads * 18;
    p[i++] = ax + nx;
    p[i++] = ay + ny;
    p[i++] = z;
    p[i++] = ax - nx;
    p[i++] = ay - ny;
    p[i++] = z;
    p[i++] = bx + nx;
    p[i++] = by + ny;
    p[i++] = z;
    p[i++] = bx + nx;
    p[i++] = by + ny;
    p[i++] = z;
    p[i++] = ax - nx;
    p[i++] = ay - ny;
    p[i++] = z;
    p[i++] = bx - nx;
    p[i++] = by - ny;
    p[i] = z;
    this.quads++;
  }

  private end(): void {
    this.geometry.setDrawRange(0, this.quads * 6);
    (this.geometry.attributes.position as BufferAttribute).needsUpdate = true;
  }

  /** The polyline through `count` points (flat x, y pairs). */
  setPoints(pts: ArrayLike<number>, count: number): this {
    this.begin();
    if (!this.dash) {
      for (let k = 0; k + 1 < count; k++) this.quad(pts[2 * k], pts[2 * k + 1], pts[2 * k + 2], pts[2 * k + 3]);
    } else {
      const zoom = this.zoom?.k ?? 1;
      const on = this.dash[0] * zoom,
        period = (this.dash[0] + this.dash[1]) * zoom;
      let s = 0; // arc length at the segment start
      for (let seg = 0; seg + 1 < count; seg++) {
        const x0 = pts[2 * seg],
          y0 = pts[2 * seg + 1],
          x1 = pts[2 * seg + 2],
          y1 = pts[2 * seg + 3];
        const len = Math.hypot(x1 - x0, y1 - y0);
        if (len < 1e-12) continue;
        // Dashes k cover arc length [k·period, k·period + on]; cut each with [s, s + len].
        for (let k = Math.floor(s / period); k * period < s + len && this.quads < this.maxQuads; k++) {
          const a = Math.max(0, k * period - s),
            b = Math.min(len, k * period + on - s);
          if (b > a)
            this.quad(x0 + ((x1 - x0) * a) / len, y0 + ((y1 - y0) * a) / len, x0 + ((x1 - x0) * b) / len, y0 + ((y1 - y0) * b) / len);
        }
        s += len;
      }
    }
    this.end();
    return this;
  }

  /** Separate segments: `count` × (x0, y0, x1, y1). */
  setSegments(segs: ArrayLike<number>, count: number): this {
    this.begin();
    for (let k = 0; k < count; k++) this.quad(segs[4 * k], segs[4 * k + 1], segs[4 * k + 2], segs[4 * k + 3]);
    this.end();
    return this;
  }

  /** One segment. */
  setLine(x0: number, y0: number, x1: number, y1: number): this {
    scratchPts.length = 4;
    scratchPts[0] = x0;
    scratchPts[1] = y0;
    scratchPts[2] = x1;
    scratchPts[3] = y1;
    return this.setPoints(scratchPts, 2);
  }

  /** The arc of radius r about (cx, cy) from angle a0 to a1 (radians, either direction). */
  setArc(cx: number, cy: number, r: number, a0: number, a1: number, segments = 48): this {
    const n = Math.max(1, Math.min(segments, Math.ceil((Math.abs(a1 - a0) / (2 * Math.PI)) * segments) || 1));
    scratchPts.length = 2 * (n + 1);
    for (let k = 0; k <= n; k++) {
      const a = a0 + ((a1 - a0) * k) / n;
      scratchPts[2 * k] = cx + r * Math.cos(a);
      scratchPts[2 * k + 1] = cy + r * Math.sin(a);
    }
    return this.setPoints(scratchPts, n + 1);
  }

  /** A spiral from angle a0 to a1 whose radius goes from r0 to r1: a swept angle of more than one turn stays readable. */
  setSpiral(a0: number, a1: number, r0: number, r1: number, segments = 96): this {
    const n = Math.max(1, Math.min(segments, Math.ceil((Math.abs(a1 - a0) / (2 * Math.PI)) * 64)));
    scratchPts.length = 2 * (n + 1);
    for (let k = 0; k <= n; k++) {
      const s = k / n,
        a = a0 + (a1 - a0) * s,
        r = r0 + (r1 - r0) * s;
      scratchPts[2 * k] = r * Math.cos(a);
      scratchPts[2 * k + 1] = r * Math.sin(a);
    }
    return this.setPoints(scratchPts, n + 1);
  }

  override dispose(): void {
    disposeObject(this);
  }
}

/** A filled ring sector (r0 = 0: a pie slice) from angle a0 to a1, updated in place. */
export class Sector extends Mesh<BufferGeometry, MeshBasicMaterial> {
  private readonly pos: Float32Array;
  constructor(
    private readonly maxSegments: number,
    color: ColorRepresentation,
    opacity = 0.18,
    private readonly layer = -0.5,
  ) {
    const pos = new Float32Array(maxSegments * 18);
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(pos, 3));
    super(geometry, new MeshBasicMaterial({ color, transparent: true, opacity, depthWrite: false }));
    this.pos = pos;
    this.frustumCulled = false;
    geometry.setDrawRange(0, 0);
  }

  set(cx: number, cy: number, r0: number, r1: number, a0: number, a1: number): this {
    const n = Math.max(1, Math.min(this.maxSegments, Math.ceil((Math.abs(a1 - a0) / (2 * Math.PI)) * 96)));
    const p = this.pos,
      z = this.layer;
    let i = 0;
    for (let k = 0; k < n; k++) {
      const b0 = a0 + ((a1 - a0) * k) / n,
        b1 = a0 + ((a1 - a0) * (k + 1)) / n;
      const c0 = Math.cos(b0),
        s0 = Math.sin(b0),
        c1 = Math.cos(b1),
        s1 = Math.sin(b1);
      p[i++] = cx + r0 * c0;
      p[i++] = cy + r0 * s0;
      p[i++] = z;
      p[i++] = cx + r1 * c0;
      p[i++] = cy + r1 * s0;
      p[i++] = z;
      p[i++] = cx + r1 * c1;
      p[i++] = cy + r1 * s1;
      p[i++] = z;
      p[i++] = cx + r0 * c0;
      p[i++] = cy + r0 * s0;
      p[i++] = z;
      p[i++] = cx + r1 * c1;
      p[i++] = cy + r1 * s1;
      p[i++] = z;
      p[i++] = cx + r0 * c1;
      p[i++] = cy + r0 * s1;
      p[i++] = z;
    }
    this.geometry.setDrawRange(0, Math.abs(a1 - a0) > 1e-12 && r1 > r0 ? n * 6 : 0);
    (this.geometry.attributes.position as BufferAttribute).needsUpdate = true;
    return this;
  }

  override dispose(): void {
    disposeObject(this);
  }
}

/** A filled dot of radius r (world units). */
export class Dot extends Mesh<CircleGeometry, MeshBasicMaterial> {
  constructor(
    r: number,
    color: ColorRepresentation,
    z = 0.5,
    opacity = 1,
    private readonly zoom: Zoom | null = null,
  ) {
    super(new CircleGeometry(r, 24), new MeshBasicMaterial({ color, transparent: opacity < 1, opacity, depthWrite: opacity >= 1 }));
    this.position.z = z;
  }
  at(x: number, y: number): this {
    this.position.x = x;
    this.position.y = y;
    if (this.zoom) this.scale.setScalar(this.zoom.k);
    return this;
  }
  override dispose(): void {
    disposeObject(this);
  }
}

/** A drag knob: a coloured ring with a background-coloured middle, so it reads as "grab here". */
export class Knob extends Group {
  private readonly ring: Dot;
  private readonly hole: Dot;
  constructor(r: number, color: ColorRepresentation, background: Color, z = 0.8, zoom: Zoom | null = null) {
    super();
    this.ring = new Dot(r, color, z, 1, zoom);
    this.hole = new Dot(r * 0.55, background, z + 0.01, 1, zoom);
    this.add(this.ring, this.hole);
  }
  at(x: number, y: number): this {
    this.ring.at(x, y);
    this.hole.at(x, y);
    return this;
  }
  setBackground(c: Color): void {
    this.hole.material.color.copy(c);
  }
  setColor(c: ColorRepresentation): void {
    this.ring.material.color.set(c);
  }
  override dispose(): void {
    disposeObject(this);
  }
}

// ---------------------------------------------------------------------------------------------
// Dragging.

export interface DragHandle {
  /** Current world position of the handle. */
  pos(out: number[]): void;
  /** Called with the pointer's world position while dragging. */
  drag(x: number, y: number): void;
  /** Ignored while this returns false. */
  enabled?(): boolean;
  start?(): void;
  end?(): void;
}

export interface Dragger {
  dispose(): void;
  /** True while a handle is held. */
  readonly active: boolean;
}

/**
 * Pointer dragging on `host.viewport`: the nearest enabled handle within reach (CSS px; more for
 * touch) follows the pointer. `background(x, y)` in viewport px gets presses that hit no handle
 * (e.g. a plot region); return true to keep receiving moves.
 */
export function createDragger(
  host: SceneHost,
  stage: Stage2D,
  handles: readonly DragHandle[],
  opts: { reach?: number; background?: (vx: number, vy: number, first: boolean) => boolean; end?: () => void } = {},
): Dragger {
  const el = host.viewport;
  const w = [0, 0],
    hp = [0, 0],
    v = [0, 0];
  let held: DragHandle | null = null;
  let bg = false;
  let pointer = -1;
  const prevCursor = el.style.cursor;
  el.style.cursor = 'default';

  const pick = (e: PointerEvent): DragHandle | null => {
    stage.toViewport(e.clientX, e.clientY, v);
    const reach = opts.reach ?? (e.pointerType === 'touch' ? 28 : 16);
    let best: DragHandle | null = null;
    let bestD = reach;
    for (const h of handles) {
      if (h.enabled && !h.enabled()) continue;
      h.pos(hp);
      stage.toPixels(hp[0], hp[1], hp);
      const d = Math.hypot(hp[0] - v[0], hp[1] - v[1]);
      if (d <= bestD) {
        bestD = d;
        best = h;
      }
    }
    return best;
  };
  const down = (e: PointerEvent) => {
    if (pointer !== -1 || (e.pointerType === 'mouse' && e.button !== 0)) return;
    const h = pick(e);
    if (h) {
      held = h;
      h.start?.();
    } else if (opts.background) {
      stage.toViewport(e.clientX, e.clientY, v);
      bg = opts.background(v[0], v[1], true);
      if (!bg) return;
    } else return;
    pointer = e.pointerId;
    el.setPointerCapture?.(e.pointerId);
    e.preventDefault();
    move(e);
  };
  const move = (e: PointerEvent) => {
    if (pointer === -1) {
      if (e.pointerType === 'mouse') el.style.cursor = pick(e) ? 'grab' : 'default';
      return;
    }
    if (e.pointerId !== pointer) return;
    if (held) {
      stage.toWorld(e.clientX, e.clientY, w);
      held.drag(w[0], w[1]);
      el.style.cursor = 'grabbing';
    } else if (bg && opts.background) {
      stage.toViewport(e.clientX, e.clientY, v);
      opts.background(v[0], v[1], false);
    }
  };
  const up = (e: PointerEvent) => {
    if (e.pointerId !== pointer) return;
    held?.end?.();
    const was = held !== null || bg;
    held = null;
    bg = false;
    pointer = -1;
    if (el.hasPointerCapture?.(e.pointerId)) el.releasePointerCapture(e.pointerId);
    el.style.cursor = 'default';
    if (was) opts.end?.();
  };
  el.addEventListener('pointerdown', down);
  el.addEventListener('pointermove', move);
  el.addEventListener('pointerup', up);
  el.addEventListener('pointercancel', up);
  return {
    get active() {
      return pointer !== -1;
    },
    dispose() {
      el.removeEventListener('pointerdown', down);
      el.removeEventListener('pointermove', move);
      el.removeEventListener('pointerup', up);
      el.removeEventListener('pointercancel', up);
      el.style.cursor = prevCursor;
    },
  };
}

/**
 * Dragging an angle round and round: the new angle (degrees) is the previous one plus the
 * shortest turn to the pointer's direction, so several turns accumulate (30° → 390°), clamped
 * to [min, max]. Pure.
 */
export function dragAngleDeg(prevDeg: number, x: number, y: number, min = -Infinity, max = Infinity): number {
  if (x === 0 && y === 0) return prevDeg;
  const next = prevDeg + toDegrees(angle2d.shortestDelta(toRadians(prevDeg), Math.atan2(y, x)));
  return Math.min(max, Math.max(min, next));
}

// ---------------------------------------------------------------------------------------------
// A small SVG plot over the viewport (crisp text, themed by CSS variables, nothing to dispose in GL).

const SVG = 'http://www.w3.org/2000/svg';
const svgEl = <K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number>,
  parent?: Element,
): SVGElementTagNameMap[K] => {
  const e = document.createElementNS(SVG, tag);
  for (const [k, val] of Object.entries(attrs)) e.setAttribute(k, String(val));
  parent?.append(e);
  return e;
};

export interface PlotSeries {
  readonly key: string;
  readonly color: string;
  readonly label: string;
  readonly dash?: string;
}

/**
 * A line plot (x in [0, 1]) with a title, axis names, up to a few series and a marker at the
 * current x. Its SVG coordinates follow the rectangle's aspect (text stays the same size).
 */
export class Plot {
  readonly svg: SVGSVGElement;
  private readonly frame: SVGRectElement;
  private readonly title: SVGTextElement;
  private readonly yName: SVGTextElement;
  private readonly xTicks: SVGTextElement[] = [];
  private readonly xName: SVGTextElement;
  private readonly marker: SVGLineElement;
  private readonly yTickTexts: SVGTextElement[] = [];
  private readonly yTickLines: SVGLineElement[] = [];
  private readonly lines = new Map<string, SVGPolylineElement>();
  private readonly dots = new Map<string, SVGCircleElement>();
  private readonly legends = new Map<string, { line: SVGLineElement; text: SVGTextElement }>();
  private readonly data = new Map<string, { ys: Float64Array; count: number }>();
  private readonly keys: string[];
  private readonly rect: Rect = { x: -1, y: -1, w: -1, h: -1 };
  private ticks: readonly { value: number; label: string }[] = [];
  private markerX = 0;
  private markerValues: Readonly<Record<string, number>> = {};
  private ymin = 0;
  private ymax = 1;
  private readonly W = 240;
  private H = 200;
  private readonly L = 40;
  private readonly R = 10;
  private readonly T = 26;
  private B = 56;

  constructor(viewport: HTMLElement, title: string, xName: string, yName: string, series: readonly PlotSeries[]) {
    this.svg = svgEl('svg', { class: 'scene-plot', 'aria-hidden': 'true', preserveAspectRatio: 'xMidYMid meet' });
    Object.assign(this.svg.style, { position: 'absolute', pointerEvents: 'none', overflow: 'visible', fontFamily: 'inherit' });
    this.frame = svgEl('rect', { fill: 'none', stroke: 'var(--scene-grid)', 'stroke-width': 1 }, this.svg);
    this.title = svgEl('text', { x: 4, y: 14, 'font-size': 12.5, 'font-weight': 700, fill: 'var(--scene-fg)' }, this.svg);
    this.title.textContent = title;
    this.yName = svgEl('text', { x: 4, 'font-size': 10.5, fill: 'var(--scene-muted)' }, this.svg);
    this.yName.textContent = yName;
    for (let k = 0; k < 3; k++) {
      this.yTickLines.push(svgEl('line', { stroke: 'var(--scene-grid)', 'stroke-width': 1, 'stroke-dasharray': '3 3' }, this.svg));
      this.yTickTexts.push(
        svgEl('text', { 'font-size': 10.5, 'text-anchor': 'end', 'dominant-baseline': 'middle', fill: 'var(--scene-muted)' }, this.svg),
      );
    }
    for (const label of ['0', '0.5', '1']) {
      const e = svgEl('text', { 'font-size': 10.5, 'text-anchor': 'middle', fill: 'var(--scene-muted)' }, this.svg);
      e.textContent = label;
      this.xTicks.push(e);
    }
    this.xName = svgEl(
      'text',
      { 'font-size': 11.5, 'text-anchor': 'middle', 'font-style': 'italic', fill: 'var(--scene-muted)' },
      this.svg,
    );
    this.xName.textContent = xName;
    this.marker = svgEl('line', { stroke: 'var(--scene-muted)', 'stroke-width': 1 }, this.svg);
    this.keys = series.map((s) => s.key);
    for (const s of series) {
      this.lines.set(
        s.key,
        svgEl(
          'polyline',
          { fill: 'none', stroke: s.color, 'stroke-width': 2.2, 'stroke-dasharray': s.dash ?? 'none', 'stroke-linejoin': 'round' },
          this.svg,
        ),
      );
      this.dots.set(s.key, svgEl('circle', { r: 3.8, fill: s.color }, this.svg));
      const line = svgEl('line', { stroke: s.color, 'stroke-width': 2.2, 'stroke-dasharray': s.dash ?? 'none' }, this.svg);
      const text = svgEl('text', { 'font-size': 11.5, fill: 'var(--scene-fg)' }, this.svg);
      text.textContent = s.label;
      this.legends.set(s.key, { line, text });
    }
    this.B = 34 + 15 * series.length;
    this.layout();
    viewport.append(this.svg);
  }

  private px(x: number): number {
    return this.L + x * (this.W - this.L - this.R);
  }
  private py(y: number): number {
    return this.T + ((this.ymax - y) / (this.ymax - this.ymin)) * (this.H - this.T - this.B);
  }

  /** Everything that depends on the SVG's height. */
  private layout(): void {
    const { W, H, L, R, T, B } = this;
    const set = (e: Element, attrs: Record<string, number>) => {
      for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v.toFixed(1));
    };
    this.svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
    set(this.frame, { x: L, y: T, width: W - L - R, height: H - T - B });
    set(this.yName, { y: T - 6 });
    [0, 0.5, 1].forEach((x, i) => set(this.xTicks[i], { x: this.px(x), y: H - B + 13 }));
    set(this.xName, { x: this.px(0.75), y: H - B + 14 });
    set(this.marker, { y1: T, y2: H - B });
    this.keys.forEach((key, i) => {
      const lg = this.legends.get(key)!;
      const ly = H - B + 31 + i * 15;
      set(lg.line, { x1: 6, x2: 26, y1: ly - 4, y2: ly - 4 });
      set(lg.text, { x: 32, y: ly });
    });
    this.setY(this.ymin, this.ymax, this.ticks);
    for (const [key, d] of this.data) this.drawSeries(key, d.ys, d.count);
    this.setMarker(this.markerX, this.markerValues);
  }

  /** Shows or hides one series (its line, dot and legend). */
  setSeriesVisible(key: string, on: boolean): void {
    const d = on ? '' : 'none';
    const line = this.lines.get(key),
      dot = this.dots.get(key),
      lg = this.legends.get(key);
    if (line) line.style.display = d;
    if (dot && !on) dot.style.display = d;
    if (lg) {
      lg.line.style.display = d;
      lg.text.style.display = d;
    }
  }

  setTitle(text: string): void {
    if (this.title.textContent !== text) this.title.textContent = text;
  }

  setLegend(key: string, text: string): void {
    const e = this.legends.get(key)?.text;
    if (e && e.textContent !== text) e.textContent = text;
  }

  /** Places the plot over the viewport rectangle `r` (CSS px). */
  setRect(r: Rect): void {
    if (r.x === this.rect.x && r.y === this.rect.y && r.w === this.rect.w && r.h === this.rect.h) return;
    Object.assign(this.rect, r);
    Object.assign(this.svg.style, { left: `${r.x}px`, top: `${r.y}px`, width: `${r.w}px`, height: `${r.h}px` });
    const H = Math.round(Math.min(340, Math.max(150, (this.W * r.h) / Math.max(1, r.w))));
    if (H !== this.H) {
      this.H = H;
      this.layout();
    }
  }

  /** The y range and up to three labelled reference lines. */
  setY(min: number, max: number, ticks: readonly { value: number; label: string }[]): void {
    this.ymin = min;
    this.ymax = max === min ? min + 1 : max;
    this.ticks = ticks;
    this.yTickLines.forEach((l, k) => {
      const tick = ticks[k];
      l.style.display = tick ? '' : 'none';
      this.yTickTexts[k].style.display = tick ? '' : 'none';
      if (!tick) return;
      const y = this.py(tick.value).toFixed(1);
      l.setAttribute('x1', String(this.L));
      l.setAttribute('x2', String(this.W - this.R));
      l.setAttribute('y1', y);
      l.setAttribute('y2', y);
      this.yTickTexts[k].setAttribute('x', String(this.L - 4));
      this.yTickTexts[k].setAttribute('y', y);
      if (this.yTickTexts[k].textContent !== tick.label) this.yTickTexts[k].textContent = tick.label;
    });
  }

  private drawSeries(key: string, ys: ArrayLike<number>, count: number): void {
    const line = this.lines.get(key);
    if (!line) return;
    const parts: string[] = [];
    for (let k = 0; k < count; k++) parts.push(`${this.px(k / (count - 1)).toFixed(1)},${this.py(ys[k]).toFixed(1)}`);
    line.setAttribute('points', parts.join(' '));
  }

  /** Series `key` through `count` samples y[k] at x = k / (count − 1) (call setY first). */
  setSeries(key: string, ys: ArrayLike<number>, count: number): void {
    let d = this.data.get(key);
    if (!d || d.ys.length < count) {
      d = { ys: new Float64Array(count), count };
      this.data.set(key, d);
    }
    for (let k = 0; k < count; k++) d.ys[k] = ys[k];
    d.count = count;
    this.drawSeries(key, d.ys, count);
  }

  /** The marker at x, and each series' dot at its value there. */
  setMarker(x: number, values: Readonly<Record<string, number>>): void {
    this.markerX = x;
    this.markerValues = values;
    const X = this.px(x).toFixed(1);
    this.marker.setAttribute('x1', X);
    this.marker.setAttribute('x2', X);
    for (const [key, dot] of this.dots) {
      const v = values[key];
      dot.style.display = v === undefined ? 'none' : '';
      if (v === undefined) continue;
      dot.setAttribute('cx', X);
      dot.setAttribute('cy', this.py(v).toFixed(1));
    }
  }

  /** Viewport px → the plot's x in [0, 1] (clamped), or null when outside the plot's rectangle. */
  xAt(vx: number, vy: number): number | null {
    const r = this.rect;
    if (this.svg.style.display === 'none' || vx < r.x || vx > r.x + r.w || vy < r.y || vy > r.y + r.h) return null;
    // The SVG keeps its aspect ratio (meet): map through the scaled box.
    const s = Math.min(r.w / this.W, r.h / this.H);
    const ox = r.x + (r.w - this.W * s) / 2;
    const sx = (vx - ox) / s;
    return Math.min(1, Math.max(0, (sx - this.L) / (this.W - this.L - this.R)));
  }

  show(on: boolean): void {
    this.svg.style.display = on ? '' : 'none';
  }

  dispose(): void {
    this.svg.remove();
  }
}

/** An angle in degrees for labels: "30°", "22.5°", "33.75°" (at most two decimals, no trailing zeros; never "-0°"). */
export function fmtAngle(deg: number): string {
  if (!Number.isFinite(deg)) return '—';
  const d = Math.round(deg * 100) / 100;
  const s = String(d === 0 ? 0 : d);
  return `${s}°`;
}

/** The same for TeX: "30^\circ". */
export const texAngle = (deg: number): string => fmtAngle(deg).replace('°', '^\\circ');

/** Aims `arrow` (kit/arrow.ts) in the plane from (x0, y0) to (x1, y1) at layer z. */
export function aim(
  arrow: {
    setXYZ(fx: number, fy: number, fz: number, tx: number, ty: number, tz: number): unknown;
    scale: { setScalar(k: number): unknown };
  },
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  z = 0.5,
  zoom: Zoom | null = null,
): void {
  // With a zoom k the arrow is drawn k times larger (radius and head keep their pixel size), so
  // its local length is the world length / k.
  const k = zoom?.k ?? 1;
  arrow.scale.setScalar(k);
  arrow.setXYZ(x0, y0, z, x0 + (x1 - x0) / k, y0 + (y1 - y0) / k, z);
}

/**
 * Runs `fn` at most every `ms` milliseconds: at once when it has been quiet long enough, else once
 * more at the end (trailing), so the last state is always shown. For KaTeX readouts while dragging
 * or playing (typesetting every frame would cost more than drawing the frame).
 */
export function throttled(fn: () => void, ms = 100): { (): void; cancel(): void } {
  let last = -Infinity;
  let timer = 0;
  const run = () => {
    timer = 0;
    last = performance.now();
    fn();
  };
  const call = () => {
    const wait = last + ms - performance.now();
    if (wait <= 0 && !timer) run();
    else if (!timer) timer = window.setTimeout(run, Math.max(0, wait));
  };
  call.cancel = () => {
    if (timer) window.clearTimeout(timer);
    timer = 0;
  };
  return call;
}
