// The `sphere-paths` readout: one row per method shown (its colour, its rotation at t, its angle to
// slerp's), the angle slerp turns through, and a plot of each method's angular speed |ω| over t.
import './sphere-paths.css';
import type { SceneKit } from '../kit/scene';
import { plotOverT, type Plot } from '../kit/plot';
import type { Quat } from '../../math';
import { matrixDefect, METHODS, readings, slerpTurn, speedProfile, type Method, type SpeedProfile } from './logic';
import { METHOD_COLORS, METHOD_NAMES, readingCells, ROTATION_HEADING, ROW_NAMES, summaryText } from './text';
import { setProse } from '../kit/tex';
import { tr } from '../../i18n/text';

/** Height of the plot in the readout, CSS px. */
const PLOT_HEIGHT = 84;
/** Methods with a speed (the entrywise matrix lerp is not a rotation). */
const SPEED_METHODS = METHODS.filter((m) => m !== 'matrix');

const cell = (tag: 'td' | 'th', text = '') => Object.assign(document.createElement(tag), { textContent: text });

export class PathsReadout {
  private readonly rows = new Map<Method, HTMLTableRowElement>();
  private readonly summary: HTMLParagraphElement;
  private readonly plot: Plot;
  private readonly profiles = new Map<Method, SpeedProfile>();
  private top = 1;
  /** The fastest |ω| plotted, degrees per unit t (the summary names it: the plot's own labels are too small to read). */
  private topSpeed = 0;

  constructor(private readonly kit: SceneKit<'sphere-paths'>) {
    const table = document.createElement('table');
    table.className = 'paths-table';
    const rotation = cell('th');
    setProse(rotation, ROTATION_HEADING);
    table
      .createTHead()
      .insertRow()
      .append(cell('th', tr('방법', 'Method')), rotation, cell('th', tr('slerp 와', 'vs slerp')));
    const body = table.createTBody();
    for (const m of METHODS) {
      const row = body.insertRow();
      row.dataset.method = m;
      const name = cell('th', ROW_NAMES[m]);
      name.style.setProperty('--swatch', METHOD_COLORS[m]);
      name.scope = 'row';
      row.append(name, cell('td'), cell('td'));
      this.rows.set(m, row);
    }
    this.summary = Object.assign(document.createElement('p'), { className: 'paths-summary' });
    kit.host.readout.append(this.summary, table);
    this.plot = kit.own(
      plotOverT(
        kit.host.readout,
        SPEED_METHODS.map((m) => ({ key: m, color: METHOD_COLORS[m], label: METHOD_NAMES[m] })),
      ),
    );
  }

  /** The speed profiles of the methods shown, scaled to the fastest. */
  drawPlot(keys: readonly Quat[]): void {
    const { state } = this.kit;
    this.profiles.clear();
    let top = 0;
    for (const m of SPEED_METHODS) {
      this.plot.setSeriesVisible(m, state[m]);
      if (!state[m]) continue;
      const p = speedProfile(m, keys, state.order, state.long);
      this.profiles.set(m, p);
      for (const v of p.speed) if (Number.isFinite(v)) top = Math.max(top, v);
    }
    this.top = top > 0 ? top * 1.1 : 1;
    this.topSpeed = top;
    this.plot.setY(0, this.top, []);
    for (const [m, p] of this.profiles) {
      // A singular moment (no rotation) is drawn at 0 rather than as NaN.
      const ys = p.speed.map((v) => (Number.isFinite(v) ? v : 0));
      this.plot.setSeries(m, ys, ys.length, p.t);
    }
  }

  /** The plot's marker at t, with each shown method's speed there. */
  mark(): void {
    const t = this.kit.state.t;
    const values: Record<string, number> = {};
    for (const [m, p] of this.profiles) {
      const i = Math.min(p.t.length - 1, Math.max(0, Math.floor(t * p.t.length)));
      if (Number.isFinite(p.speed[i])) values[m] = p.speed[i];
    }
    this.plot.setMarker(t, values);
  }

  /** The rows at t (only the methods shown), and the angle slerp turns through. */
  show(keys: readonly Quat[]): void {
    const { state } = this.kit;
    const { det } = matrixDefect(keys, state.t);
    for (const r of readings(keys, state.order, state.long, state.t)) {
      const row = this.rows.get(r.method)!;
      row.hidden = !state[r.method];
      const [rotation, toSlerp] = readingCells(r, det);
      setProse(row.cells[1], rotation);
      setProse(row.cells[2], toSlerp);
    }
    const turn = slerpTurn(keys, state.long);
    setProse(this.summary, summaryText(state.t, turn, state.long, this.topSpeed));
  }

  /** Fits the plot to the readout's width (call before drawing a frame). */
  fit(): void {
    this.plot.placeInline(Math.max(120, this.kit.host.readout.clientWidth - 4), PLOT_HEIGHT);
  }
}
