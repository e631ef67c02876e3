// The scene skeleton. Every scene is `defineScene(id, build)`; the skeleton does what all scenes
// have in common, so a scene's folder holds only what it draws and what it says:
//
//   export const mount: MountScene = defineScene('homogeneous', (kit) => {
//     const stage = kit.own(createStage3D(kit.host, { … }));   // freed with the scene
//     stage.root.add(point, arrow);                              // the stage frees what is under root
//     kit.controls('angle', 'translate');                        // sliders from the catalog's table
//     return {
//       update() { … },                                          // state → objects, after every change
//       readout() { … },                                         // state → numbers (throttled)
//       render: (renderer, w, h) => stage.render(renderer, w, h),
//     };
//   });
//
// - State: `kit.state` has one entry per catalog parameter (the slide's values, then the URL's);
//   `kit.initial` is what Reset goes back to.
// - Every change — a control, a drag, a play frame — ends in `kit.changed()`: update() at once,
//   readout() and the controls' display throttled (kit/throttle.ts), the state saved to the URL
//   (not during play), one frame requested, and describe()'s text announced to screen readers
//   (kit/description.ts: at most once a second, not during play).
// - Ownership: `kit.own(x)` frees x (dispose() or destroy(), or x itself if a function) when the
//   scene is disposed, last in first out. Owned things with `applyTheme()` or `reset()` are also
//   called on a theme change and by the Reset button (stages re-read colours, orbits go home).
// - The tail is the skeleton's: render, onThemeChange and dispose of the SceneHandle.
import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import type { WebGLRenderer } from 'three';
import { SCENES, onStep, type ParamSpec, type SceneId, type SceneParams, type SceneState } from '../catalog';
import type { MountScene, SceneHandle, SceneHost } from '../types';
import { FigureKeys } from './figure-keys';
import { addReset, createGui, refreshGui } from './gui';
import { layoutLabels, remeasureLabels } from './labels';
import { playFor } from './play';
import { throttle } from './throttle';
import { SceneDescription } from './description';
import { say, tr } from '../../i18n/text';

/** Something the scene owns: freed on dispose, told about theme changes and Reset if it cares. */
export type Owned = { dispose(): void } | { destroy(): void } | (() => void);
interface Hooks {
  applyTheme?(): void;
  reset?(): void;
}

/** What a scene's build function returns: its own steps of the lifecycle. */
export interface SceneParts {
  /** State → drawn objects; runs after every change. */
  update(): void;
  /** State → the readout's numbers; throttled while the state changes every frame. */
  readout?(): void;
  /**
   * State → what a student sees, in words (Korean, one or two sentences, the readout's numbers
   * with the scene's DIGITS): the panel's description for screen readers (kit/description.ts),
   * read after readout(). Build it in the scene's describe.ts, a pure function of state and model.
   */
  describe?(): string;
  /** Draws one frame (w × h CSS px); true asks for another (camera damping). */
  render(renderer: WebGLRenderer, w: number, h: number): boolean | void;
  /** The theme changed (after owned stages re-read their colours): recolour labels and the like. */
  theme?(): void;
  /** Reset pressed (after the state is back to `initial`): reset what is not state. */
  reset?(): void;
}

/** One step of a play button: p runs 0 → 1 over `seconds`; `end` runs when it stops (at 1 or early). */
export interface Animation {
  readonly seconds: number;
  frame(p: number): void;
  end?(): void;
}

export type ParamKey<Id extends SceneId> = keyof SceneState<Id> & string;

export interface SceneKit<Id extends SceneId> {
  readonly id: Id;
  readonly host: SceneHost;
  /** The live state, one entry per catalog parameter. */
  readonly state: SceneState<Id>;
  /** The state Reset returns to (the slide's values, then the URL's). */
  readonly initial: Readonly<SceneState<Id>>;
  /** The scene's lil-gui, in the panel (kit/gui.ts). */
  readonly gui: GUI;
  /** Frees `x` with the scene (and calls its applyTheme/reset hooks); returns it. */
  own<T extends Owned>(x: T): T;
  /**
   * Adds the control of parameter `key` from the catalog (one slider per component for a vec3),
   * into `parent` (default: the scene's gui); `before` runs first on each change (e.g. stop play).
   */
  control<K extends ParamKey<Id>>(key: K, opts?: { parent?: GUI; before?: () => void }): Controller[];
  /** Adds the controls of `keys`, in order. */
  controls(...keys: ParamKey<Id>[]): void;
  /** The controllers built for `key` so far (kit/views.ts shows and hides them). */
  controllersOf(key: string): readonly Controller[];
  /** The state changed: update now, readout soon, save to the URL (unless `save` is false), draw. */
  changed(save?: boolean): void;
  /** Adds a play button: pressing runs the animation `start()` returns (null: nothing to play); pressing again stops it. */
  playButton(name: string, start: () => Animation | null): Controller;
  /** True while a play button's animation runs. */
  readonly playing: boolean;
  /** Stops the running animation (its end() runs). */
  stop(): void;
}

/** The usual play button's name; while playing, any play button reads STOP. */
export const PLAY = tr('▶ 재생', '▶ Play');
const STOP = tr('■ 정지', '■ Stop');

/** A deep copy of a value: vec3 entries are arrays, point lists arrays of arrays. */
const copyValue = (v: unknown): unknown => (Array.isArray(v) ? v.map(copyValue) : v);

/** A deep copy of a state. */
function copyState<S extends object>(s: S): S {
  const out: Record<string, unknown> = {};
  for (const [k, v] of Object.entries(s)) out[k] = copyValue(v);
  return out as S;
}

/** Copies `from` into `to`, vec3 entries in place: their sliders are bound to those arrays. */
function assignState<S extends object>(to: S, from: Readonly<S>): void {
  const t = to as Record<string, unknown>;
  for (const [k, v] of Object.entries(from)) {
    const cur = t[k];
    if (Array.isArray(v) && Array.isArray(cur)) cur.splice(0, cur.length, ...(v as unknown[]));
    else t[k] = Array.isArray(v) ? [...(v as unknown[])] : v;
  }
}

/** Builds the lil-gui controls of one catalog parameter into `gui`. */
function addParamControls(gui: GUI, state: Record<string, unknown>, key: string, spec: ParamSpec, onChange: () => void): Controller[] {
  switch (spec.type) {
    case 'number':
    case 'integer':
      return [gui.add(state, key, spec.min, spec.max, spec.step).name(say(spec.label)).onChange(onChange)];
    case 'boolean':
    case 'text':
      return [gui.add(state, key).name(say(spec.label)).onChange(onChange)];
    case 'enum': {
      const options = Object.fromEntries(spec.values.map((v) => [spec.labels[v] ? say(spec.labels[v]) : v, v]));
      return [gui.add(state, key, options).name(say(spec.label)).onChange(onChange)];
    }
    case 'points':
      return []; // edited in the scene, by its drag handles (and its own keyboard controls)
    case 'vec3': {
      const v = state[key] as number[];
      return [0, 1, 2].map((i) =>
        gui
          .add(v as unknown as Record<string, number>, String(i), spec.min[i], spec.max[i], spec.step)
          .name(say(spec.labels[i]))
          .onChange(onChange),
      );
    }
  }
}

/** Frees one owned thing. */
function free(x: Owned): void {
  if (typeof x === 'function') x();
  else if ('dispose' in x) x.dispose();
  else x.destroy();
}

/** One mounted scene: the kit its build function uses and the handle the runtime drives. */
class Skeleton<Id extends SceneId> implements SceneKit<Id>, SceneHandle {
  readonly state: SceneState<Id>;
  readonly initial: Readonly<SceneState<Id>>;
  readonly gui: GUI;
  /** The figure's keyboard: its Tab stop, the orbit's and the handles' keys (kit/figure-keys.ts). */
  private readonly keys: FigureKeys;
  private readonly specs: Record<string, ParamSpec>;
  private readonly owned: Owned[] = [];
  private readonly built = new Map<string, Controller[]>();
  private parts: SceneParts | null = null;
  private stopPlay: (() => void) | null = null;
  /** True from a play's first frame to its end (stopPlay is set only once playFor has returned). */
  private animating = false;
  private description: SceneDescription | null = null;
  private disposed = false;
  private readonly readoutSoon = throttle(() => {
    this.parts?.readout?.();
    this.description?.refresh();
    refreshGui(this.gui);
  });

  constructor(
    readonly id: Id,
    readonly host: SceneHost,
    params: SceneParams,
    build: (kit: SceneKit<Id>) => SceneParts,
  ) {
    this.specs = SCENES[id].params;
    this.initial = copyState(params) as SceneState<Id>;
    this.state = copyState(this.initial);
    this.gui = createGui(host);
    this.keys = new FigureKeys(host.viewport, host.element, say(SCENES[id].title)); // before build: its stage and draggers join it
    this.parts = build(this);
    addReset(this.gui, () => this.reset());
    document.fonts.addEventListener('loadingdone', this.onFonts);
    this.parts.update();
    this.parts.readout?.();
    const describe = this.parts.describe?.bind(this.parts);
    if (describe) this.description = new SceneDescription(host, describe);
  }

  own<T extends Owned>(x: T): T {
    this.owned.push(x);
    return x;
  }

  control<K extends ParamKey<Id>>(key: K, opts: { parent?: GUI; before?: () => void } = {}): Controller[] {
    const onChange = () => {
      opts.before?.();
      this.changed();
    };
    const made = addParamControls(opts.parent ?? this.gui, this.state as Record<string, unknown>, key, this.specs[key], onChange);
    this.built.set(key, [...(this.built.get(key) ?? []), ...made]);
    return made;
  }

  controllersOf(key: string): readonly Controller[] {
    return this.built.get(key) ?? [];
  }

  controls(...keys: ParamKey<Id>[]): void {
    for (const k of keys) this.control(k);
  }

  changed(save = true): void {
    if (this.disposed || !this.parts) return;
    this.parts.update();
    this.readoutSoon();
    if (!this.animating) this.description?.changed();
    if (save) this.host.saveState(this.state as SceneParams);
    this.host.requestRender();
  }

  playButton(name: string, start: () => Animation | null): Controller {
    const btn = this.gui.add({ play: () => this.togglePlay(btn, name, start) }, 'play').name(name);
    return btn;
  }

  private togglePlay(btn: Controller, name: string, start: () => Animation | null): void {
    if (this.stopPlay) return this.stop();
    const a = start();
    if (!a) return;
    btn.name(STOP);
    this.animating = true;
    this.description?.hold();
    const before = copyState(this.state);
    const frame = (p: number) => {
      a.frame(p);
      this.changed(false);
    };
    const stop = playFor(this.host, Math.max(0.05, a.seconds), frame, () => {
      this.animating = false;
      this.stopPlay = null;
      btn.name(name);
      a.end?.();
      this.snapPlayed(before);
      this.changed();
    });
    // With reduced motion the play has ended already: nothing is left to stop.
    if (this.animating) this.stopPlay = stop;
  }

  /** Numbers a play moved end at their slider's step (stopped midway, t is 0.43, not 0.42773422222232654). */
  private snapPlayed(before: Readonly<SceneState<Id>>): void {
    const state = this.state as Record<string, unknown>;
    for (const [k, spec] of Object.entries(this.specs)) {
      const v = state[k];
      if (spec.type !== 'number' || typeof v !== 'number' || v === (before as Record<string, unknown>)[k]) continue;
      state[k] = onStep(spec, v);
    }
  }

  get playing(): boolean {
    return this.animating;
  }

  stop(): void {
    this.stopPlay?.();
  }

  private reset(): void {
    this.stop();
    assignState(this.state, this.initial);
    this.hooks('reset');
    this.parts?.reset?.();
    this.changed();
  }

  private hooks(name: keyof Hooks): void {
    for (const x of this.owned) (x as Hooks)[name]?.call(x);
  }

  /** A font arrived (the deck loads its cuts on demand): the labels are measured and placed again in it. */
  private readonly onFonts = () => {
    remeasureLabels(this.host.viewport);
    this.host.requestRender();
  };

  render(renderer: WebGLRenderer, w: number, h: number): boolean | void {
    const more = this.parts?.render(renderer, w, h);
    layoutLabels(this.host.viewport); // every scene's labels, placed clear of each other after its frame
    this.keys.layout(w, h); // and the handles' focusable elements over the handles
    return more;
  }

  onThemeChange(): void {
    this.hooks('applyTheme');
    this.parts?.theme?.();
  }

  dispose(): void {
    this.disposed = true;
    document.fonts.removeEventListener('loadingdone', this.onFonts);
    this.stop();
    this.readoutSoon.cancel();
    this.description?.dispose();
    this.gui.destroy();
    for (const x of this.owned.reverse()) free(x);
    this.owned.length = 0;
    this.keys.dispose();
    this.parts = null;
  }
}

/** The scene `id` as a MountScene: `build` gets the kit and returns the scene's parts. */
export function defineScene<Id extends SceneId>(id: Id, build: (kit: SceneKit<Id>) => SceneParts): MountScene {
  return (host, params) => new Skeleton(id, host, params, build);
}
