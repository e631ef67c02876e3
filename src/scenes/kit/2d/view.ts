// The start every view of a 2D scene has (kit/views.ts): its layer of objects under the stage's
// root, its readout panel with a few caption + formula lines and a note (kit/tex.ts), and the
// figure the scene's views share.
import { Group } from 'three';
import type { SceneHost } from '../../types';
import { texLines } from '../tex';
import type { View } from '../views';
import type { Stage2D } from './stage';

export type TexLines = ReturnType<typeof texLines>;

/** What a 2D view draws on: the scene's stage and its host. */
export interface Figure2D {
  readonly stage: Stage2D;
  readonly kit: { readonly host: SceneHost };
}

export abstract class View2D<F extends Figure2D> implements View {
  /** This view's objects (empty when it draws only layers the scene's views share). */
  readonly layer = new Group();
  readonly panel: HTMLElement;
  protected readonly lines: TexLines;

  constructor(
    protected readonly f: F,
    lineCount = 3,
  ) {
    f.stage.root.add(this.layer);
    this.panel = f.kit.host.readout.appendChild(document.createElement('div'));
    this.lines = texLines(this.panel, lineCount);
  }

  abstract update(): void;
  abstract readout(): void;
}
