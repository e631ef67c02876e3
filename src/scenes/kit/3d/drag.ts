// Direct manipulation for 3D scenes: press on a handle, drag it on a plane or on a sphere.
//
//   const drag = createDrag(host, {
//     camera: stage.camera,
//     orbit: stage.orbit,                       // disabled while a handle is dragged
//     handles: () => [tipA, tipB],              // meshes/groups to pick (read on every press)
//     surface: (i) => ({ kind: 'sphere', center: ORIGIN, radius: 1 }),
//     onDrag: (i, p) => { state.v[i] = [p.x, p.y, p.z]; update(); },
//   });
//   … drag.dispose() in the scene's dispose().
//
// - Picking: a raycast against the handles (children included); if that misses, the handle whose
//   world position projects within `pickRadius` CSS px of the pointer (fingers are wide, tips thin).
// - Surfaces: `sphere` (the ray's hit on the sphere; off the silhouette, the nearest point of the
//   sphere's rim, so dragging never stalls), `plane` through `point` (default: the grab point) with
//   a fixed `normal` or `normal: 'camera'` (facing the viewer). On a plane the grab offset is kept,
//   so the handle does not jump to the pointer; on a sphere the point is the surface point itself.
// - The press is taken in the capture phase, so OrbitControls (on the same viewport) never sees a
//   press that lands on a handle; a press elsewhere orbits as usual. Pointer capture keeps the drag
//   alive outside the viewport. Touch works the same (the viewport has touch-action: none).
// - The Vector3 passed to callbacks is a scratch object: copy it if you keep it.
// - The keyboard moves the same handles (kit/figure-keys.ts; `names` are what it calls them): an
//   arrow press is a drag of its own (onStart, onDrag, onEnd). A sphere handle goes one angle step
//   along the sphere towards the camera's right or up (kit/keys.ts stepOnSphere), a plane handle
//   one `keyStep` in its plane along the camera's right or up as seen on the plane.
import { Plane, Ray, Raycaster, Sphere, Vector2, Vector3, type Camera, type Object3D } from 'three';
import type { Orbit } from './orbit';
import { addLabelObstacles, type ObstacleSink } from '../labels';
import { figureKeysOf, type HandleSet, type HandleValue } from '../figure-keys';
import { fmt } from '../format';
import { arrowAmount, FINE_FACTOR, FINE_TURN_DEG, MOVE_STEP_3D, stepOnPlane, stepOnSphere, TURN_DEG } from '../keys';

/** Half the size of the box around a handle that labels keep clear of, CSS px. */
const HANDLE_PX = 12;
import type { SceneHost } from '../../types';
import { tr } from '../../../i18n/text';

export type DragSurface =
  | { readonly kind: 'sphere'; readonly center: Vector3; readonly radius: number }
  | { readonly kind: 'plane'; readonly normal: Vector3 | 'camera'; readonly point?: Vector3 };

export interface DragOptions {
  readonly camera: Camera;
  /** The pickable handles, in a fixed order (the callbacks get the index). Invisible ones are skipped. */
  readonly handles: readonly Object3D[] | (() => readonly Object3D[]);
  /** The surface handle `index` moves on; `grab` is the world point that was pressed. */
  readonly surface: (index: number, grab: Vector3) => DragSurface;
  readonly onDrag: (index: number, point: Vector3) => void;
  readonly onStart?: (index: number, point: Vector3) => void;
  readonly onEnd?: (index: number) => void;
  /** Disabled while dragging, so the camera does not orbit along. */
  readonly orbit?: Orbit;
  /** Screen-space pick tolerance around each handle's world position, CSS px (default 18). */
  readonly pickRadius?: number;
  /** The handles' names for the keyboard and screen readers, in the slide's words ("벡터 v₁ 의 끝"), by index. */
  readonly names?: readonly string[];
  /** Handle i's value for screen readers (default: its position). */
  readonly value?: (index: number) => HandleValue;
  /** How far an arrow press moves a plane handle, world units (default MOVE_STEP_3D; Shift: a fifth). */
  readonly keyStep?: number;
}

export interface Drag {
  /** Index of the handle being dragged, or -1. */
  readonly active: number;
  dispose(): void;
}

/** Dragging handles on spheres or planes in a 3D viewport (see the header). */
export class Drag3D implements Drag {
  private readonly el: HTMLElement;
  private readonly raycaster = new Raycaster();
  private readonly ndc = new Vector2();
  private readonly hit = new Vector3();
  private readonly out = new Vector3();
  private readonly offset = new Vector3();
  private readonly tmp = new Vector3();
  private readonly plane = new Plane();
  private readonly ray = new Ray();
  private readonly sphere = new Sphere();
  private activeIndex = -1;
  private pointerId = -1;
  private surface: DragSurface | null = null;
  private orbitWasEnabled = true;
  private readonly unobstacles: () => void;
  private readonly offKeys: (() => void) | null;
  /** The camera's right, up and forward for a key move. */
  private readonly right = new Vector3();
  private readonly up = new Vector3();
  private readonly forward = new Vector3();
  private readonly dir = new Vector3();

  constructor(
    host: SceneHost,
    private readonly opts: DragOptions,
  ) {
    this.el = host.viewport;
    this.el.addEventListener('pointerdown', this.onDown, { capture: true });
    this.el.addEventListener('pointermove', this.onMove, { capture: true });
    this.el.addEventListener('pointerup', this.end, { capture: true });
    this.el.addEventListener('pointercancel', this.end, { capture: true });
    this.unobstacles = addLabelObstacles(this.el, this.handleObstacles);
    this.offKeys = figureKeysOf(this.el)?.add(this.keySet()) ?? null;
  }

  /** The handles as the keyboard sees them (kit/figure-keys.ts). */
  private keySet(): HandleSet {
    const { tmp } = this;
    return {
      count: this.handles().length,
      place: (i, w, h, out) => {
        const handle = this.handles()[i];
        if (!handle || !handle.parent || !visibleInWorld(handle)) return false;
        handle.getWorldPosition(tmp).project(this.opts.camera);
        if (tmp.z < -1 || tmp.z > 1) return false;
        out[0] = ((tmp.x + 1) / 2) * w;
        out[1] = ((1 - tmp.y) / 2) * h;
        return out[0] >= 0 && out[0] <= w && out[1] >= 0 && out[1] <= h;
      },
      name: (i) => this.opts.names?.[i] ?? tr(`손잡이 ${i + 1}`, `Handle ${i + 1}`),
      value: (i) => {
        if (this.opts.value) return this.opts.value(i);
        const p = this.handles()[i].getWorldPosition(tmp);
        return { now: p.x, text: `(${fmt(p.x, 2)}, ${fmt(p.y, 2)}, ${fmt(p.z, 2)})` };
      },
      key: (i, dx, dy, fine) => this.keyMove(i, dx, dy, fine),
    };
  }

  /** One arrow press on handle i: a drag of its own, from where it is to one step along its surface. */
  private keyMove(i: number, dx: number, dy: number, fine: boolean): void {
    if (this.activeIndex >= 0) return; // the pointer has it
    const { opts, hit, out, right, up, forward, dir } = this;
    const camera = opts.camera;
    this.handles()[i].getWorldPosition(hit);
    camera.updateMatrixWorld();
    camera.matrixWorld.extractBasis(right, up, forward);
    forward.negate(); // the camera looks down its −z
    dir.copy(right).multiplyScalar(dx).addScaledVector(up, dy);
    const surface = opts.surface(i, hit);
    if (surface.kind === 'sphere') {
      const angle = ((fine ? FINE_TURN_DEG : TURN_DEG) * Math.PI) / 180;
      stepOnSphere(hit, surface.center, surface.radius, dir, forward, angle, out, this.tmp);
    } else {
      const n = surface.normal === 'camera' ? this.offset.copy(forward) : this.offset.copy(surface.normal).normalize();
      forward.multiplyScalar(arrowAmount(dx, dy)); // edge-on, ↑ and → go away from the viewer
      stepOnPlane(hit, n, dir, forward, (opts.keyStep ?? MOVE_STEP_3D) * (fine ? FINE_FACTOR : 1), out);
    }
    opts.onStart?.(i, out);
    opts.onDrag(i, out);
    opts.onEnd?.(i);
  }

  /** The visible handles as boxes the scene's labels keep clear of. */
  private readonly handleObstacles = (sink: ObstacleSink): void => {
    const list = this.handles();
    for (let i = 0; i < list.length; i++) {
      const h = list[i];
      if (!visibleInWorld(h) || !h.parent) continue;
      h.getWorldPosition(this.tmp);
      sink.handle(this.opts.camera, this.tmp.x, this.tmp.y, this.tmp.z, HANDLE_PX);
    }
  };

  get active(): number {
    return this.activeIndex;
  }

  private handles(): readonly Object3D[] {
    return typeof this.opts.handles === 'function' ? this.opts.handles() : this.opts.handles;
  }

  private setRay(e: PointerEvent): boolean {
    const r = this.el.getBoundingClientRect();
    if (r.width < 1 || r.height < 1) return false;
    this.ndc.set(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
    this.raycaster.setFromCamera(this.ndc, this.opts.camera);
    this.ray.copy(this.raycaster.ray);
    return true;
  }

  /** Index of the handle under the pointer (and its world hit point in `hit`), or -1. */
  private pick(e: PointerEvent): number {
    if (!this.setRay(e)) return -1;
    const list = this.handles();
    let best = -1;
    let bestDist = Infinity;
    list.forEach((h, i) => {
      if (!visibleInWorld(h)) return;
      const hits = this.raycaster.intersectObject(h, true);
      if (hits.length && hits[0].distance < bestDist) {
        bestDist = hits[0].distance;
        best = i;
        this.hit.copy(hits[0].point);
      }
    });
    return best >= 0 ? best : this.pickNear(e, list);
  }

  /** Screen-space fallback: the handle whose origin projects within pickRadius of the pointer. */
  private pickNear(e: PointerEvent, list: readonly Object3D[]): number {
    const { tmp } = this;
    const r = this.el.getBoundingClientRect();
    const scale = r.width / Math.max(1, this.el.clientWidth); // the slide's CSS zoom
    let best = -1;
    let bestPx = (this.opts.pickRadius ?? 18) * scale;
    list.forEach((h, i) => {
      if (!visibleInWorld(h)) return;
      h.getWorldPosition(tmp);
      const wx = tmp.x;
      const wy = tmp.y;
      const wz = tmp.z;
      tmp.project(this.opts.camera);
      if (tmp.z < -1 || tmp.z > 1) return;
      const d = Math.hypot(r.left + ((tmp.x + 1) / 2) * r.width - e.clientX, r.top + ((1 - tmp.y) / 2) * r.height - e.clientY);
      if (d < bestPx) {
        bestPx = d;
        best = i;
        this.hit.set(wx, wy, wz);
      }
    });
    return best;
  }

  /** The pointer's point on the current surface, in `out`; false if there is none (ray ∥ plane). */
  private project(e: PointerEvent): boolean {
    const { surface, ray, out } = this;
    if (!surface || !this.setRay(e)) return false;
    if (surface.kind === 'sphere') {
      const { center, radius } = surface;
      this.sphere.set(center, radius);
      if (ray.intersectSphere(this.sphere, out)) return true;
      // Missed: nearest point of the sphere to the ray (on its rim as seen from the camera).
      ray.closestPointToPoint(center, out);
      out.sub(center);
      const len = out.length();
      if (len < 1e-12) return false;
      out.multiplyScalar(radius / len).add(center);
      return true;
    }
    if (!ray.intersectPlane(this.plane, out)) return false;
    out.add(this.offset);
    return true;
  }

  /** Sets up the plane of a plane surface for handle i (keeping the grab offset). */
  private grabPlane(i: number, surface: Extract<DragSurface, { kind: 'plane' }>): void {
    const { tmp, offset } = this;
    const n = surface.normal === 'camera' ? this.opts.camera.getWorldDirection(tmp) : tmp.copy(surface.normal).normalize();
    this.plane.setFromNormalAndCoplanarPoint(n, surface.point ?? this.hit);
    // Keep the distance between the grabbed point and the handle's origin.
    this.handles()[i].getWorldPosition(offset);
    if (this.ray.intersectPlane(this.plane, this.out)) offset.sub(this.out);
    else offset.set(0, 0, 0);
    if (surface.point) offset.set(0, 0, 0);
  }

  private readonly onDown = (e: PointerEvent) => {
    const { opts } = this;
    if (this.activeIndex >= 0 || (e.pointerType === 'mouse' && e.button !== 0)) return;
    const i = this.pick(e);
    if (i < 0) return;
    e.stopPropagation();
    e.preventDefault();
    this.activeIndex = i;
    this.pointerId = e.pointerId;
    this.surface = opts.surface(i, this.hit);
    if (this.surface.kind === 'plane') this.grabPlane(i, this.surface);
    if (opts.orbit) {
      this.orbitWasEnabled = opts.orbit.controls.enabled;
      opts.orbit.controls.enabled = false;
    }
    try {
      this.el.setPointerCapture(e.pointerId);
    } catch {
      /* synthetic events have no capturable pointer */
    }
    this.el.style.cursor = 'grabbing';
    if (this.project(e)) {
      opts.onStart?.(i, this.out);
      opts.onDrag(i, this.out);
    } else opts.onStart?.(i, this.hit);
  };

  private readonly onMove = (e: PointerEvent) => {
    if (this.activeIndex < 0) {
      // Hover feedback for mouse users.
      if (e.pointerType === 'mouse' && e.buttons === 0) this.el.style.cursor = this.pick(e) >= 0 ? 'pointer' : '';
      return;
    }
    if (e.pointerId !== this.pointerId) return;
    e.stopPropagation();
    if (this.project(e)) this.opts.onDrag(this.activeIndex, this.out);
  };

  private readonly end = (e: PointerEvent) => {
    if (this.activeIndex < 0 || e.pointerId !== this.pointerId) return;
    const i = this.activeIndex;
    this.activeIndex = -1;
    this.pointerId = -1;
    this.surface = null;
    if (this.el.hasPointerCapture?.(e.pointerId)) this.el.releasePointerCapture(e.pointerId);
    if (this.opts.orbit) this.opts.orbit.controls.enabled = this.orbitWasEnabled;
    this.el.style.cursor = '';
    this.opts.onEnd?.(i);
  };

  dispose(): void {
    this.offKeys?.();
    this.unobstacles();
    this.el.removeEventListener('pointerdown', this.onDown, { capture: true });
    this.el.removeEventListener('pointermove', this.onMove, { capture: true });
    this.el.removeEventListener('pointerup', this.end, { capture: true });
    this.el.removeEventListener('pointercancel', this.end, { capture: true });
    if (this.activeIndex >= 0 && this.opts.orbit) this.opts.orbit.controls.enabled = this.orbitWasEnabled;
    this.el.style.cursor = '';
    this.activeIndex = -1;
  }
}

/** True when `o` and all its parents are visible. */
function visibleInWorld(o: Object3D): boolean {
  for (let p: Object3D | null = o; p; p = p.parent) if (!p.visible) return false;
  return true;
}

/** A Drag3D on `host.viewport` (the class's constructor, as a function). */
export const createDrag = (host: SceneHost, opts: DragOptions): Drag3D => new Drag3D(host, opts);
