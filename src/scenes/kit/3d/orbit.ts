// OrbitControls for 3D scenes: damping, bounded zoom, a reset view. Attached to the viewport
// (the shared canvas moves between scenes), and it asks for frames only while moving.
import type { PerspectiveCamera } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import type { SceneHost } from '../../types';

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
  return {
    controls,
    update: () => controls.update(),
    reset: () => {
      controls.reset();
      host.requestRender();
    },
    dispose: () => {
      controls.removeEventListener('change', onChange);
      controls.dispose();
    },
  };
}
