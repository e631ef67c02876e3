// What `rotation-2d` draws: the reference basis (grey), the turned basis x′ (red) and y′ (green),
// p (grey) and R p (orange) with R p = x·x′ + y·y′ as two dashed legs, the arc p sweeps and the θ
// arc; a knob on each tip that can be dragged, and the tips' labels (coinciding tips share one).
import type { Stage2D } from '../kit/2d/stage';
import { aim, Stroke, type Knob } from '../kit/2d/shapes';
import { LabelSpots } from '../kit/2d/label-layout';
import { Arrow } from '../kit/arrow';
import { ACCENT, AXIS_X, AXIS_Y, GREY, RAD } from '../kit/constants';
import { fmtAngle } from '../kit/format';
import { xy } from './text';
import type { Rotation2DModel, Rotation2DState } from './logic';

/** The smallest half height in view (world units). */
const BASE = 1.4;
/** Radius of the θ arc at zoom 1. */
const THETA_R = 0.32;

/** Label keys, in placement priority. */
const LABELS = ['q', 'ex', 'ey', 'p', 'th', 'bx', 'by'] as const;

/** The world extent that shows a vector of length r (and the unit circle). */
export function extentFor(r: number) {
  const hh = Math.max(BASE, Math.ceil((r + 0.4) * 4) / 4);
  return { cx: 0, cy: 0, hw: hh, hh };
}

/** "(0.87, −0.50)". */
/** True when the tip a is (almost) at (x, y). */
const near = (a: readonly number[], x: number, y: number) => Math.hypot(a[0] - x, a[1] - y) < 0.06;

export class Figure {
  readonly spots = new LabelSpots(LABELS);
  private readonly baseX: Arrow;
  private readonly baseY: Arrow;
  private readonly ex: Arrow;
  private readonly ey: Arrow;
  private readonly pArrow: Arrow;
  private readonly qArrow: Arrow;
  private readonly partX: Stroke;
  private readonly partY: Stroke;
  private readonly sweep: Stroke;
  private readonly thetaArc: Stroke;
  private readonly knobP: Knob;
  private readonly knobQ: Knob;
  private readonly knobX: Knob;
  private readonly knobY: Knob;

  constructor(private readonly stage: Stage2D) {
    const { u, zoom } = stage;
    this.baseX = new Arrow(GREY, u * 1.1, u * 10);
    this.baseY = new Arrow(GREY, u * 1.1, u * 10);
    this.ex = new Arrow(AXIS_X, u * 2.2, u * 14);
    this.ey = new Arrow(AXIS_Y, u * 2.2, u * 14);
    this.pArrow = new Arrow(GREY, u * 1.6, u * 12);
    this.qArrow = new Arrow(ACCENT, u * 2.2, u * 14);
    const dash = [u * 6, u * 5] as const;
    this.partX = new Stroke(2, AXIS_X, u * 1.6, { zoom, dash, maxQuads: 60, z: 0.25 });
    this.partY = new Stroke(2, AXIS_Y, u * 1.6, { zoom, dash, maxQuads: 60, z: 0.25 });
    this.sweep = new Stroke(200, ACCENT, u * 1.5, { zoom, dash: [u * 5, u * 5], maxQuads: 400, z: 0.2 });
    this.thetaArc = new Stroke(200, ACCENT, u * 3, { zoom, z: 0.3 });
    this.knobP = stage.knob(u * 6.5, GREY, 0.8, zoom);
    this.knobQ = stage.knob(u * 6.5, ACCENT, 0.8, zoom);
    this.knobX = stage.knob(u * 6, AXIS_X, 0.8, zoom);
    this.knobY = stage.knob(u * 6, AXIS_Y, 0.8, zoom);
    const { baseX, baseY, ex, ey, pArrow, qArrow, partX, partY, sweep, thetaArc, knobP, knobQ, knobX, knobY } = this;
    stage.root.add(baseX, baseY, ex, ey, pArrow, qArrow, partX, partY, sweep, thetaArc, knobP, knobQ, knobX, knobY);
    stage.label('bx', '(1, 0)', 'var(--scene-muted)');
    stage.label('by', '(0, 1)', 'var(--scene-muted)');
    stage.label('ex', '', AXIS_X);
    stage.label('ey', '', AXIS_Y);
    stage.label('p', '', 'var(--scene-muted)');
    stage.label('q', '', ACCENT);
    stage.label('th', '', ACCENT);
    this.spots.at('bx', 1, 0, 16, 12);
    this.spots.at('by', 0, 1, -24, -8);
  }

  /** Zooms out to show a vector of length r (not while it is dragged: the view stays under the pointer). */
  fit(r: number): void {
    const e = extentFor(r);
    if (Math.abs(e.hh - this.stage.zoom.k * BASE) > 1e-9) this.stage.setExtent(e);
  }

  /** The state's arrows, legs, arcs and knobs. */
  draw(s: Rotation2DState, m: Rotation2DModel): void {
    const zoom = this.stage.zoom;
    aim(this.baseX, 0, 0, 1, 0, 0, zoom);
    aim(this.baseY, 0, 0, 0, 1, 0, zoom);
    aim(this.ex, 0, 0, m.ex[0], m.ex[1], 0.6, zoom);
    aim(this.ey, 0, 0, m.ey[0], m.ey[1], 0.6, zoom);
    aim(this.pArrow, 0, 0, m.p[0], m.p[1], 0.4, zoom);
    aim(this.qArrow, 0, 0, m.pOut[0], m.pOut[1], 0.5, zoom);
    // R p = x·x′ + y·y′: along x′ by x (red), then along y′ by y (green).
    const mx = s.x * m.ex[0],
      my = s.x * m.ex[1];
    this.partX.setLine(0, 0, mx, my);
    this.partY.setLine(mx, my, m.pOut[0], m.pOut[1]);
    this.partX.visible = Math.abs(s.x) > 1e-9 && Math.abs(s.y) > 1e-9;
    this.partY.visible = this.partX.visible;
    this.sweep.visible = !m.atOrigin;
    if (this.sweep.visible) this.sweep.setArc(0, 0, m.radius, m.pAngle * RAD, (m.pAngle + s.theta) * RAD, 199);
    this.thetaArc.setArc(0, 0, THETA_R * zoom.k, 0, s.theta * RAD, 199);
    this.knobP.at(m.p[0], m.p[1]);
    this.knobQ.at(m.pOut[0], m.pOut[1]);
    this.knobX.at(m.ex[0], m.ex[1]);
    this.knobY.at(m.ey[0], m.ey[1]);
    this.labels(s, m);
  }

  /** The tips' labels; coinciding tips share one: Rp = x′ when p = (1, 0), p = (1, 0) itself, … */
  private labels(s: Rotation2DState, m: Rotation2DModel): void {
    const { stage, spots } = this;
    const qIsX = near(m.pOut, m.ex[0], m.ex[1]),
      qIsY = near(m.pOut, m.ey[0], m.ey[1]);
    stage.label('ex', `x′ = ${xy(m.ex)}`);
    stage.label('ey', `y′ = ${xy(m.ey)}`);
    stage.label('p', `p = ${xy(m.p)}`);
    stage.label('q', `Rp ${qIsX ? '= x′ ' : qIsY ? '= y′ ' : ''}= ${xy(m.pOut)}`);
    stage.label('th', `θ = ${fmtAngle(s.theta)}`);
    stage.showLabel('ex', !qIsX);
    stage.showLabel('ey', !qIsY);
    stage.showLabel('bx', !near(m.p, 1, 0) && !near(m.ex, 1, 0));
    stage.showLabel('by', !near(m.p, 0, 1) && !near(m.ey, 0, 1));
    spots.tip('ex', m.ex[0], m.ex[1], 10);
    spots.tip('ey', m.ey[0], m.ey[1], 10);
    spots.tip('p', m.p[0], m.p[1], 10);
    spots.tip('q', m.pOut[0], m.pOut[1], 10);
    const half = (s.theta / 2) * RAD;
    const r = THETA_R * stage.zoom.k;
    spots.tip('th', r * Math.cos(half), r * Math.sin(half), 4);
    stage.showLabel('p', !m.atOrigin);
    stage.showLabel('q', !m.atOrigin);
  }
}
