// HTML labels over the viewport, placed at projected 3D points: crisp text in any theme, no
// textures to dispose. A scene gives each label its anchor in render() without allocating:
//
//   labels.frame(stage.camera, w, h);          // once per frame (or per sub-viewport)
//   labels.at('p', x, y, z);                   // then each label at its world point
//
// After the scene's render the skeleton calls layoutLabels(viewport) (kit/scene.ts), so no scene
// can forget it: every label then moves to the nearest place around its anchor where it covers no
// other label, no drag handle, no registered line, not the focus button and not the panel's edge
// (kit/label-placement.ts), in the order the labels were given their anchors this frame. A label
// away from its anchor gets a thin leader line back to it. Sizes are read from the DOM only when a
// label's text or the viewport's size changed, in one batch.
import { setRichText } from './rich-text';
import { textColor } from './constants';
import { Vector3, type Camera, type Object3D } from 'three';
import { Arrow } from './arrow';
import { createObstacles, placeLabels, type PlacedLabel } from './label-placement';

const p = new Vector3();
const q = new Vector3();
const SVG = 'http://www.w3.org/2000/svg';
/** A `--mode test` build: the layer shows the browser tests what it kept clear (a constant false elsewhere, so dropped). */
const TEST_BUILD = import.meta.env.MODE === 'test';
/** A label whose box is farther than this from its anchor gets a leader line, px. */
const LEADER_PX = 5;

/** Where `at` projects to: a camera and a w × h CSS px viewport whose top left is (left, top). */
interface Frame {
  camera: Camera | null;
  w: number;
  h: number;
  left: number;
  top: number;
  /** Labels whose point projects outside ±edge (normalized device coordinates) are hidden. */
  edge: number;
  /** The rectangle its labels stay inside (default: the frame itself). */
  bx0: number;
  by0: number;
  bx1: number;
  by1: number;
}

/** Where a frame sits in the layer (a sub-viewport) and how far its labels may project. */
interface FrameOptions {
  readonly left?: number;
  readonly top?: number;
  readonly edge?: number;
}

/** The default frame: the whole layer (shared, so frame() allocates nothing). */
const WHOLE: FrameOptions = Object.freeze({});

/** A label: its element, what placement needs, and its leader line (made when first needed). */
interface Entry extends PlacedLabel {
  readonly el: HTMLElement;
  text: string;
  /** Hidden by show(false). */
  hidden: boolean;
  /** Projected in front of the camera and inside the frame's edge. */
  inView: boolean;
  /** Pushed out along (ux, uy) (px, y down) so that its near edge is `push` px from its nudged anchor (push < 0: not pushed). */
  ux: number;
  uy: number;
  push: number;
  /** Its size must be read again (the text or the viewport changed). */
  stale: boolean;
  /** The layout in which it was last given an anchor. */
  stamp: number;
  leader: SVGLineElement | null;
  /** It gives way (makeOptional): not shown where it would cover another label; `crowded` while so. */
  optional: boolean;
  crowded: boolean;
}

/** Where obstacles are added for a layout: boxes and segments in the layer's px. */
export interface ObstacleSink {
  /** The layer's size, px (the full viewport). */
  readonly width: number;
  readonly height: number;
  /** A box to keep clear, px. */
  box(x0: number, y0: number, x1: number, y1: number): void;
  /** A drawn line labels must not cross, px. */
  segment(x0: number, y0: number, x1: number, y1: number): void;
  /** A round handle of radius r px at world point (x, y, z) seen by `camera` over the whole layer. */
  handle(camera: Camera, x: number, y: number, z: number, r: number): void;
  /** A drawn line from world point a to b seen by `camera` over the whole layer. */
  line(camera: Camera, ax: number, ay: number, az: number, bx: number, by: number, bz: number): void;
}

/** Adds a frame's obstacles (drag handles and the like), called at each layout. */
export type ObstacleSource = (sink: ObstacleSink) => void;

const layers = new WeakMap<HTMLElement, LabelLayer>();
const sources = new WeakMap<HTMLElement, Set<ObstacleSource>>();
const lateSources = new WeakMap<HTMLElement, Set<(layer: LabelLayer) => void>>();

/** Lays out the labels of `viewport` (the skeleton calls it after every render). */
export function layoutLabels(viewport: HTMLElement): void {
  layers.get(viewport)?.layout();
}

/** The label layer of `viewport`, if it has one. */
export function labelLayerOf(viewport: HTMLElement): LabelLayer | undefined {
  return layers.get(viewport);
}

/**
 * Labels that `source` gives their anchors at each layout of `viewport`, after the scene's own
 * (so last in priority: the 3D stage's axis letters give way to what the scene names); returns the removal.
 */
export function addLateLabels(viewport: HTMLElement, source: (layer: LabelLayer) => void): () => void {
  let set = lateSources.get(viewport);
  if (!set) lateSources.set(viewport, (set = new Set()));
  set.add(source);
  return () => set.delete(source);
}

/** Measures the labels of `viewport` again at its next layout (a font arrived). */
export function remeasureLabels(viewport: HTMLElement): void {
  layers.get(viewport)?.remeasure();
}

/** Registers obstacles the labels of `viewport` avoid (e.g. 3D drag handles); returns the removal. */
export function addLabelObstacles(viewport: HTMLElement, source: ObstacleSource): () => void {
  let set = sources.get(viewport);
  if (!set) sources.set(viewport, (set = new Set()));
  set.add(source);
  return () => set.delete(source);
}

const from = new Vector3();
const to = new Vector3();
let arrowSink: ObstacleSink | null = null;
let arrowCamera: Camera | null = null;

/** One visible object of a traversal: an arrow becomes a line labels avoid. */
function addArrow(o: Object3D): void {
  if (!(o instanceof Arrow) || !o.parent || !arrowSink || !arrowCamera) return;
  from.copy(o.from).applyMatrix4(o.parent.matrixWorld);
  to.copy(o.to).applyMatrix4(o.parent.matrixWorld);
  arrowSink.line(arrowCamera, from.x, from.y, from.z, to.x, to.y, to.z);
}

/**
 * Makes the visible arrows under `root`, seen by `camera` over the whole viewport, lines the labels
 * of `viewport` do not cross, at each layout where `drawn()` says the root was drawn; returns the removal.
 */
export function avoidArrows(viewport: HTMLElement, root: Object3D, camera: Camera, drawn: () => boolean): () => void {
  return addLabelObstacles(viewport, (sink) => {
    if (drawn()) arrowLines(sink, root, camera);
  });
}

/** Adds the visible arrows under `root`, seen by `camera`, to `sink` as lines. */
export function arrowLines(sink: ObstacleSink, root: Object3D, camera: Camera): void {
  arrowSink = sink;
  arrowCamera = camera;
  root.traverseVisible(addArrow);
  arrowSink = null;
  arrowCamera = null;
}

export class LabelLayer implements ObstacleSink {
  private readonly layer: HTMLElement;
  private readonly leaders: SVGSVGElement;
  private readonly labels = new Map<string, Entry>();
  /** Every label in creation order, and this layout's labels in the order they were given anchors. */
  private readonly all: Entry[] = [];
  private readonly order: Entry[] = [];
  /** This layout's labels that give way (makeOptional), placed after the others, and what they keep clear of. */
  private readonly optional: Entry[] = [];
  private readonly clearOf = createObstacles();
  private readonly view: Frame = { camera: null, w: 0, h: 0, left: 0, top: 0, edge: Infinity, bx0: 0, by0: 0, bx1: 0, by1: 0 };
  private readonly obstacles = createObstacles();
  private readonly focusBox = [0, 0, 0, 0];
  /** The controls' box when they float over the picture (the 4:3 frame), in the layer's px; else empty. */
  private readonly controlsBox = [0, 0, 0, 0];
  private readonly chromeBoxes = [this.focusBox, this.controlsBox];
  private focusButton: HTMLElement | null = null;
  private stamp = 1;
  /** The layer's size: the largest frame of this layout, and the last layout's. */
  width = 0;
  height = 0;
  private lastW = 0;
  private lastH = 0;

  constructor(private readonly viewport: HTMLElement) {
    this.layer = document.createElement('div');
    this.layer.className = 'scene-labels';
    this.layer.setAttribute('aria-hidden', 'true');
    this.leaders = document.createElementNS(SVG, 'svg');
    this.leaders.setAttribute('class', 'scene-leaders');
    this.layer.append(this.leaders);
    viewport.append(this.layer);
    layers.set(viewport, this);
  }

  /** Measures every label again at the next layout (a font arrived: their widths changed). */
  remeasure(): void {
    for (const e of this.all) e.stale = true;
  }

  /** Sets label `key`'s text and colour (created on first use). */
  set(key: string, text: string, color?: string): HTMLElement {
    let e = this.labels.get(key);
    if (!e) {
      const el = document.createElement('span');
      el.className = 'scene-label';
      el.dataset.label = key;
      this.layer.append(el);
      e = {
        el,
        text: '',
        hidden: false,
        inView: false,
        ux: 0,
        uy: 0,
        push: -1,
        stale: true,
        stamp: 0,
        leader: null,
        optional: false,
        crowded: false,
        ax: 0,
        ay: 0,
        px: 0,
        py: 0,
        w: 0,
        h: 0,
        bx0: 0,
        by0: 0,
        bx1: 0,
        by1: 0,
        active: false,
        choice: 0,
        x: 0,
        y: 0,
      };
      this.labels.set(key, e);
      this.all.push(e);
    }
    if (e.text !== text) {
      e.text = text;
      setRichText(e.el, text);
      e.stale = true;
    }
    if (color) e.el.style.color = textColor(color);
    return e.el;
  }

  /** Places label `key` at world point (x, y, z) seen by `camera` in a `w` × `h` viewport; hides it behind the camera. */
  place(key: string, x: number, y: number, z: number, camera: Camera, w: number, h: number): void {
    this.frame(camera, w, h).at(key, x, y, z);
  }

  /**
   * The camera and viewport that `at` projects through: `w` × `h` CSS px at (`left`, `top`) of the
   * layer (a sub-viewport), hiding labels that project beyond ±`edge` in normalized coordinates.
   */
  frame(camera: Camera, w: number, h: number, opts: FrameOptions = WHOLE): this {
    const v = this.view;
    v.camera = camera;
    v.w = w;
    v.h = h;
    v.left = opts.left ?? 0;
    v.top = opts.top ?? 0;
    v.edge = opts.edge ?? Infinity;
    this.clip(v.left, v.top, w, h);
    this.width = Math.max(this.width, v.left + w);
    this.height = Math.max(this.height, v.top + h);
    return this;
  }

  /** Places label `key` at world point (x, y, z) in the current frame; hides it behind the camera (or past the frame's edge). */
  at(key: string, x: number, y: number, z: number): void {
    const e = this.labels.get(key);
    const { camera, w, h, left, top, edge } = this.view;
    if (!e || !camera) return;
    p.set(x, y, z).project(camera);
    e.inView = p.z > -1 && p.z < 1 && Math.abs(p.x) < edge && Math.abs(p.y) < edge;
    const px = left + ((p.x + 1) / 2) * w;
    const py = top + ((1 - p.y) / 2) * h;
    this.anchor(e, px, py, 0, 0);
  }

  /**
   * Places label `key` for the point (ax, ay) in layer px: centred there nudged by (dx, dy), or, with
   * push ≥ 0, beyond it along (ux, uy) (px, y down) with its near edge `push` px from the nudged point.
   */
  atPixel(key: string, ax: number, ay: number, dx = 0, dy = 0, ux = 0, uy = 0, push = -1): void {
    const e = this.labels.get(key);
    if (!e) return;
    e.inView = true;
    this.anchor(e, ax, ay, dx, dy);
    const len = Math.hypot(ux, uy);
    e.push = len > 1e-12 ? push : -1;
    e.ux = len > 1e-12 ? ux / len : 0;
    e.uy = len > 1e-12 ? uy / len : 0;
  }

  /** Records a label's anchor, nudge and bounds, in the order given (its priority this layout). */
  private anchor(e: Entry, ax: number, ay: number, dx: number, dy: number): void {
    const v = this.view;
    e.ax = ax;
    e.ay = ay;
    e.px = ax + dx;
    e.py = ay + dy;
    e.push = -1;
    e.bx0 = v.bx0;
    e.by0 = v.by0;
    e.bx1 = v.bx1;
    e.by1 = v.by1;
    if (e.stamp !== this.stamp) this.order.push(e);
    e.stamp = this.stamp;
  }

  /** The preferred centre of a pushed label, now that its size is known. */
  private pushOut(e: Entry): void {
    if (e.push < 0) return;
    const hw = e.w / 2;
    const hh = e.h / 2;
    // Distance from the centre to the box's edge along (ux, uy), plus the push.
    const reach = Math.min(Math.abs(e.ux) > 1e-6 ? hw / Math.abs(e.ux) : Infinity, Math.abs(e.uy) > 1e-6 ? hh / Math.abs(e.uy) : Infinity);
    e.px += e.ux * (reach + e.push);
    e.py += e.uy * (reach + e.push);
    e.push = -1;
  }

  /** Makes label `key` give way: where the layout can place it only over another label, it is not shown. */
  makeOptional(key: string): void {
    const e = this.labels.get(key);
    if (e) e.optional = true;
  }

  /**
   * Places this layout's labels: the scene's own as if the optional ones were not there, then the
   * optional ones clear of those; an optional label that can only lie over another is not shown.
   */
  private placeAll(): void {
    const opt = this.optional;
    opt.length = 0;
    let n = 0;
    for (const e of this.order) {
      if (e.optional) opt.push(e);
      else this.order[n++] = e;
    }
    this.order.length = n;
    placeLabels(this.order, n, this.obstacles);
    if (opt.length) {
      const o = this.obstacles;
      const c = this.clearOf;
      for (let i = 0; i < o.rectCount * 4; i++) c.rects[i] = o.rects[i];
      for (let i = 0; i < o.segmentCount * 4; i++) c.segments[i] = o.segments[i];
      c.rectCount = o.rectCount;
      c.segmentCount = o.segmentCount;
      for (const e of this.order) {
        if (!e.active) continue;
        const i = c.rectCount++ * 4;
        c.rects[i] = e.x - e.w / 2;
        c.rects[i + 1] = e.y - e.h / 2;
        c.rects[i + 2] = e.x + e.w / 2;
        c.rects[i + 3] = e.y + e.h / 2;
      }
      placeLabels(opt, opt.length, c);
      for (const e of opt) {
        e.crowded = this.crowds(e);
        if (!e.crowded) continue;
        e.el.style.display = 'none';
        e.active = false;
      }
      for (const e of opt) this.order.push(e);
    }
  }

  /** Whether optional label `e`, as placed, covers a label shown before it: the scene's, or an optional one placed earlier. */
  private crowds(e: Entry): boolean {
    if (!e.active) return false;
    for (const o of this.order) if (o.active && this.covers(o, e)) return true;
    for (const o of this.optional) {
      if (o === e) break;
      if (o.active && this.covers(o, e)) return true;
    }
    return false;
  }

  private covers(a: Entry, b: Entry): boolean {
    return Math.abs(a.x - b.x) * 2 < a.w + b.w && Math.abs(a.y - b.y) * 2 < a.h + b.h;
  }

  /** Shows or hides label `key`. */
  show(key: string, on: boolean): void {
    const e = this.labels.get(key);
    if (!e || e.hidden === !on) return;
    e.hidden = !on;
    e.el.hidden = !on;
    if (on) e.stale = true;
  }

  /** Keeps the labels placed from now on in this frame inside the layer px rectangle (x, y, w, h) (frame() resets it to the frame). */
  clip(x: number, y: number, w: number, h: number): void {
    const v = this.view;
    v.bx0 = x;
    v.by0 = y;
    v.bx1 = x + w;
    v.by1 = y + h;
  }

  /** An obstacle rectangle (layer px, corners) no label may cover this frame. */
  box(x0: number, y0: number, x1: number, y1: number): void {
    const o = this.obstacles;
    const i = o.rectCount++ * 4;
    o.rects[i] = x0;
    o.rects[i + 1] = y0;
    o.rects[i + 2] = x1;
    o.rects[i + 3] = y1;
  }

  /** An obstacle line (layer px, ends) no label box may cross this frame. */
  segment(x0: number, y0: number, x1: number, y1: number): void {
    const o = this.obstacles;
    const i = o.segmentCount++ * 4;
    o.segments[i] = x0;
    o.segments[i + 1] = y0;
    o.segments[i + 2] = x1;
    o.segments[i + 3] = y1;
  }

  /** A drawn line from world point a to b in the current frame, as an obstacle (skipped if either end is behind the camera). */
  segmentAt(ax: number, ay: number, az: number, bx: number, by: number, bz: number): void {
    const { camera, w, h, left, top } = this.view;
    if (!camera) return;
    p.set(ax, ay, az).project(camera);
    q.set(bx, by, bz).project(camera);
    if (Math.abs(p.z) >= 1 || Math.abs(q.z) >= 1) return;
    this.segment(left + ((p.x + 1) / 2) * w, top + ((1 - p.y) / 2) * h, left + ((q.x + 1) / 2) * w, top + ((1 - q.y) / 2) * h);
  }

  line(camera: Camera, ax: number, ay: number, az: number, bx: number, by: number, bz: number): void {
    p.set(ax, ay, az).project(camera);
    q.set(bx, by, bz).project(camera);
    if (Math.abs(p.z) >= 1 || Math.abs(q.z) >= 1) return;
    const w = this.width;
    const h = this.height;
    this.segment(((p.x + 1) / 2) * w, ((1 - p.y) / 2) * h, ((q.x + 1) / 2) * w, ((1 - q.y) / 2) * h);
  }

  handle(camera: Camera, x: number, y: number, z: number, r: number): void {
    p.set(x, y, z).project(camera);
    if (Math.abs(p.z) >= 1) return;
    const cx = ((p.x + 1) / 2) * this.width;
    const cy = ((1 - p.y) / 2) * this.height;
    this.box(cx - r, cy - r, cx + r, cy + r);
  }

  /** Places every label of this frame clear of the others and of the obstacles, then starts the next frame. */
  layout(): void {
    const late = lateSources.get(this.viewport);
    if (late) for (const source of late) source(this);
    if (this.width === 0) {
      this.width = this.lastW; // no frame this time: the last one's size
      this.height = this.lastH;
    }
    const resized = this.width !== this.lastW || this.height !== this.lastH;
    this.lastW = this.width;
    this.lastH = this.height;
    for (const e of this.all) {
      if (e.stamp !== this.stamp) this.order.push(e); // not anchored this frame: stays where it was given
      e.active = !e.hidden && e.inView;
      if (e.el.style.display !== (e.inView ? '' : 'none')) e.el.style.display = e.inView ? '' : 'none';
      if (resized) {
        // A new size is a new figure: placed afresh, so the same size always shows the same placement.
        e.stale = true;
        e.choice = 0;
      }
    }
    this.measure(resized);
    for (const e of this.order) this.pushOut(e);
    this.addObstacles();
    this.placeAll();
    for (const e of this.order) this.draw(e);
    if (TEST_BUILD) this.showObstacles();
    this.order.length = 0;
    this.obstacles.rectCount = 0;
    this.obstacles.segmentCount = 0;
    this.width = 0;
    this.height = 0;
    this.stamp++;
  }

  /** Reads the sizes of labels whose text changed (all after a resize) and the focus button's box, in one batch. */
  private measure(resized: boolean): void {
    const button = this.focusButton?.isConnected ? this.focusButton : this.findFocusButton();
    if (button !== this.focusButton) {
      this.focusButton = button;
      resized = true;
    }
    if (resized) {
      this.readFocusBox();
      this.readControlsBox();
    }
    for (const e of this.all) {
      if (!e.stale || !e.active) continue;
      e.w = e.el.offsetWidth;
      e.h = e.el.offsetHeight;
      e.stale = e.w === 0 && e.text !== ''; // not laid out yet (a pre-warmed scene on a hidden slide): read again
    }
  }

  /** The focus button of this scene's panel (kit's neighbour in the deck), if there is one. */
  private findFocusButton(): HTMLElement | null {
    return this.viewport.closest('.slide-scene')?.querySelector<HTMLElement>(':scope > .scene-focus') ?? null;
  }

  /** The focus button's box in the layer's px (empty when hidden or absent). */
  private readFocusBox(): void {
    this.readBox(this.focusBox, this.focusButton);
  }

  /** The controls' box, if they float over the picture (closed, as the 4:3 frame opens a scene). */
  private readControlsBox(): void {
    const controls = this.viewport.closest('.scene-host')?.querySelector<HTMLElement>('.scene-controls') ?? null;
    this.readBox(this.controlsBox, controls && getComputedStyle(controls).position === 'absolute' ? controls : null);
  }

  /** `el`'s box in the layer's px, into `b` (empty when hidden or absent). */
  private readBox(b: number[], el: HTMLElement | null): void {
    b[0] = b[1] = b[2] = b[3] = 0;
    if (!el || !el.checkVisibility()) return;
    const r = el.getBoundingClientRect();
    const l = this.layer.getBoundingClientRect();
    const k = l.width > 0 ? this.layer.offsetWidth / l.width : 1;
    b[0] = (r.left - l.left) * k;
    b[1] = (r.top - l.top) * k;
    b[2] = (r.right - l.left) * k;
    b[3] = (r.bottom - l.top) * k;
  }

  /** The bounds, the focus button, floating controls and the registered sources' obstacles. */
  private addObstacles(): void {
    for (const b of this.chromeBoxes) if (b[2] > b[0]) this.box(b[0], b[1], b[2], b[3]);
    const set = sources.get(this.viewport);
    if (set) for (const source of set) source(this);
  }

  /** Moves a label to its chosen centre and draws (or hides) its leader line. */
  private draw(e: Entry): void {
    if (!e.active) {
      if (e.leader) e.leader.style.display = 'none';
      return;
    }
    e.el.style.transform = `translate(${e.x - e.w / 2}px, ${e.y - e.h / 2}px)`;
    // The leader runs from the anchor to the nearest point of the label's box.
    const nx = Math.min(Math.max(e.ax, e.x - e.w / 2), e.x + e.w / 2);
    const ny = Math.min(Math.max(e.ay, e.y - e.h / 2), e.y + e.h / 2);
    const far = e.choice !== 0 && Math.hypot(nx - e.ax, ny - e.ay) > LEADER_PX;
    if (!far) {
      if (e.leader) e.leader.style.display = 'none';
      return;
    }
    const line = e.leader ?? this.makeLeader(e);
    line.style.display = '';
    line.style.stroke = e.el.style.color || '';
    line.setAttribute('x1', String(e.ax));
    line.setAttribute('y1', String(e.ay));
    line.setAttribute('x2', String(nx));
    line.setAttribute('y2', String(ny));
  }

  /** Test builds: the boxes labels kept clear of this layout, as data-obstacles="x0 y0 x1 y1 …" on the layer. */
  private showObstacles(): void {
    const o = this.obstacles;
    this.layer.dataset.obstacles = o.rects
      .slice(0, o.rectCount * 4)
      .map((v) => Math.round(v))
      .join(' ');
  }

  /** A label's leader line, made once. */
  private makeLeader(e: Entry): SVGLineElement {
    const line = document.createElementNS(SVG, 'line');
    line.setAttribute('class', 'scene-leader');
    line.dataset.label = e.el.dataset.label;
    this.leaders.append(line);
    e.leader = line;
    return line;
  }

  dispose(): void {
    if (layers.get(this.viewport) === this) layers.delete(this.viewport);
    this.layer.remove();
    this.labels.clear();
    this.all.length = 0;
    this.order.length = 0;
  }
}
