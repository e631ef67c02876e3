// The scene runtime: one WebGLRenderer for the whole deck, lent to whichever scene is active.
// Its canvas moves into the active scene's viewport; frames are drawn only on request (render on
// demand) or while an animation or damping asks for more. Loaded lazily with the first scene.
// When the GPU context is lost, every mounted scene is released (its GPU objects are gone; freeing
// them now, while the context is lost, is silent) and built again from its last state when the
// context is restored; if it does not come back within CONTEXT_RETURN_MS, panels show the no-WebGL
// message (and are built again should it still return).
import { WebGLRenderer } from 'three';
import type { SceneId, SceneParams } from './catalog';
import { SCENES } from './catalog';
import { loadScene } from './registry';
import { throttlesPending } from './kit/throttle';
import { copyPanel } from './kit/panel-copy';
import type { SceneColors, SceneHandle, SceneHost, SceneModule } from './types';
import { tr } from '../i18n/text';

/** Subscribes to the deck's theme changes (ThemeController.onChange); returns the unsubscribe. */
export type OnThemeChange = (listener: () => void) => () => void;

/** Device pixels per CSS pixel are capped, and so is the canvas's pixel count (software GL). */
const MAX_PIXEL_RATIO = 2;
const MAX_PIXELS = 1_400_000;
/** How long a lost WebGL context may take to come back before panels say WebGL is unavailable. */
const CONTEXT_RETURN_MS = 3000;
/** How long a print copy waits at most for a throttled readout to be written. */
const READOUT_WAIT_MS = 1000;

export const NO_WEBGL_MESSAGE = tr(
  '이 장면은 WebGL 이 필요합니다. 이 브라우저에서는 WebGL 을 쓸 수 없어 장면 대신 이 안내가 보입니다. 슬라이드의 본문과 수식은 그대로 읽을 수 있습니다.',
  'This scene needs WebGL, which this browser cannot use, so this notice is shown instead. The slide’s text and formulas can still be read.',
);

/** A scene mounted in its host element. */
export class MountedScene implements SceneHost {
  readonly viewport: HTMLElement;
  readonly controls: HTMLElement;
  readonly readout: HTMLElement;
  readonly reducedMotion = matchMedia('(prefers-reduced-motion: reduce)').matches;
  handle: SceneHandle | null = null;
  dirty = true;
  drawn = false;
  private readonly animations = new Set<(dt: number) => boolean>();
  private readonly panel: HTMLElement;

  constructor(
    readonly id: SceneId,
    readonly element: HTMLElement,
    private readonly runtime: SceneRuntime,
    private readonly onState: (state: SceneParams) => void,
    private readonly module: SceneModule,
    /** The scene's state: the params it was mounted with, updated by every saveState. */
    private params: SceneParams,
  ) {
    this.viewport = document.createElement('div');
    this.viewport.className = 'scene-viewport';
    const panel = (this.panel = document.createElement('div'));
    panel.className = 'scene-panel';
    this.readout = document.createElement('div');
    this.readout.className = 'scene-readout';
    // It may scroll when formulas are tall: keyboard users must reach it too.
    this.readout.tabIndex = 0;
    this.readout.setAttribute('role', 'region');
    this.readout.setAttribute('aria-label', tr('실시간 수치와 수식', 'Live values and formulas'));
    this.controls = document.createElement('div');
    this.controls.className = 'scene-controls';
    panel.append(this.readout, this.controls);
  }

  /** Builds the scene (again) into its panel from its current state. */
  build(): void {
    delete this.element.dataset.fallback;
    this.element.replaceChildren(...printCopies(this.element), this.viewport, this.panel);
    this.handle = this.module.mount(this, this.params);
    this.dirty = true;
  }

  /** Frees the scene but keeps its state, for `build()` (the GPU context was lost). */
  release(): void {
    this.animations.clear();
    this.handle?.dispose();
    this.handle = null;
    this.drawn = false;
    delete this.element.dataset.ready;
    for (const el of [...this.viewport.children]) if (!(el instanceof HTMLCanvasElement)) el.remove();
    this.readout.replaceChildren();
    this.controls.replaceChildren();
  }

  colors(): SceneColors {
    const cs = getComputedStyle(this.element);
    const v = (name: string, fallback: string) => cs.getPropertyValue(name).trim() || fallback;
    return {
      background: v('--scene-bg', '#ffffff'),
      foreground: v('--scene-fg', '#1b1f24'),
      grid: v('--scene-grid', '#d0d7de'),
      muted: v('--scene-muted', '#6e7781'),
    };
  }

  requestRender(): void {
    this.dirty = true;
    this.runtime.wake(this);
  }

  animate(step: (dt: number) => boolean): () => void {
    this.animations.add(step);
    this.runtime.wake(this);
    return () => this.animations.delete(step);
  }

  saveState(state: SceneParams): void {
    this.params = { ...this.params, ...state };
    this.onState(state);
  }

  /** Advances running animations; true while any is still running. */
  step(dt: number): boolean {
    for (const a of this.animations) if (!a(dt)) this.animations.delete(a);
    return this.animations.size > 0;
  }

  dispose(): void {
    this.release();
    this.element.replaceChildren(...printCopies(this.element));
  }
}

export class SceneRuntime {
  private renderer: WebGLRenderer | null | undefined;
  private active: MountedScene | null = null;
  private readonly mounted = new Set<MountedScene>();
  private frame = 0;
  private last = 0;
  /** Set while the GPU context is lost; `gone` once it has not come back in time. */
  private lost = false;
  private gone = false;
  private lostTimer = 0;
  private readonly onContextLost = () => {
    this.lost = true;
    for (const m of this.mounted) m.release();
    window.clearTimeout(this.lostTimer);
    this.lostTimer = window.setTimeout(() => this.giveUp(), CONTEXT_RETURN_MS);
  };
  private readonly onContextRestored = () => {
    window.clearTimeout(this.lostTimer);
    this.lost = this.gone = false;
    for (const m of this.mounted) m.build();
    if (this.active) {
      this.active.viewport.prepend(this.renderer!.domElement);
      this.wake(this.active);
    }
  };
  private readonly resizeObserver = new ResizeObserver(() => this.active?.requestRender());
  private readonly onResize = () => this.active?.requestRender();
  private readonly onTheme = () => {
    for (const m of this.mounted) {
      m.handle?.onThemeChange?.();
      m.dirty = true;
    }
    if (this.active) this.wake(this.active);
  };

  private readonly offTheme: () => void;

  constructor(onThemeChange: OnThemeChange) {
    window.addEventListener('resize', this.onResize);
    this.offTheme = onThemeChange(this.onTheme);
  }

  /** The shared renderer, created on first use; null when WebGL is unavailable. */
  private getRenderer(): WebGLRenderer | null {
    if (this.renderer !== undefined) return this.renderer;
    this.renderer = createRenderer();
    // three.js's own listeners (added first) prevent the default, so the browser may restore it.
    this.renderer?.domElement.addEventListener('webglcontextlost', this.onContextLost);
    this.renderer?.domElement.addEventListener('webglcontextrestored', this.onContextRestored);
    return this.renderer;
  }

  /** The context did not come back: every panel says WebGL is unavailable (until it does). */
  private giveUp(): void {
    this.gone = true;
    for (const m of this.mounted) showFallback(m.element, NO_WEBGL_MESSAGE);
  }

  /** Mounts scene `id` into `element` (not drawn until activated). Null when it shows the fallback. */
  async mount(element: HTMLElement, id: SceneId, params: SceneParams, onState: (s: SceneParams) => void): Promise<MountedScene | null> {
    const renderer = this.getRenderer();
    if (!renderer || this.gone) {
      showFallback(element, NO_WEBGL_MESSAGE);
      return null;
    }
    const module = await loadScene(id);
    if (!module) {
      const { ko, en } = SCENES[id].title;
      showFallback(element, tr(`장면 "${ko}" 을(를) 불러오지 못했습니다.`, `The scene “${en}” could not be loaded.`));
      return null;
    }
    const m = new MountedScene(id, element, this, onState, module, params);
    this.mounted.add(m);
    if (this.gone) showFallback(element, NO_WEBGL_MESSAGE);
    else if (!this.lost) m.build(); // else built when the context is restored
    return m;
  }

  /** Gives the canvas to `m` and draws it. */
  activate(m: MountedScene): void {
    const renderer = this.renderer;
    if (!renderer || !this.mounted.has(m)) return;
    if (this.active && this.active !== m) this.resizeObserver.unobserve(this.active.viewport);
    this.active = m;
    m.viewport.prepend(renderer.domElement);
    this.resizeObserver.observe(m.viewport);
    m.requestRender();
  }

  /**
   * Pre-warms `m` (not active): draws it once, so its shaders are compiled before its slide is
   * entered. With a scene on screen it draws at that scene's size and redraws it in the same task;
   * with none it sizes the canvas (in no viewport, unseen) for `m`'s panel, so entering the slide
   * does not resize it. Either way the screen never shows the warm-up frame.
   */
  warm(m: MountedScene): void {
    const renderer = this.renderer;
    const a = this.active;
    if (!renderer || !m.handle || a === m || !this.mounted.has(m)) return;
    const size = a ? { width: a.viewport.clientWidth, height: a.viewport.clientHeight } : this.fit(m);
    if (!size || size.width < 2 || size.height < 2) return;
    m.handle.render(renderer, size.width, size.height);
    if (a) this.draw(a, false);
    else {
      // A canvas in no viewport is never composited, so nothing would send the warm-up to the GPU
      // (a software GL compiles its pipelines as it draws) before the slide is entered: a fence does.
      const gl = renderer.getContext() as WebGL2RenderingContext;
      const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
      gl.flush();
      if (sync) gl.deleteSync(sync);
    }
  }

  /** Takes the canvas back from `m`. */
  deactivate(m: MountedScene): void {
    if (this.active !== m) return;
    this.resizeObserver.unobserve(m.viewport);
    this.renderer?.domElement.remove();
    this.active = null;
  }

  /**
   * Draws `m` now and returns its frame as a PNG data URL; with `labels`, its labels (HTML over the
   * canvas) drawn in, so the picture is what the room sees (the presenter's preview).
   */
  snapshot(m: MountedScene, type: 'image/png' | 'image/jpeg' = 'image/png', labels = false): string | null {
    const renderer = this.renderer;
    if (!renderer || !m.handle) return null;
    if (this.active !== m) m.viewport.prepend(renderer.domElement);
    this.drawSettled(m);
    const url = labels ? withLabels(renderer.domElement, m.viewport, type) : renderer.domElement.toDataURL(type, 0.85);
    if (this.active !== m) renderer.domElement.remove();
    if (this.active) this.active.viewport.prepend(renderer.domElement);
    return url;
  }

  /**
   * Draws `m` now and returns a static copy of its panel (./kit/panel-copy), for print and the
   * presenter's preview: the picture at the viewport's size, the labels, charts and readout as they
   * are, once its readout is written (readouts are throttled). `classes`: the host's classes the
   * scene added, for the copy to keep once the scene is unmounted (or elsewhere). Null when it cannot draw.
   */
  async panelCopy(
    m: MountedScene,
    classes: readonly string[] = [],
    type: 'image/png' | 'image/jpeg' = 'image/png',
  ): Promise<HTMLElement | null> {
    for (let waited = 0; throttlesPending() && waited < READOUT_WAIT_MS; waited += 20) await new Promise((r) => setTimeout(r, 20));
    const picture = this.snapshot(m, type);
    return picture ? copyPanel(m.element, m.viewport, picture, classes) : null;
  }

  unmount(m: MountedScene): void {
    if (this.active === m) this.deactivate(m);
    this.mounted.delete(m);
    m.dispose();
  }

  /** Schedules a frame if `m` is the active scene. */
  wake(m: MountedScene): void {
    if (m === this.active && !this.frame) {
      this.frame = requestAnimationFrame(this.tick);
    }
  }

  private readonly tick = (now: number) => {
    this.frame = 0;
    const m = this.active;
    if (!m) return;
    const dt = this.last ? Math.min(0.1, Math.max(0, (now - this.last) / 1000)) : 1 / 60;
    const animating = m.step(dt);
    let more = animating;
    if (m.dirty || animating) {
      m.dirty = false;
      more = this.draw(m) || animating;
    }
    this.last = more ? now : 0;
    if (more && !this.frame) this.frame = requestAnimationFrame(this.tick);
  };

  /** Listeners of drawn frames (an array: walked every frame without allocating). */
  private readonly drawnListeners: ((m: MountedScene) => void)[] = [];

  /** Calls `fn(m)` after each frame the active scene draws (not for snapshots or warm-ups); returns the unsubscribe. */
  onDrawn(fn: (m: MountedScene) => void): () => void {
    this.drawnListeners.push(fn);
    return () => {
      const i = this.drawnListeners.indexOf(fn);
      if (i >= 0) this.drawnListeners.splice(i, 1);
    };
  }

  /**
   * Draws `m` until its viewport keeps its size: a scene may change its panel's layout as it draws
   * (a chart fitted to its room), and a picture must be of the size it settled at. A few tries at most.
   */
  private drawSettled(m: MountedScene): void {
    const canvas = this.renderer?.domElement;
    for (let i = 0; i < 3 && canvas; i++) {
      this.draw(m, false);
      if (canvas.style.width === `${m.viewport.clientWidth}px` && canvas.style.height === `${m.viewport.clientHeight}px`) return;
    }
  }

  /** Sizes the canvas to `m`'s viewport and draws one frame; true if more are wanted. */
  private draw(m: MountedScene, notify = true): boolean {
    const renderer = this.renderer;
    const size = m.handle && this.fit(m);
    if (!renderer || !m.handle || !size) return false;
    const more = m.handle.render(renderer, size.width, size.height) === true;
    if (!m.drawn) {
      m.drawn = true;
      m.element.dataset.ready = 'true';
    }
    if (notify) for (let i = 0; i < this.drawnListeners.length; i++) this.drawnListeners[i](m);
    return more;
  }

  /** Sizes the canvas to `m`'s viewport in device pixels; its CSS size, or null when it has none. */
  private fit(m: MountedScene): { width: number; height: number } | null {
    const renderer = this.renderer;
    const cssW = m.viewport.clientWidth;
    const cssH = m.viewport.clientHeight;
    if (!renderer || cssW < 2 || cssH < 2) return null;
    const rect = m.viewport.getBoundingClientRect();
    const zoom = rect.width > 0 ? rect.width / cssW : 1; // the slide's CSS scale
    let ratio = Math.min(MAX_PIXEL_RATIO, window.devicePixelRatio || 1) * zoom;
    ratio = Math.min(ratio, Math.sqrt(MAX_PIXELS / (cssW * cssH)));
    // Whole device pixels across: a canvas a fraction of a pixel short of its box (a layout width of
    // 615.99 px) is stretched to it, and every line of the drawing blurs and pales.
    ratio = (Math.round(cssW * ratio) + 1e-3) / cssW;
    if (renderer.getPixelRatio() !== ratio) renderer.setPixelRatio(ratio);
    const size = renderer.domElement;
    if (size.width !== Math.floor(cssW * ratio) || size.height !== Math.floor(cssH * ratio) || size.style.width !== `${cssW}px`) {
      renderer.setSize(cssW, cssH, true);
    }
    renderer.setScissorTest(false);
    renderer.setViewport(0, 0, cssW, cssH);
    return { width: cssW, height: cssH };
  }

  /** True once nothing is left to draw: no frame scheduled (animations and damping done) and no readout waiting. */
  settled(): boolean {
    return !this.frame && !throttlesPending();
  }

  /** three.js's resource counters, for the memory tests and the benchmark. */
  stats(): { geometries: number; textures: number; programs: number; calls: number; mounted: number } {
    const info = this.renderer?.info;
    return {
      geometries: info?.memory.geometries ?? 0,
      textures: info?.memory.textures ?? 0,
      programs: info?.programs?.length ?? 0,
      calls: info?.render.calls ?? 0,
      mounted: this.mounted.size,
    };
  }

  destroy(): void {
    for (const m of [...this.mounted]) this.unmount(m);
    if (this.frame) cancelAnimationFrame(this.frame);
    window.clearTimeout(this.lostTimer);
    this.renderer?.domElement.removeEventListener('webglcontextlost', this.onContextLost);
    this.renderer?.domElement.removeEventListener('webglcontextrestored', this.onContextRestored);
    this.resizeObserver.disconnect();
    window.removeEventListener('resize', this.onResize);
    this.offTheme();
    this.drawnListeners.length = 0;
    this.renderer?.dispose();
    this.renderer = undefined;
  }
}

/** The print copy in `element` (./kit/panel-copy): a scene mounted or unmounted there leaves it, for the print layout. */
function printCopies(element: HTMLElement): Element[] {
  return Array.from(element.querySelectorAll(':scope > .print-copy'));
}

/** Replaces the panel's content with a message (no WebGL, or a scene that failed to load). */
function showFallback(element: HTMLElement, message: string): void {
  const p = document.createElement('p');
  p.className = 'scene-fallback-message';
  p.setAttribute('role', 'status');
  p.textContent = message;
  element.replaceChildren(p);
  element.dataset.fallback = 'true';
}

/** Asks for WebGL2 ourselves first, so a browser without it gets a message, not an exception. */
function createRenderer(): WebGLRenderer | null {
  const attrs: WebGLContextAttributes = {
    alpha: false,
    antialias: false,
    depth: true,
    stencil: false,
    powerPreference: 'high-performance',
  };
  let canvas = document.createElement('canvas');
  let gl = canvas.getContext('webgl2', attrs);
  if (!gl) return null;
  // Software GL (SwiftShader, llvmpipe) cannot afford MSAA; a real GPU gets antialiasing.
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER) ?? '');
  if (!/swiftshader|llvmpipe|software/i.test(name)) {
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    canvas = document.createElement('canvas');
    gl = canvas.getContext('webgl2', { ...attrs, antialias: true });
    if (!gl) return null;
  }
  canvas.className = 'scene-canvas';
  canvas.setAttribute('aria-hidden', 'true');
  const renderer = new WebGLRenderer({ canvas, context: gl });
  renderer.setClearColor(0xffffff, 1);
  return renderer;
}

/** The canvas's frame with the viewport's visible labels drawn over it, in their font and colour, on a halo of the background. */
function withLabels(canvas: HTMLCanvasElement, viewport: HTMLElement, type: string): string {
  const out = document.createElement('canvas');
  out.width = canvas.width;
  out.height = canvas.height;
  const g = out.getContext('2d');
  if (!g) return canvas.toDataURL(type, 0.85);
  g.drawImage(canvas, 0, 0);
  const v = viewport.getBoundingClientRect();
  const sx = canvas.width / (v.width || 1);
  const sy = canvas.height / (v.height || 1);
  const background = getComputedStyle(viewport).getPropertyValue('--scene-bg').trim() || '#ffffff';
  g.textBaseline = 'middle';
  g.lineJoin = 'round';
  for (const el of Array.from(viewport.querySelectorAll<HTMLElement>('.scene-label'))) {
    if (!el.checkVisibility() || !el.textContent) continue;
    const r = el.getBoundingClientRect();
    const cs = getComputedStyle(el);
    g.font = `${cs.fontWeight} ${parseFloat(cs.fontSize) * sy}px ${cs.fontFamily}`;
    const x = (r.left - v.left) * sx;
    const y = (r.top - v.top + r.height / 2) * sy;
    g.lineWidth = 4 * sy;
    g.strokeStyle = background;
    g.strokeText(el.textContent, x, y);
    g.fillStyle = cs.color;
    g.fillText(el.textContent, x, y);
  }
  return out.toDataURL(type, 0.85);
}
