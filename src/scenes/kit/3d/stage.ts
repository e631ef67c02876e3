// A 3D stage shared by the 3D scenes: y-up world, a ground grid, world axes (x red, y green,
// z blue), cheap lighting (Lambert-friendly), a perspective camera with OrbitControls, and
// framing: `keepInView(points)` backs the camera off when what is drawn would leave the frame.
import {
  AmbientLight,
  Box3,
  Color,
  DirectionalLight,
  GridHelper,
  Group,
  Matrix4,
  Mesh,
  PerspectiveCamera,
  Ray,
  Scene,
  Vector3,
  type Object3D,
  type WebGLRenderer,
} from 'three';
import { Arrow } from '../arrow';
import { AXIS_COLORS } from '../constants';
import { ContrastInks } from '../contrast';
import { disposeObject } from '../dispose';
import { LabelLayer, addLateLabels, avoidArrows, labelLayerOf } from '../labels';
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

const tip = new Vector3();
const local = new Ray();
const toTip = new Ray();
const inverse = new Matrix4();
const hit = new Vector3();
const BOX = new Box3();

/**
 * The letters of the axes drawn under a stage's root (its world axes, a Mover's own: each Arrow with
 * a `letter`) at their tips, in their text shades: colour is not the only cue. They are the last
 * labels placed (kit/labels.ts addLateLabels), giving way to the scene's own; a letter whose tip a
 * box hides (a mesh with `userData.hidesLetters`, its geometry's bounds) is not shown; a scene
 * without a label layer gets one.
 */
class AxisLetters {
  private width = 0;
  private height = 0;
  private layer: LabelLayer | null = null;
  private own: LabelLayer | null = null;
  /** The lettered arrows met so far; each one's label is `__axis<index>`, shown while it is drawn. */
  private readonly arrows: Arrow[] = [];
  private readonly keys: string[] = [];
  private readonly seen: boolean[] = [];
  private readonly shown: boolean[] = [];
  private readonly off: () => void;
  /** The boxes that hide letters behind them, gathered at each layout. */
  private readonly hiders: Mesh[] = [];
  private readonly gather = (o: Object3D) => {
    if (o.userData.hidesLetters && o instanceof Mesh) this.hiders.push(o);
  };
  private readonly visit = (o: Object3D) => {
    if (!(o instanceof Arrow) || !o.letter || !o.parent || !this.layer) return;
    let i = this.arrows.indexOf(o);
    if (i < 0) {
      i = this.arrows.push(o) - 1;
      this.keys.push(`__axis${i}`);
      this.seen.push(false);
      this.shown.push(false);
      // On a plate of the background: a tip often lies over a box, its shadow or the grid.
      this.layer.set(this.keys[i], o.letter, AXIS_COLORS['xyz'.indexOf(o.letter[0])]).classList.add('scene-axis-letter');
      this.layer.makeOptional(this.keys[i]);
    }
    tip.copy(o.to).applyMatrix4(o.parent.matrixWorld);
    if (this.hidden(tip)) return;
    this.layer.at(this.keys[i], tip.x, tip.y, tip.z);
    this.seen[i] = true;
  };

  constructor(
    private readonly host: SceneHost,
    private readonly root: Object3D,
    private readonly camera: PerspectiveCamera,
  ) {
    this.off = addLateLabels(host.viewport, (layer) => this.place(layer));
  }

  /** Whether a box lies between the camera and world point `p`. */
  private hidden(p: Vector3): boolean {
    toTip.origin.copy(this.camera.position);
    toTip.direction.subVectors(p, this.camera.position);
    const far = toTip.direction.length();
    toTip.direction.divideScalar(far || 1);
    for (const m of this.hiders) {
      m.geometry.computeBoundingBox();
      BOX.copy(m.geometry.boundingBox!);
      local.copy(toTip).applyMatrix4(inverse.copy(m.matrixWorld).invert());
      // The distance along the ray in the box's space, back in world units.
      if (local.intersectBox(BOX, hit) && hit.applyMatrix4(m.matrixWorld).distanceTo(toTip.origin) < far - 1e-3) return true;
    }
    return false;
  }

  /** The stage drew a frame of this size (a scene with no labels of its own gets a layer now). */
  drawn(width: number, height: number): void {
    this.width = width;
    this.height = height;
    if (!labelLayerOf(this.host.viewport)) this.own = new LabelLayer(this.host.viewport);
  }

  private place(layer: LabelLayer): void {
    if (!this.width) return;
    if (layer !== this.layer) {
      // Another layer (the scene made its own): its labels are made again.
      this.layer = layer;
      this.arrows.length = this.keys.length = this.seen.length = this.shown.length = 0;
    }
    layer.frame(this.camera, this.width, this.height);
    this.seen.fill(false);
    this.hiders.length = 0;
    this.root.traverseVisible(this.gather);
    this.root.traverseVisible(this.visit);
    for (let i = 0; i < this.keys.length; i++) {
      if (this.seen[i] === this.shown[i]) continue;
      layer.show(this.keys[i], this.seen[i]);
      this.shown[i] = this.seen[i];
    }
  }

  dispose(): void {
    this.off();
    this.own?.dispose();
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
      a.letter = 'xyz'[i];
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

  // More contrast asked for: the palette's colours in their strong shades, set before each draw.
  const inks = new ContrastInks(host.viewport);
  if (inks.on) scene.onBeforeRender = () => inks.apply(scene);

  const letters = new AxisLetters(host, root, camera);

  const applyTheme = () => {
    scene.background = new Color(host.colors().background);
    makeGrid();
    inks.refresh();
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
      letters.drawn(width, height);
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
      letters.dispose();
      orbit.dispose();
      if (grid) disposeObject(grid);
      disposeObject(root);
      scene.clear();
    },
  };
}
