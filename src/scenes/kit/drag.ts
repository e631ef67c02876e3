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
// - Keyboard users need slider equivalents: this helper is pointer-only by design.
import { Plane, Ray, Raycaster, Sphere, Vector2, Vector3, type Camera, type Object3D } from 'three';
import type { Orbit } from './orbit';
import type { SceneHost } from '../types';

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
}

export interface Drag {
  /** Index of the handle being dragged, or -1. */
  readonly active: number;
  dispose(): void;
}

export function createDrag(host: SceneHost, opts: DragOptions): Drag {
  const el = host.viewport;
  const raycaster = new Raycaster();
  const ndc = new Vector2();
  const hit = new Vector3();
  const out = new Vector3();
  const offset = new Vector3();
  const tmp = new Vector3();
  const plane = new Plane();
  const ray = new Ray();
  const sphere = new Sphere();
  let active = -1;
  let pointerId = -1;
  let surface: DragSurface | null = null;
  let orbitWasEnabled = true;
  const pickRadius = opts.pickRadius ?? 18;
  const handles = () => (typeof opts.handles === 'function' ? opts.handles() : opts.handles);

  const setRay = (e: PointerEvent): boolean => {
    const r = el.getBoundingClientRect();
    if (r.width < 1 || r.height < 1) return false;
    ndc.set(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(ndc, opts.camera);
    ray.copy(raycaster.ray);
    return true;
  };

  const visibleInWorld = (o: Object3D): boolean => {
    for (let p: Object3D | null = o; p; p = p.parent) if (!p.visible) return false;
    return true;
  };

  /** Index of the handle under the pointer (and its world hit point in `hit`), or -1. */
  const pick = (e: PointerEvent): number => {
    if (!setRay(e)) return -1;
    const list = handles();
    let best = -1;
    let bestDist = Infinity;
    list.forEach((h, i) => {
      if (!visibleInWorld(h)) return;
      const hits = raycaster.intersectObject(h, true);
      if (hits.length && hits[0].distance < bestDist) {
        bestDist = hits[0].distance;
        best = i;
        hit.copy(hits[0].point);
      }
    });
    if (best >= 0) return best;
    // Screen-space fallback around each handle's origin.
    const r = el.getBoundingClientRect();
    const scale = r.width / Math.max(1, el.clientWidth); // the slide's CSS zoom
    let bestPx = pickRadius * scale;
    list.forEach((h, i) => {
      if (!visibleInWorld(h)) return;
      h.getWorldPosition(tmp);
      const wx = tmp.x,
        wy = tmp.y,
        wz = tmp.z;
      tmp.project(opts.camera);
      if (tmp.z < -1 || tmp.z > 1) return;
      const px = r.left + ((tmp.x + 1) / 2) * r.width;
      const py = r.top + ((1 - tmp.y) / 2) * r.height;
      const d = Math.hypot(px - e.clientX, py - e.clientY);
      if (d < bestPx) {
        bestPx = d;
        best = i;
        hit.set(wx, wy, wz);
      }
    });
    return best;
  };

  /** The pointer's point on the current surface, in `out`; false if there is none (ray ∥ plane). */
  const project = (e: PointerEvent): boolean => {
    if (!surface || !setRay(e)) return false;
    if (surface.kind === 'sphere') {
      const { center, radius } = surface;
      sphere.set(center, radius);
      if (ray.intersectSphere(sphere, out)) return true;
      // Missed: nearest point of the sphere to the ray (on its rim as seen from the camera).
      ray.closestPointToPoint(center, out);
      out.sub(center);
      const len = out.length();
      if (len < 1e-12) return false;
      out.multiplyScalar(radius / len).add(center);
      return true;
    }
    if (!ray.intersectPlane(plane, out)) return false;
    out.add(offset);
    return true;
  };

  const onDown = (e: PointerEvent) => {
    if (active >= 0 || (e.pointerType === 'mouse' && e.button !== 0)) return;
    const i = pick(e);
    if (i < 0) return;
    e.stopPropagation();
    e.preventDefault();
    active = i;
    pointerId = e.pointerId;
    surface = opts.surface(i, hit);
    if (surface.kind === 'plane') {
      const n = surface.normal === 'camera' ? opts.camera.getWorldDirection(tmp) : tmp.copy(surface.normal).normalize();
      plane.setFromNormalAndCoplanarPoint(n, surface.point ?? hit);
      // Keep the distance between the grabbed point and the handle's origin.
      handles()[i].getWorldPosition(offset);
      if (ray.intersectPlane(plane, out)) offset.sub(out);
      else offset.set(0, 0, 0);
      if (surface.point) offset.set(0, 0, 0);
    }
    if (opts.orbit) {
      orbitWasEnabled = opts.orbit.controls.enabled;
      opts.orbit.controls.enabled = false;
    }
    try {
      el.setPointerCapture(e.pointerId);
    } catch {
      /* synthetic events have no capturable pointer */
    }
    el.style.cursor = 'grabbing';
    if (project(e)) {
      opts.onStart?.(i, out);
      opts.onDrag(i, out);
    } else opts.onStart?.(i, hit);
  };

  const onMove = (e: PointerEvent) => {
    if (active < 0) {
      // Hover feedback for mouse users.
      if (e.pointerType === 'mouse' && e.buttons === 0) el.style.cursor = pick(e) >= 0 ? 'pointer' : '';
      return;
    }
    if (e.pointerId !== pointerId) return;
    e.stopPropagation();
    if (project(e)) opts.onDrag(active, out);
  };

  const end = (e: PointerEvent) => {
    if (active < 0 || e.pointerId !== pointerId) return;
    const i = active;
    active = -1;
    pointerId = -1;
    surface = null;
    if (el.hasPointerCapture?.(e.pointerId)) el.releasePointerCapture(e.pointerId);
    if (opts.orbit) opts.orbit.controls.enabled = orbitWasEnabled;
    el.style.cursor = '';
    opts.onEnd?.(i);
  };

  el.addEventListener('pointerdown', onDown, { capture: true });
  el.addEventListener('pointermove', onMove, { capture: true });
  el.addEventListener('pointerup', end, { capture: true });
  el.addEventListener('pointercancel', end, { capture: true });

  return {
    get active() {
      return active;
    },
    dispose() {
      el.removeEventListener('pointerdown', onDown, { capture: true });
      el.removeEventListener('pointermove', onMove, { capture: true });
      el.removeEventListener('pointerup', end, { capture: true });
      el.removeEventListener('pointercancel', end, { capture: true });
      if (active >= 0 && opts.orbit) opts.orbit.controls.enabled = orbitWasEnabled;
      el.style.cursor = '';
      active = -1;
    },
  };
}

/**
 * `fn` at most once per `ms`, always with a trailing call, so the last state is shown: for
 * readouts (KaTeX re-layout) updated from drag callbacks or animations while the geometry follows
 * every frame. The first call runs at once. `cancel()` drops a pending call (call it in dispose).
 */
export function throttleTrailing(fn: () => void, ms = 80): { (): void; cancel(): void } {
  let last = -Infinity;
  let timer = 0;
  const run = () => {
    timer = 0;
    last = performance.now();
    fn();
  };
  const call = () => {
    const wait = ms - (performance.now() - last);
    if (wait <= 0) {
      if (timer) window.clearTimeout(timer);
      run();
    } else if (!timer) timer = window.setTimeout(run, wait);
  };
  call.cancel = () => {
    if (timer) window.clearTimeout(timer);
    timer = 0;
  };
  return call;
}
