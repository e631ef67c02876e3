// HTML labels over the viewport, placed at projected 3D points: crisp text in any theme, no
// textures to dispose. Positions are updated in render() without allocating.
import { Vector3, type Camera } from 'three';

const p = new Vector3();

export class LabelLayer {
  private readonly layer: HTMLElement;
  private readonly labels = new Map<string, HTMLElement>();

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
    if (el.textContent !== text) el.textContent = text;
    if (color) el.style.color = color;
    return el;
  }

  /** Places label `key` at world point (x, y, z) seen by `camera` in a `w` × `h` viewport; hides it behind the camera. */
  place(key: string, x: number, y: number, z: number, camera: Camera, w: number, h: number): void {
    const el = this.labels.get(key);
    if (!el) return;
    p.set(x, y, z).project(camera);
    const visible = p.z > -1 && p.z < 1;
    el.style.display = visible ? '' : 'none';
    if (visible) el.style.transform = `translate(${((p.x + 1) / 2) * w}px, ${((1 - p.y) / 2) * h}px) translate(-50%, -50%)`;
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
