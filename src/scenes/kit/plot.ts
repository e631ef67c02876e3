// A small SVG line plot over a scene's viewport (crisp text, themed by CSS variables, nothing to
// dispose in GL), and the split of a viewport between a figure and a plot beside or under it.
import { setRichText } from './rich-text';

/** A rectangle in the viewport's CSS pixels (x right, y down from the top-left corner). */
export interface Rect {
  x: number;
  y: number;
  w: number;
  h: number;
}

/**
 * Splits a w × h viewport between the figure (`figure`) and a plot (`plot`): the plot stands
 * beside the figure on a wide panel (`width` of it, 190–`maxPlot` px) and under it on a narrow one.
 */
export function splitForPlot(w: number, h: number, figure: Rect, plot: Rect, share = 0.42, maxPlot = 280): void {
  figure.x = 0;
  figure.y = 0;
  if (w / h >= 1.25) {
    const pw = Math.min(maxPlot, Math.max(190, w * share));
    figure.w = w - pw;
    figure.h = h;
    plot.x = w - pw;
    plot.y = 6;
    plot.w = pw - 6;
    plot.h = h - 12;
  } else {
    const fh = Math.round(h * 0.62);
    figure.w = w;
    figure.h = fh;
    plot.x = 6;
    plot.y = fh;
    plot.w = w - 12;
    plot.h = h - fh - 4;
  }
}

const SVG = 'http://www.w3.org/2000/svg';
const svgEl = <K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number>,
  parent?: Element,
): SVGElementTagNameMap[K] => {
  const e = document.createElementNS(SVG, tag);
  for (const [k, val] of Object.entries(attrs)) e.setAttribute(k, String(val));
  parent?.append(e);
  return e;
};

export interface PlotSeries {
  readonly key: string;
  readonly color: string;
  readonly label: string;
  readonly dash?: string;
}

export interface PlotOptions {
  /** A small plot in flow under a readout's numbers (placeInline): no title row, no x tick labels, the legend in one row. */
  readonly compact?: boolean;
}

/** Text sizes in CSS px: read from the back of a hall, nothing under 16 px at 1280×720. */
const TITLE_PX = 17;
const TEXT_PX = 16;
/** The frame's left edge: room for the y tick labels (more when one is wider). */
const MIN_LEFT = 50;
/** One line of text (legend rows, tick labels under the frame). */
const LINE_PX = 20;
/** One legend row: a name's subscript (|x_t|) hangs below its line and must clear the next name. */
const LEGEND_PX = 23;

/**
 * A line plot (x in [0, 1]) with a title, axis names, up to a few series and a marker at the
 * current x. One SVG unit is one CSS pixel of its rectangle, so its text has the same size on
 * every panel (and grows with the slide when it is scaled up).
 */
export class Plot {
  readonly svg: SVGSVGElement;
  private readonly frame: SVGRectElement;
  private readonly title: SVGTextElement;
  private readonly yName: SVGTextElement;
  private readonly xTicks: SVGTextElement[] = [];
  private readonly xName: SVGTextElement;
  private readonly marker: SVGLineElement;
  private readonly yTickTexts: SVGTextElement[] = [];
  private readonly yTickLines: SVGLineElement[] = [];
  private readonly lines = new Map<string, SVGPolylineElement>();
  private readonly dots = new Map<string, SVGCircleElement>();
  private readonly legends = new Map<string, { line: SVGLineElement; text: SVGTextElement }>();
  private readonly xMarks: SVGPathElement;
  private xMarkValues: readonly number[] = [];
  private readonly data = new Map<string, { ys: Float64Array; count: number; xs: Float64Array | null }>();
  private readonly keys: string[];
  private readonly rect: Rect = { x: -1, y: -1, w: -1, h: -1 };
  private ticks: readonly { value: number; label: string }[] = [];
  private markerX = 0;
  private markerValues: Readonly<Record<string, number>> = {};
  private ymin = 0;
  private ymax = 1;
  private W = 240;
  private H = 200;
  private L = MIN_LEFT;
  private readonly R = 10;
  private T = 30;
  private B = 64;
  private readonly compact: boolean;

  constructor(viewport: HTMLElement, title: string, xName: string, yName: string, series: readonly PlotSeries[], opts: PlotOptions = {}) {
    this.svg = svgEl('svg', { class: 'scene-plot', 'aria-hidden': 'true', preserveAspectRatio: 'xMidYMid meet' });
    Object.assign(this.svg.style, { position: 'absolute', pointerEvents: 'none', overflow: 'visible', fontFamily: 'inherit' });
    this.frame = svgEl('rect', { fill: 'none', stroke: 'var(--scene-grid)', 'stroke-width': 1 }, this.svg);
    this.title = svgEl('text', { x: 4, y: TITLE_PX, 'font-size': TITLE_PX, 'font-weight': 700, fill: 'var(--scene-fg)' }, this.svg);
    this.title.textContent = title;
    this.yName = svgEl('text', { x: 4, 'font-size': TEXT_PX, fill: 'var(--scene-muted)' }, this.svg);
    this.yName.textContent = yName;
    for (let k = 0; k < 3; k++) {
      this.yTickLines.push(svgEl('line', { stroke: 'var(--scene-grid)', 'stroke-width': 1, 'stroke-dasharray': '3 3' }, this.svg));
      this.yTickTexts.push(
        svgEl('text', { 'font-size': TEXT_PX, 'text-anchor': 'end', 'dominant-baseline': 'middle', fill: 'var(--scene-muted)' }, this.svg),
      );
    }
    for (const label of ['0', '0.5', '1']) {
      const e = svgEl('text', { 'font-size': TEXT_PX, 'text-anchor': 'middle', fill: 'var(--scene-muted)' }, this.svg);
      e.textContent = label;
      this.xTicks.push(e);
    }
    this.xName = svgEl(
      'text',
      { 'font-size': TEXT_PX, 'text-anchor': 'middle', 'font-style': 'italic', fill: 'var(--scene-muted)' },
      this.svg,
    );
    this.xName.textContent = xName;
    this.xMarks = svgEl('path', { d: '', stroke: 'var(--scene-grid)', 'stroke-width': 1, 'stroke-dasharray': '2 3' }, this.svg);
    this.marker = svgEl('line', { stroke: 'var(--scene-muted)', 'stroke-width': 1 }, this.svg);
    this.keys = series.map((s) => s.key);
    for (const s of series) {
      this.lines.set(
        s.key,
        svgEl(
          'polyline',
          { fill: 'none', stroke: s.color, 'stroke-width': 2.2, 'stroke-dasharray': s.dash ?? 'none', 'stroke-linejoin': 'round' },
          this.svg,
        ),
      );
      this.dots.set(s.key, svgEl('circle', { r: 3.8, fill: s.color }, this.svg));
      const line = svgEl(
        'line',
        { class: 'plot-key', stroke: s.color, 'stroke-width': 2.2, 'stroke-dasharray': s.dash ?? 'none' },
        this.svg,
      );
      const text = svgEl('text', { class: 'plot-key-name', 'font-size': TEXT_PX, fill: 'var(--scene-fg)' }, this.svg);
      text.textContent = s.label;
      this.legends.set(s.key, { line, text });
    }
    this.B = 2 * LINE_PX + 4 + LEGEND_PX * series.length;
    this.compact = opts.compact ?? false;
    if (this.compact) {
      this.T = 4;
      this.B = LINE_PX + 6;
      this.L = 6;
      this.svg.setAttribute('preserveAspectRatio', 'xMinYMin meet');
      for (const e of [this.title, this.yName, this.xName, ...this.xTicks]) e.style.display = 'none';
    }
    this.layout();
    viewport.append(this.svg);
  }

  private px(x: number): number {
    return this.L + x * (this.W - this.L - this.R);
  }
  private py(y: number): number {
    return this.T + ((this.ymax - y) / (this.ymax - this.ymin)) * (this.H - this.T - this.B);
  }

  /** Everything that depends on the SVG's height. */
  private layout(): void {
    const { W, H, L, R, T, B } = this;
    const set = (e: Element, attrs: Record<string, number>) => {
      for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v.toFixed(1));
    };
    this.svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
    set(this.frame, { x: L, y: T, width: W - L - R, height: H - T - B });
    set(this.yName, { y: T - 6 });
    [0, 0.5, 1].forEach((x, i) => set(this.xTicks[i], { x: this.px(x), y: H - B + LINE_PX - 2 }));
    set(this.xName, { x: this.px(0.75), y: H - B + LINE_PX - 2 });
    set(this.marker, { y1: T, y2: H - B });
    this.placeLegend();
    this.setY(this.ymin, this.ymax, this.ticks);
    this.setXMarks(this.xMarkValues);
    for (const [key, d] of this.data) this.drawSeries(key, d.ys, d.count, d.xs);
    this.setMarker(this.markerX, this.markerValues);
  }

  /**
   * The legend: one line per series, or in a compact plot one row of the series shown, each key
   * followed by its name and the next one after it (the names' own widths, measured only here).
   */
  private placeLegend(): void {
    const { H, B } = this;
    let x = 6;
    this.keys.forEach((key, i) => {
      const lg = this.legends.get(key)!;
      const len = this.compact ? 12 : 20;
      const lx = this.compact ? x : 6;
      const ly = this.compact ? H - B + LINE_PX : H - B + 2 * LINE_PX + i * LEGEND_PX;
      lg.line.setAttribute('x1', String(lx));
      lg.line.setAttribute('x2', String(lx + len));
      lg.line.setAttribute('y1', String(ly - 5));
      lg.line.setAttribute('y2', String(ly - 5));
      lg.text.setAttribute('x', String(lx + len + 5));
      lg.text.setAttribute('y', String(ly));
      if (this.compact && lg.text.style.display !== 'none') x = lx + len + 5 + lg.text.getComputedTextLength() + 12;
    });
  }

  /** Shows or hides one series (its line, dot and legend). */
  setSeriesVisible(key: string, on: boolean): void {
    const d = on ? '' : 'none';
    const line = this.lines.get(key),
      dot = this.dots.get(key),
      lg = this.legends.get(key);
    if (line) line.style.display = d;
    if (dot && !on) dot.style.display = d;
    if (lg) {
      lg.line.style.display = d;
      lg.text.style.display = d;
      if (this.compact) this.placeLegend();
    }
  }

  setTitle(text: string): void {
    setRichText(this.title, text);
  }

  setLegend(key: string, text: string): void {
    const e = this.legends.get(key)?.text;
    if (e) setRichText(e, text);
    if (e && this.compact) this.placeLegend();
  }

  /** Places the plot over the viewport rectangle `r` (CSS px). */
  setRect(r: Rect): void {
    if (r.x === this.rect.x && r.y === this.rect.y && r.w === this.rect.w && r.h === this.rect.h) return;
    Object.assign(this.rect, r);
    Object.assign(this.svg.style, { left: `${r.x}px`, top: `${r.y}px`, width: `${r.w}px`, height: `${r.h}px` });
    const W = Math.max(1, Math.round(r.w));
    const H = Math.max(1, Math.round(r.h));
    if (W !== this.W || H !== this.H) {
      this.W = W;
      this.H = H;
      this.layout();
    }
  }

  /** Lays the plot out in flow (e.g. in a readout, under the numbers) at w × h CSS px, instead of over a viewport. */
  placeInline(w: number, h: number): void {
    this.svg.style.position = 'static';
    this.svg.style.display = this.svg.style.display === 'none' ? 'none' : 'block';
    this.setRect({ x: 0, y: 0, w, h });
  }

  /** Dashed vertical lines at these x (e.g. the joints between a curve's pieces). */
  setXMarks(xs: readonly number[]): void {
    this.xMarkValues = xs;
    const y0 = this.T.toFixed(1);
    const len = (this.H - this.T - this.B).toFixed(1);
    this.xMarks.setAttribute('d', xs.map((x) => `M${this.px(x).toFixed(1)} ${y0}v${len}`).join(''));
  }

  /** The y range and up to three labelled reference lines. */
  setY(min: number, max: number, ticks: readonly { value: number; label: string }[]): void {
    this.ymin = min;
    this.ymax = max === min ? min + 1 : max;
    this.ticks = ticks;
    this.yTickLines.forEach((l, k) => {
      const tick = ticks[k];
      l.style.display = tick ? '' : 'none';
      this.yTickTexts[k].style.display = tick ? '' : 'none';
      if (!tick) return;
      const y = this.py(tick.value).toFixed(1);
      l.setAttribute('x1', String(this.L));
      l.setAttribute('x2', String(this.W - this.R));
      l.setAttribute('y1', y);
      l.setAttribute('y2', y);
      this.yTickTexts[k].setAttribute('x', String(this.L - 4));
      this.yTickTexts[k].setAttribute('y', y);
      if (this.yTickTexts[k].textContent !== tick.label) this.yTickTexts[k].textContent = tick.label;
    });
    // Room at the left for the widest tick label ("α = 120°" is wider than the usual 50 px).
    if (this.compact) return;
    const widest = Math.max(0, ...this.yTickTexts.map((t) => (t.style.display === 'none' ? 0 : t.getComputedTextLength())));
    const left = Math.max(MIN_LEFT, Math.ceil(widest) + 8);
    if (left !== this.L) {
      this.L = left;
      this.layout();
    }
  }

  private drawSeries(key: string, ys: ArrayLike<number>, count: number, xs: ArrayLike<number> | null = null): void {
    const line = this.lines.get(key);
    if (!line) return;
    const parts: string[] = [];
    for (let k = 0; k < count; k++) parts.push(`${this.px(xs ? xs[k] : k / (count - 1)).toFixed(1)},${this.py(ys[k]).toFixed(1)}`);
    line.setAttribute('points', parts.join(' '));
  }

  /**
   * Series `key` through `count` samples y[k] at x = k / (count − 1), or at xs[k] when given
   * (sorted; two samples at one x draw a jump there as a vertical step). Call setY first.
   */
  setSeries(key: string, ys: ArrayLike<number>, count: number, xs?: ArrayLike<number>): void {
    let d = this.data.get(key);
    if (!d || d.ys.length < count) {
      d = { ys: new Float64Array(count), count, xs: null };
      this.data.set(key, d);
    }
    for (let k = 0; k < count; k++) d.ys[k] = ys[k];
    d.count = count;
    d.xs = xs ? Float64Array.from({ length: count }, (_, k) => xs[k]) : null;
    this.drawSeries(key, d.ys, count, d.xs);
  }

  /** The marker at x, and each series' dot at its value there. */
  setMarker(x: number, values: Readonly<Record<string, number>>): void {
    this.markerX = x;
    this.markerValues = values;
    const X = this.px(x).toFixed(1);
    this.marker.setAttribute('x1', X);
    this.marker.setAttribute('x2', X);
    for (const [key, dot] of this.dots) {
      const v = values[key];
      dot.style.display = v === undefined ? 'none' : '';
      if (v === undefined) continue;
      dot.setAttribute('cx', X);
      dot.setAttribute('cy', this.py(v).toFixed(1));
    }
  }

  /** Viewport px → the plot's x in [0, 1] (clamped), or null when outside the plot's rectangle. */
  xAt(vx: number, vy: number): number | null {
    const r = this.rect;
    if (this.svg.style.display === 'none' || vx < r.x || vx > r.x + r.w || vy < r.y || vy > r.y + r.h) return null;
    // The SVG keeps its aspect ratio (meet): map through the scaled box.
    const s = Math.min(r.w / this.W, r.h / this.H);
    const ox = r.x + (r.w - this.W * s) / 2;
    const sx = (vx - ox) / s;
    return Math.min(1, Math.max(0, (sx - this.L) / (this.W - this.L - this.R)));
  }

  show(on: boolean): void {
    this.svg.style.display = on ? '' : 'none';
  }

  dispose(): void {
    this.svg.remove();
  }
}

/** A compact plot over t in a readout (no title, no y name; the readout's text names what it shows). */
export const plotOverT = (parent: HTMLElement, series: readonly PlotSeries[]): Plot =>
  new Plot(parent, '', 't', '', series, { compact: true });
