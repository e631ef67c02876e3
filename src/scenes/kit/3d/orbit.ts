// OrbitControls for 3D scenes: damping, bounded zoom, a reset view. Attached to the viewport
// (the shared canvas moves between scenes), and it asks for frames only while moving. The figure's
// arrow keys orbit it too, and + − zoom (kit/figure-keys.ts).
import type { PerspectiveCamera } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import type { SceneHost } from '../../types';
import { figureKeysOf } from '../figure-keys';
import { FINE_TURN_DEG, TURN_DEG, ZOOM } from '../keys';

export interface Orbit {
  readonly controls: OrbitControls;
  /** Call in render(); true while damping still moves the camera. */
  update(): boolean;
  /** Back to the initial view. */
  reset(): void;
  dispose(): void;
}

export function createOrbit(camera: PerspectiveCamera, host: SceneHost, opts: { minDistance?: number; maxDistance?: number } = {}): Orbit {
  const controls = new OrbitControls(camera, host.viewport);
  controls.enableDamping = !host.reducedMotion;
  controls.dampingFactor = 0.12;
  controls.minDistance = opts.minDistance ?? 2;
  controls.maxDistance = opts.maxDistance ?? 60;
  controls.saveState();
  const onChange = () => host.requestRender();
  controls.addEventListener('change', onChange);
  // As three.js's own keys do: the camera goes the arrow's way round its target (→: to its right, ↑: up).
  const offKeys = figureKeysOf(host.viewport)?.setOrbit({
    zooms: controls.enableZoom,
    turn: (dx, dy, fine) => {
      const a = ((fine ? FINE_TURN_DEG : TURN_DEG) * Math.PI) / 180;
      if (dx) controls.rotateLeft(-dx * a);
      if (dy) controls.rotateUp(dy * a);
    },
    zoom: (dir) => (dir > 0 ? controls.dollyIn(ZOOM) : controls.dollyOut(ZOOM)),
  });
  return {
    controls,
    update: () => controls.update(),
    reset: () => {
      controls.reset();
      host.requestRender();
    },
    dispose: () => {
      offKeys?.();
      controls.removeEventListener('change', onChange);
      controls.dispose();
    },
  };
}
