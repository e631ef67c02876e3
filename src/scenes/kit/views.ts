// One scene, several slides: an enum parameter (`view`, `mode`) picks which view is shown, and
// each view is one small object — its objects (a layer), its controls, its drag handles, its
// readout — so "the half-angle slide" is one object in one file. The scene composes the views
// (and what they share) in its index.ts; Views switches between them.
import type { Object3D } from 'three';
import type { Controller } from 'lil-gui';
import type { DragHandle } from './2d/drag';
import type { Animation } from './scene';

export interface View {
  /** This view's objects: visible only while it is the current view. */
  readonly layer?: Object3D;
  /** This view's readout lines (an element in the readout): shown only while it is current. */
  readonly panel?: HTMLElement;
  /** Controls that only some views show: the catalog keys this view shows. */
  readonly controls?: readonly string[];
  /** Drag handles, live only in this view. */
  readonly handles?: readonly DragHandle[];
  /** State → this view's objects (after every change). */
  update(): void;
  /** State → this view's readout (throttled). */
  readout(): void;
  /** State → what this view shows, in words (SceneParts.describe). */
  describe?(): string;
  /** Hides what is not in the layer or the panel (labels, a plot) while another view is current. */
  hide?(): void;
  /** The animation of the scene's play button in this view (null: nothing to play). */
  play?(): Animation | null;
}

export class Views<V extends string> {
  private readonly optional: Set<string>;

  constructor(
    /** The current view's name (read from the state). */
    private readonly pick: () => V,
    private readonly views: Readonly<Record<V, View>>,
    /** The controllers of a catalog key (SceneKit.controllersOf). */
    private readonly controllersOf: (key: string) => readonly Controller[],
  ) {
    this.optional = new Set(Object.values<View>(views).flatMap((v) => v.controls ?? []));
  }

  /** The current view. */
  get current(): View {
    return this.views[this.pick()];
  }

  /** Shows the current view's layer, panel and controls, hides the others', and updates it. */
  update(): void {
    const cur = this.current;
    for (const v of Object.values<View>(this.views)) {
      if (v.layer) v.layer.visible = v === cur;
      if (v.panel) v.panel.hidden = v !== cur;
      if (v !== cur) v.hide?.();
    }
    for (const key of this.optional) {
      const on = cur.controls?.includes(key) ?? false;
      for (const c of this.controllersOf(key)) c.show(on);
    }
    cur.update();
  }

  readout(): void {
    this.current.readout();
  }

  /** The current view's description ('' for a view without one). */
  describe(): string {
    return this.current.describe?.() ?? '';
  }

  /** The current view's play animation. */
  play(): Animation | null {
    return this.current.play?.() ?? null;
  }

  /** Every view's handles, each live only while its view is current. */
  handles(): DragHandle[] {
    return Object.values<View>(this.views).flatMap((v) =>
      (v.handles ?? []).map((h) => ({ ...h, enabled: () => this.current === v && (h.enabled?.() ?? true) })),
    );
  }
}
