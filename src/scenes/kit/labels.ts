// HTML labels over the viewport, placed at projected 3D points: crisp text in any theme, no
// textures to dispose. Positions are updated in render() without allocating:
//
//   labels.frame(stage.camera, w, h);          // once per frame (or per sub-viewport)
//   labels.at('p', x, y, z);                   // then each label at its world point
import { setRichText } from './rich-text';
import { Vector3, type Camera } from 'three';

const p = new Vector3();

/** Where `at` projects to: a camera and a w × h CSS px viewport whose top left is (left, top). */
interface Frame {
  camera: Camera | null;
  w: number;
  h: number;
  left: number;
  top: number;
  /** Labels whose point projects outside ±edge (normalized device coordinates) are hidden. */
  edge: number;
}

export class LabelLayer {
  private readonly layer: HTMLElement;
  private readonly labels = new Map<string, HTMLElement>();
  private readonly view: Frame = { camera: null, w: 0, h: 0, left: 0, top: 0, edge: Infinity };

  constructor(viewport: HTMLElement) {
    this.layer = document.createElement('div');
    this.layer.className = 'scene-labels';
    this.layer.setAttribute('aria-hidden', 'true');
    viewport.append(this.layer);
  }

  /** Sets label `key`'s text and colour (created on first use). */
  set(key: string, text: string, color?: string): HTMLElement {
    let el = this.labels.get(key);
    if (!el) {
      el = document.createElement('span');
      el.className = 'scene-label';
      this.layer.append(el);
      this.labels.set(key, el);
    }
    setRichText(el, text);
    if (color) el.style.color = color;
    return el;
  }

  /** Places label `key` at world point (x, y, z) seen by `camera` in a `w` × `h` viewport; hides it behind the camera. */
  place(key: string, x: number, y: number, z: number, camera: Camera, w: number, h: number): void {
    this.frame(camera, w, h).at(key, x, y, z);
  }

  /**
   * The camera and viewport that `at` projects through: `w` × `h` CSS px at (`left`, `top`) of the
   * layer (a sub-viewport), hiding labels that project beyond ±`edge` in normalized coordinates.
   */
  frame(camera: Camera, w: number, h: number, opts: { left?: number; top?: number; edge?: number } = {}): this {
    const v = this.view;
    v.camera = camera;
    v.w = w;
    v.h = h;
    v.left = opts.left ?? 0;
    v.top = opts.top ?? 0;
    v.edge = opts.edge ?? Infinity;
    return this;
  }

  /** Places label `key` at world point (x, y, z) in the current frame; hides it behind the camera (or past the frame's edge). */
  at(key: string, x: number, y: number, z: number): void {
    const el = this.labels.get(key);
    const { camera, w, h, left, top, edge } = this.view;
    if (!el || !camera) return;
    p.set(x, y, z).project(camera);
    const visible = p.z > -1 && p.z < 1 && Math.abs(p.x) < edge && Math.abs(p.y) < edge;
    el.style.display = visible ? '' : 'none';
    if (visible) el.style.transform = `translate(${left + ((p.x + 1) / 2) * w}px, ${top + ((1 - p.y) / 2) * h}px) translate(-50%, -50%)`;
  }

  /** Shows or hides label `key`. */
  show(key: string, on: boolean): void {
    const el = this.labels.get(key);
    if (el) el.hidden = !on;
  }

  dispose(): void {
    this.layer.remove();
    this.labels.clear();
  }
}
