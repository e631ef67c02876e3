// The plot beside the circle of `circle-lerp-slerp`: |x_t| against t for the matrix lerp (it dips,
// slerp stays at 1), or the angle turned from M₀ against t for the chord (fast in the middle)
// against the arc (a straight line). A press on the plot sets t.
import { Plot, splitForPlot, type Rect } from '../kit/plot';
import { ACCENT, PURPLE } from '../kit/constants';
import { fmtAngle } from '../kit/format';
import type { SceneKit } from '../kit/scene';
import { circleModel, type CircleModel } from './logic';
import { tr } from '../../i18n/text';

const SAMPLES = 65;

export class CirclePlot {
  private readonly plot: Plot;
  private readonly rect: Rect = { x: 0, y: 0, w: 0, h: 0 };
  private readonly ys = [new Float64Array(SAMPLES), new Float64Array(SAMPLES)];
  private key = '';

  constructor(private readonly kit: SceneKit<'circle-lerp-slerp'>) {
    this.plot = kit.own(
      new Plot(kit.host.viewport, '', 't', '', [
        { key: 'a', color: ACCENT, label: '' },
        { key: 'b', color: PURPLE, label: '', dash: '5 3' },
      ]),
    );
  }

  /** Samples f(model at t) for t in [0, 1] into the two series. */
  private sample(f: (m: CircleModel) => readonly [number, number]): void {
    const state = this.kit.state;
    for (let k = 0; k < SAMPLES; k++) {
      [this.ys[0][k], this.ys[1][k]] = f(circleModel({ ...state, t: k / (SAMPLES - 1) }));
    }
    this.plot.setSeries('a', this.ys[0], SAMPLES);
    this.plot.setSeries('b', this.ys[1], SAMPLES);
  }

  /** True when the curves of `kind` for the current frames are already drawn. */
  private drawn(kind: string): boolean {
    const { a0, a1 } = this.kit.state;
    const key = `${kind}|${a0}|${a1}`;
    if (key === this.key) return true;
    this.key = key;
    return false;
  }

  /** The matrix lerp: |x_t| dips, slerp stays at 1. */
  lengths(m: CircleModel): void {
    const { plot } = this;
    plot.show(true);
    if (!this.drawn('lerp')) {
      plot.setTitle(tr('축 길이 |x_t| 와 t', 'Axis length |x_t|'));
      plot.setY(0, 1.05, [
        { value: 1, label: '1' },
        { value: 0.5, label: '0.5' },
        { value: 0, label: '0' },
      ]);
      this.sample((mk) => [mk.lenX, 1]);
      plot.setLegend('a', tr('lerp: |x_t| (줄어듦)', 'lerp: |x_t| (shrinks)'));
      plot.setLegend('b', tr('slerp: 늘 1', 'slerp: always 1'));
    }
    plot.setMarker(this.kit.state.t, { a: m.lenX, b: 1 });
  }

  /** The angle turned from M₀: along the chord (normalized) and along the arc. */
  angles(m: CircleModel): void {
    const { plot } = this;
    plot.show(true);
    if (!this.drawn('angles')) {
      plot.setTitle(tr('M₀ 에서 돈 각도와 t', 'Angle from M₀'));
      const lo = Math.min(0, m.theta),
        hi = Math.max(0, m.theta);
      plot.setY(lo, hi === lo ? lo + 1 : hi, [
        { value: m.theta, label: fmtAngle(m.theta) },
        { value: m.theta / 2, label: fmtAngle(m.theta / 2) },
        { value: 0, label: '0°' },
      ]);
      this.sample((mk) => [mk.chordTurn, mk.slerpTurn]);
      plot.setLegend('a', tr('현(lerp) 정규화: 가운데 빠름', 'chord: fast in the middle'));
      plot.setLegend('b', tr('slerp: 등속 (직선)', 'slerp: constant speed'));
    }
    plot.setMarker(this.kit.state.t, { a: m.chordTurn, b: m.slerpTurn });
  }

  hide(): void {
    this.plot.show(false);
  }

  /** The plot's x (t) under viewport px (vx, vy), or null off the plot. */
  xAt(vx: number, vy: number): number | null {
    return this.plot.xAt(vx, vy);
  }

  /** The figure's part of a w × h viewport; the plot takes the rest. */
  region(w: number, h: number, out: Rect): void {
    splitForPlot(w, h, out, this.rect);
    this.plot.setRect(this.rect);
  }
}
