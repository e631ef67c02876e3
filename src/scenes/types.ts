// The contract between the scene runtime and a scene module `src/scenes/<id>.ts`.
//
// A scene module exports `mount(host, params)`. It builds its three.js objects, its lil-gui and
// its readouts inside `host`, and returns a handle whose `render` draws one frame with the deck's
// one shared WebGLRenderer and whose `dispose` frees everything it created. The runtime decides
// when frames are drawn: only after `requestRender()` (render on demand), or while an `animate`
// step or `render` itself asks for more.
import type { WebGLRenderer } from 'three';
import type { SceneParams } from './catalog';

export interface SceneColors {
  /** Panel background and the ink drawn on it, from the deck's theme (CSS variables). */
  readonly background: string;
  readonly foreground: string;
  readonly grid: string;
  readonly muted: string;
}

export interface SceneHost {
  /** The `[data-scene]` element. */
  readonly element: HTMLElement;
  /** The drawing area: the shared canvas sits here while the scene is active. Pointer listeners and OrbitControls attach here. */
  readonly viewport: HTMLElement;
  /** Container for the scene's lil-gui (inside the panel, never over the slide text). */
  readonly controls: HTMLElement;
  /** Container for live numbers and formulas. */
  readonly readout: HTMLElement;
  /** True when the user prefers reduced motion: play buttons should jump, not spin. */
  readonly reducedMotion: boolean;
  /** The theme's colours now (read again in `onThemeChange`). */
  colors(): SceneColors;
  /** Asks for one frame (coalesced into the next animation frame). Call after every state change. */
  requestRender(): void;
  /** Calls `step(dtSeconds)` every frame until it returns false or the returned stop() is called. */
  animate(step: (dt: number) => boolean): () => void;
  /** Keeps the scene's state in the URL (`#/N?key=value`), so a link reproduces it. */
  saveState(state: SceneParams): void;
}

export interface SceneHandle {
  /** Draws one frame; `width`/`height` are the viewport's CSS pixels. Return true to ask for another frame (damping). */
  render(renderer: WebGLRenderer, width: number, height: number): boolean | void;
  /** The theme changed: update colours (the runtime then requests a frame). */
  onThemeChange?(): void;
  /** Frees every geometry, material, texture, control and listener the scene created. */
  dispose(): void;
}

export type MountScene = (host: SceneHost, params: SceneParams) => SceneHandle;

export interface SceneModule {
  readonly mount: MountScene;
}
