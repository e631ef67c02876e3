// The fixed drawing under a 2D figure: an optional grid, the x (red) and y (green) axes through
// the origin, clipped to the figure's region, and the unit circle.
import { Group } from 'three';
import { AXIS_X, AXIS_Y } from '../constants';
import { Stroke, type Zoom } from './shapes';
import type { LabelLayer } from '../labels';

export interface DecorOptions {
  /** Grid spacing in world units (0: no grid) and its half size. */
  readonly grid?: number;
  readonly gridExtent?: number;
  /** Half length of the axes (0: none). */
  readonly axes?: number;
  /** Names written at the axes' ends. */
  readonly axisNames?: readonly [string, string];
  /** Draws the unit circle. */
  readonly unitCircle?: boolean;
}

export class Decor {
  readonly group = new Group();
  private readonly grid: Stroke | null = null;
  private readonly gridPts: number[] = [];
  private readonly axisX: Stroke | null = null;
  private readonly axisY: Stroke | null = null;
  private readonly circle: Stroke | null = null;
  private axesKey = '';
  /** The axes' visible ends (world), after clip(). */
  readonly ends = { x0: 0, x1: 0, y0: 0, y1: 0 };

  constructor(
    private readonly opts: DecorOptions,
    halfSize: number,
    u: number,
    zoom: Zoom,
    labels: LabelLayer,
  ) {
    if (opts.grid) {
      const g = opts.grid;
      const half = opts.gridExtent ?? Math.ceil(halfSize * 2.5);
      const n = Math.floor(half / g);
      this.grid = new Stroke(2 * (4 * n + 2), '#888', u * 0.8, { z: -2, zoom });
      for (let i = -n; i <= n; i++) {
        if (i !== 0 || !opts.axes) this.gridPts.push(i * g, -half, i * g, half, -half, i * g, half, i * g);
      }
      this.group.add(this.grid);
    }
    if (opts.axes) {
      this.axisX = new Stroke(2, AXIS_X, u * 1.6, { z: -1.5, zoom });
      this.axisY = new Stroke(2, AXIS_Y, u * 1.6, { z: -1.5, zoom });
      this.group.add(this.axisX, this.axisY);
      const [nx, ny] = opts.axisNames ?? ['x', 'y'];
      labels.set('__ax', nx, AXIS_X);
      labels.set('__ay', ny, AXIS_Y);
    }
    if (opts.unitCircle) {
      this.circle = new Stroke(129, '#888', u * 1.4, { z: -1, zoom });
      this.group.add(this.circle);
    }
  }

  /** Redraws what depends on the zoom (line widths). */
  draw(): void {
    this.grid?.setSegments(this.gridPts, this.gridPts.length / 4);
    this.axesKey = '';
    this.circle?.setArc(0, 0, 1, 0, 2 * Math.PI, 128);
  }

  /** Clips the axes to the world rectangle [left, right] × [bottom, top] (the figure's region, inset). */
  clip(left: number, right: number, bottom: number, top: number, zoomK: number): void {
    const a = this.opts.axes;
    if (!a) return;
    const e = this.ends;
    e.x0 = Math.max(-a, left);
    e.x1 = Math.min(a, right);
    e.y0 = Math.max(-a, bottom);
    e.y1 = Math.min(a, top);
    const key = `${e.x0}|${e.x1}|${e.y0}|${e.y1}|${zoomK}`;
    if (key === this.axesKey) return;
    this.axesKey = key;
    this.axisX?.setLine(e.x0, 0, e.x1, 0);
    this.axisY?.setLine(0, e.y0, 0, e.y1);
  }

  get hasAxes(): boolean {
    return !!this.opts.axes;
  }

  /** The theme's grid and circle colours. */
  applyTheme(grid: import('three').Color, muted: import('three').Color): void {
    this.grid?.material.color.copy(grid);
    this.circle?.material.color.copy(muted);
  }
}
