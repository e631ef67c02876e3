// A 3D stage shared by the 3D scenes: y-up world, a ground grid, world axes (x red, y green,
// z blue), cheap lighting (Lambert-friendly), a perspective camera with OrbitControls.
import { AmbientLight, Color, DirectionalLight, GridHelper, Group, PerspectiveCamera, Scene, type WebGLRenderer } from 'three';
import { Arrow } from '../arrow';
import { AXIS_COLORS } from '../constants';
import { disposeObject } from '../dispose';
import { createOrbit, type Orbit } from './orbit';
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
      if (camera.aspect !== aspect || camera.fov !== fov) {
        camera.aspect = aspect;
        camera.fov = fov;
        camera.updateProjectionMatrix();
      }
      const moving = orbit.update();
      renderer.render(scene, camera);
      return moving;
    },
    applyTheme,
    reset: () => orbit.reset(),
    dispose() {
      orbit.dispose();
      if (grid) disposeObject(grid);
      disposeObject(root);
      scene.clear();
    },
  };
}
