// A 3D stage shared by the 3D scenes: y-up world, a ground grid, world axes (x red, y green,
// z blue), cheap lighting (Lambert-friendly), a perspective camera with OrbitControls, and
// framing: `keepInView(points)` backs the camera off when what is drawn would leave the frame.
import { AmbientLight, Color, DirectionalLight, GridHelper, Group, PerspectiveCamera, Scene, Vector3, type WebGLRenderer } from 'three';
import { Arrow } from '../arrow';
import { AXIS_COLORS } from '../constants';
import { disposeObject } from '../dispose';
import { avoidArrows } from '../labels';
import { createOrbit, type Orbit } from './orbit';
import { fitDistance } from './fit';
import type { SceneHost } from '../../types';

export interface Stage3D {
  readonly scene: Scene;
  readonly camera: PerspectiveCamera;
  readonly orbit: Orbit;
  /** Objects added here are disposed with the stage. */
  readonly root: Group;
  /** Draws the stage; returns true while the camera is still damping. */
  render(renderer: WebGLRenderer, width: number, height: number): boolean;
  /** Re-reads the theme's colours. */
  applyTheme(): void;
  /** Back to the initial view (the Reset button calls it on an owned stage). */
  reset(): void;
  /**
   * Keeps `points` in the frame (call again after they change; they are read at the next render):
   * the camera backs off along its view direction when they would leave it, and comes back, never
   * nearer than the first view, when they shrink again — unless the user has zoomed since.
   */
  keepInView(points: readonly Vector3[]): void;
  dispose(): void;
}

export interface Stage3DOptions {
  /** Camera position (looking at `target`). */
  readonly eye?: readonly [number, number, number];
  readonly target?: readonly [number, number, number];
  /** Ground grid size (0 hides it) and world-axes length (0 hides them). */
  readonly grid?: number;
  readonly axes?: number;
  readonly minDistance?: number;
  readonly maxDistance?: number;
  /** Narrow panels (phones) widen the vertical field of view so this many degrees across stay in view (45°–80° vertical). */
  readonly minHorizontalFov?: number;
}

const BASE_FOV = 45;
/** Points kept in view stay inside this fraction of the frame's half-width and half-height. */
const FRAME_MARGIN = 0.92;

/** The camera's distance from the orbit's target, managed by `keepInView` (see Stage3D). */
class Framing {
  private points: readonly Vector3[] = [];
  private dirty = false;
  private readonly home: number;
  /** The distance framing set last; the user has zoomed when the camera is elsewhere. */
  private auto: number;

  constructor(
    private readonly camera: PerspectiveCamera,
    private readonly orbit: Orbit,
  ) {
    this.home = this.distance();
    this.auto = this.home;
  }

  private distance(): number {
    return this.camera.position.distanceTo(this.orbit.controls.target);
  }

  keep(points: readonly Vector3[]): void {
    this.points = points;
    this.dirty = true;
  }

  /** The camera is back at its first view (Reset). */
  reset(): void {
    this.auto = this.home;
    this.dirty = this.points.length > 0;
  }

  /** Before a frame: moves the camera if the points (or the frame's shape) changed since the last fit. */
  apply(resized: boolean): void {
    if (!(this.dirty || resized) || this.points.length === 0) return;
    this.dirty = false;
    const { camera, orbit } = this;
    const target = orbit.controls.target;
    const now = this.distance();
    const zoomed = Math.abs(now - this.auto) > 1e-4 * this.auto;
    const need = fitDistance(this.points, target, camera, FRAME_MARGIN);
    const want = Math.min(orbit.controls.maxDistance, Math.max(zoomed ? now : this.home, need));
    if (Math.abs(want - now) <= 1e-4 * now) return;
    camera.position.sub(target).setLength(want).add(target);
    this.auto = want;
  }
}

export function createStage3D(host: SceneHost, opts: Stage3DOptions = {}): Stage3D {
  const scene = new Scene();
  const camera = new PerspectiveCamera(BASE_FOV, 1, 0.1, 500);
  const [ex, ey, ez] = opts.eye ?? [6, 5, 8];
  const [tx, ty, tz] = opts.target ?? [0, 0, 0];
  camera.position.set(ex, ey, ez);
  camera.lookAt(tx, ty, tz);
  const root = new Group();
  scene.add(root);
  scene.add(new AmbientLight(0xffffff, 1.6));
  const sun = new DirectionalLight(0xffffff, 1.8);
  sun.position.set(4, 10, 6);
  scene.add(sun);

  const gridSize = opts.grid ?? 10;
  let grid: GridHelper | null = null;
  const makeGrid = () => {
    if (grid) disposeObject(grid);
    grid = null;
    if (!gridSize) return;
    const c = host.colors();
    grid = new GridHelper(gridSize, gridSize, c.muted, c.grid);
    scene.add(grid);
  };
  const axesLen = opts.axes ?? 2.5;
  if (axesLen) {
    AXIS_COLORS.forEach((color, i) => {
      const a = new Arrow(color, 0.03, 0.18);
      a.setXYZ(0, 0, 0, i === 0 ? axesLen : 0, i === 1 ? axesLen : 0, i === 2 ? axesLen : 0);
      root.add(a);
    });
  }
  const orbit = createOrbit(camera, host, { minDistance: opts.minDistance, maxDistance: opts.maxDistance });
  orbit.controls.target.set(tx, ty, tz);
  orbit.controls.update();
  orbit.controls.saveState();
  const framing = new Framing(camera, orbit);
  // The arrows drawn by render() are lines the scene's labels keep off (kit/labels.ts).
  let drawn = false;
  const unobstacles = avoidArrows(host.viewport, root, camera, () => {
    const was = drawn;
    drawn = false;
    return was;
  });

  const applyTheme = () => {
    scene.background = new Color(host.colors().background);
    makeGrid();
  };
  applyTheme();

  return {
    scene,
    camera,
    orbit,
    root,
    render(renderer, width, height) {
      const aspect = width / height;
      const hfov = opts.minHorizontalFov;
      const fov = hfov
        ? Math.min(80, Math.max(BASE_FOV, (2 * Math.atan(Math.tan((hfov * Math.PI) / 360) / aspect) * 180) / Math.PI))
        : BASE_FOV;
      const resized = camera.aspect !== aspect || camera.fov !== fov;
      if (resized) {
        camera.aspect = aspect;
        camera.fov = fov;
        camera.updateProjectionMatrix();
      }
      framing.apply(resized);
      const moving = orbit.update();
      renderer.render(scene, camera);
      drawn = true;
      return moving;
    },
    applyTheme,
    reset() {
      orbit.reset();
      framing.reset();
    },
    keepInView: (points) => framing.keep(points),
    dispose() {
      unobstacles();
      orbit.dispose();
      if (grid) disposeObject(grid);
      disposeObject(root);
      scene.clear();
    },
  };
}
