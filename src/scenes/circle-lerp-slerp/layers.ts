// The layers `circle-lerp-slerp` is drawn in, each a few objects that some views show: the two
// frames M₀ (red) and M₁ (blue) with their knobs; the frame at t (x_t, y_t) with the lerp's right
// angle and shortfall; the chords between the frames' tips; the n parts (rays, shaded sectors,
// ticks, angle labels); the θ and tθ arcs of the SLERP steps with the printed formula's ghost.
// Every layer starts hidden on each update (hide()); a view draws the ones it shows.
import type { Group } from 'three';
import type { Stage2D } from '../kit/2d/stage';
import { aim, Dot, Sector, Stroke, type Knob } from '../kit/2d/shapes';
import type { LabelSpots } from '../kit/2d/label-layout';
import { Arrow } from '../kit/arrow';
import { ACCENT, AXIS_X, AXIS_Z, GREY, PURPLE, RAD } from '../kit/constants';
import { fmtAngle } from '../kit/format';
import type { Mat2, Vec2 } from '../../math';
import type { CircleModel } from './logic';
import { lengthLabel } from './text';
import { tr } from '../../i18n/text';

/** M₀ is "빨간 축", M₁ "파란 축" on the slides. */
export const COL0 = AXIS_X;
export const COL1 = AXIS_Z;
/** The most parts the chord or the arc is cut into. */
export const MAX_N = 12;

/** What a layer is drawn on: the stage, the group its objects go in, and the label spots. */
export interface Canvas {
  readonly stage: Stage2D;
  readonly root: Group;
  readonly spots: LabelSpots;
}

/** Aims the frame's x axis (and y axis) at the columns of m, length `len`, at layer z. */
export function aimFrame(ax: Arrow, ay: Arrow | null, m: Mat2, z: number, len = 1): void {
  aim(ax, 0, 0, m[0] * len, m[2] * len, z);
  if (ay) aim(ay, 0, 0, m[1] * len, m[3] * len, z - 0.02);
}

/** One of the two frames (M₀ or M₁): its x and y axes, the knob on its x tip, the labels' keys. */
class Frame {
  private readonly x: Arrow;
  private readonly y: Arrow;
  private readonly knob: Knob;

  constructor(
    private readonly c: Canvas,
    private readonly color: string,
    private readonly k: 0 | 1,
  ) {
    const u = c.stage.u;
    this.x = new Arrow(color, u * 2.2, u * 14);
    this.y = new Arrow(color, u * 1.4, u * 11);
    this.knob = c.stage.knob(u * 6.5, color);
    c.root.add(this.x, this.y, this.knob);
  }

  /** The frame m; its x axis named "x₀ (M₀)" when `named`; its y axis shown when `withY`. */
  draw(m: Mat2, named: boolean, withY: boolean): void {
    const { stage, spots } = this.c;
    const [x, y] = [`x${this.k}`, `y${this.k}`];
    const sub = '₀₁'[this.k];
    aimFrame(this.x, this.y, m, 0.45);
    this.y.visible = withY;
    this.knob.at(m[0], m[2]);
    spots.tip(x, m[0], m[2]);
    spots.tip(y, m[1], m[3]);
    stage.label(x, named ? `x${sub} (M${sub})` : `x${sub}`, this.color);
    stage.label(y, `y${sub}`, this.color);
    stage.showLabel(y, withY);
  }
}

/** The two frames M₀ (red) and M₁ (blue). */
export class Frames {
  private readonly f0: Frame;
  private readonly f1: Frame;

  constructor(c: Canvas) {
    this.f0 = new Frame(c, COL0, 0);
    this.f1 = new Frame(c, COL1, 1);
  }

  /** Both frames; x axes named when `named`; y axes shown when `withY`. */
  draw(m: CircleModel, named: boolean, withY: boolean): void {
    this.f0.draw(m.m0, named, withY);
    this.f1.draw(m.m1, named, withY);
  }
}

/** The frame at t: x_t and y_t; for the lerp also the right angle between them and x_t's shortfall from 1. */
export class Basis {
  readonly xt: Arrow;
  readonly yt: Arrow;
  private readonly shortfall: Stroke;
  private readonly rightAngle: Stroke;
  private readonly corner = [0, 0, 0, 0, 0, 0];

  constructor(private readonly c: Canvas) {
    const u = c.stage.u;
    this.xt = new Arrow(ACCENT, u * 2.4, u * 14);
    this.yt = new Arrow(ACCENT, u * 1.6, u * 12);
    this.shortfall = new Stroke(2, ACCENT, u * 1.3, { dash: [u * 4, u * 4], maxQuads: 40, z: 0.15 });
    this.rightAngle = new Stroke(3, ACCENT, u * 1.3, { z: 0.55 });
    c.root.add(this.xt, this.yt, this.shortfall, this.rightAngle);
  }

  hide(): void {
    this.xt.visible = this.yt.visible = this.shortfall.visible = this.rightAngle.visible = false;
    for (const k of ['xt', 'yt', 'ang']) this.c.stage.showLabel(k, false);
  }

  /** The frame m at t (y_t too when `withY`), x_t labelled `text` (null: no label). */
  frame(m: Mat2, withY: boolean, text: string | null): void {
    aimFrame(this.xt, this.yt, m, 0.6);
    this.yt.visible &&= withY;
    if (text === null) return;
    this.c.stage.label('xt', text, ACCENT);
    this.c.spots.tip('xt', m[0], m[2], 4);
    this.c.stage.showLabel('xt', true);
  }

  /** x_t's dashed shortfall to the unit circle (the lerp's chord point is inside it). */
  drawShortfall(m: CircleModel): void {
    this.shortfall.visible = !m.collapsed;
    if (m.collapsed) return;
    this.shortfall.setLine(m.xt[0], m.xt[1], m.xt[0] / m.lenX, m.xt[1] / m.lenX);
  }

  /** The lerp's shrunken basis: |x_t|, |y_t| and the right angle between them (hidden when M_t = 0). */
  drawLengths(m: CircleModel): void {
    const { stage, spots } = this.c;
    this.rightAngle.visible = m.angleXY !== null;
    if (m.angleXY === null) return;
    const r = Math.min(0.12, m.lenX * 0.4);
    const [ux, uy, vx, vy] = [m.xt[0] / m.lenX, m.xt[1] / m.lenX, m.yt[0] / m.lenY, m.yt[1] / m.lenY];
    const p = this.corner;
    [p[0], p[1], p[2], p[3], p[4], p[5]] = [ux * r, uy * r, ux * r + vx * r, uy * r + vy * r, vx * r, vy * r];
    this.rightAngle.setPoints(p, 3);
    stage.label('yt', lengthLabel('y', m.lenY), ACCENT);
    stage.label('ang', `${fmtAngle(m.angleXY)}`, ACCENT);
    spots.tip('yt', m.yt[0], m.yt[1], 4);
    const bis = (m.dirX + 45) * RAD;
    spots.at('ang', 0.27 * Math.cos(bis), 0.27 * Math.sin(bis));
    stage.showLabel('yt', true);
    stage.showLabel('ang', true);
  }
}

/**
 * The chord between the frames' x tips (thinner behind the arc in the slerp view: a paler one
 * would read under 3:1), and between their y tips.
 */
export class Chords {
  private readonly chordX: Stroke;
  private readonly chordY: Stroke;
  private readonly width: number;

  constructor(c: Canvas) {
    const u = c.stage.u;
    this.width = u * 1.5;
    this.chordX = new Stroke(2, GREY, this.width, { z: 0.1 });
    this.chordY = new Stroke(2, GREY, u * 1.2, { dash: [u * 5, u * 4], maxQuads: 80, z: 0.1 });
    c.root.add(this.chordX, this.chordY);
  }

  hide(): void {
    this.chordX.visible = this.chordY.visible = false;
  }

  draw(m: CircleModel, faded: boolean, withY: boolean): void {
    this.chordX.visible = true;
    this.chordX.width = faded ? this.width * 0.6 : this.width;
    this.chordX.setLine(m.m0[0], m.m0[2], m.m1[0], m.m1[2]);
    this.chordY.visible = withY;
    this.chordY.setLine(m.m0[1], m.m0[3], m.m1[1], m.m1[3]);
  }
}

/** The n parts of the chord or the arc: rays to the circle (the other way's dashed), shaded sectors, ticks, angle labels, and the point at t on the circle. */
export class Parts {
  private readonly rays: Stroke;
  private readonly ghostRays: Stroke;
  private readonly sectors: Sector[];
  private readonly ticks: Dot[];
  private readonly onCircle: Dot;
  private readonly seg: number[] = [];
  private readonly gseg: number[] = [];

  constructor(private readonly c: Canvas) {
    const u = c.stage.u;
    this.rays = new Stroke(2 * (MAX_N + 1), GREY, u * 1.1, { z: 0.05 });
    this.ghostRays = new Stroke(2 * (MAX_N + 1), GREY, u * 1, { dash: [u * 4, u * 4], maxQuads: 40 * (MAX_N + 1), z: 0.04 });
    this.sectors = Array.from({ length: MAX_N }, (_, k) => new Sector(48, k % 2 ? ACCENT : PURPLE, 0.14));
    this.ticks = Array.from({ length: MAX_N + 1 }, () => new Dot(u * 3.2, GREY, 0.5));
    this.onCircle = new Dot(u * 4, ACCENT, 0.7);
    c.root.add(this.rays, this.ghostRays, ...this.sectors, ...this.ticks, this.onCircle);
  }

  hide(): void {
    this.rays.visible = this.ghostRays.visible = this.onCircle.visible = false;
    for (const o of [...this.sectors, ...this.ticks]) o.visible = false;
    for (let k = 0; k < MAX_N; k++) this.c.stage.showLabel(`p${k}`, false);
  }

  /** n parts through `pts` with angles `parts` from `a0` (degrees), the other way's rays through `ghost`. */
  draw(a0: number, n: number, pts: readonly Vec2[], parts: readonly number[], ghost: readonly Vec2[]): void {
    this.rays.visible = this.ghostRays.visible = true;
    this.seg.length = this.gseg.length = 0;
    for (let k = 0; k <= n; k++) {
      this.ticks[k].visible = true;
      this.ticks[k].at(pts[k][0], pts[k][1]);
      ray(this.seg, pts[k]);
      ray(this.gseg, ghost[k]);
    }
    this.rays.setSegments(this.seg, this.seg.length / 4);
    this.ghostRays.setSegments(this.gseg, this.gseg.length / 4);
    let acc = a0;
    for (let k = 0; k < n; k++) {
      const a = acc,
        b = acc + parts[k];
      acc = b;
      this.sectors[k].visible = true;
      this.sectors[k].set(0, 0, 0, 0.98, a * RAD, b * RAD);
      const mid = ((a + b) / 2) * RAD;
      const rl = n > 6 ? 1.12 : 0.7;
      this.c.stage.label(`p${k}`, fmtAngle(parts[k]), k % 2 ? ACCENT : PURPLE);
      this.c.stage.showLabel(`p${k}`, Math.abs(parts[k] ?? 0) > 1e-6);
      this.c.spots.at(`p${k}`, rl * Math.cos(mid), rl * Math.sin(mid));
    }
  }

  /** The point at t on the circle, `turn` degrees from a0. */
  point(a0: number, turn: number): void {
    const d = (a0 + turn) * RAD;
    this.onCircle.visible = true;
    this.onCircle.at(Math.cos(d), Math.sin(d));
  }
}

/** A ray from the origin to the unit circle through p (none when p is the origin), appended to `seg`. */
function ray(seg: number[], p: Vec2): void {
  const len = Math.hypot(p[0], p[1]);
  if (len > 1e-9) seg.push(0, 0, p[0] / len, p[1] / len);
}

/** The SLERP steps' (and the slerp view's) arcs: θ from M₀ to M₁, the part tθ; the printed formula's turn and ghost x axis. */
export class Arcs {
  private readonly arcTheta: Stroke;
  private readonly arcT: Stroke;
  private readonly arcPrinted: Stroke;
  private readonly ghost: Arrow;

  constructor(private readonly c: Canvas) {
    const u = c.stage.u;
    this.arcTheta = new Stroke(200, GREY, u * 1.4, { dash: [u * 5, u * 4], maxQuads: 300, z: 0.1 });
    this.arcT = new Stroke(200, ACCENT, u * 3.2, { z: 0.3 });
    this.arcPrinted = new Stroke(200, GREY, u * 2, { dash: [u * 3, u * 4], maxQuads: 300, z: 0.3 });
    this.ghost = new Arrow(GREY, u * 1.4, u * 11);
    c.root.add(this.arcTheta, this.arcT, this.arcPrinted, this.ghost);
  }

  hide(): void {
    this.arcTheta.visible = this.arcT.visible = this.arcPrinted.visible = this.ghost.visible = false;
    for (const k of ['theta', 'ttheta', 'printed']) this.c.stage.showLabel(k, false);
  }

  /** θ and tθ from a0 at radius r. */
  draw(a0: number, theta: number, t: number, r: number): void {
    this.arcTheta.visible = this.arcT.visible = true;
    this.arcTheta.setArc(0, 0, r, a0 * RAD, (a0 + theta) * RAD, 199);
    this.arcT.setArc(0, 0, r, a0 * RAD, (a0 + t * theta) * RAD, 199);
  }

  /** The labels θ and tθ on the steps' arcs. */
  label(a0: number, theta: number, t: number): void {
    const { stage, spots } = this.c;
    stage.label('theta', `θ = ${fmtAngle(theta)}`, 'var(--scene-muted)');
    stage.label('ttheta', `tθ = ${fmtAngle(t * theta)}`, ACCENT);
    const aTheta = (a0 + theta * 0.85) * RAD,
      aT = (a0 + (t * theta) / 2) * RAD;
    spots.at('theta', 0.56 * Math.cos(aTheta), 0.56 * Math.sin(aTheta));
    spots.at('ttheta', 0.26 * Math.cos(aT), 0.26 * Math.sin(aT));
    stage.showLabel('theta', Math.abs(theta) > 1e-9);
    stage.showLabel('ttheta', Math.abs(t * theta) > 1e-9);
  }

  /** Where t·θ of the printed atan2(M01, M00) would go: an arc, a ghost x axis and its label. */
  printed(a0: number, thetaPrinted: number, t: number): void {
    const { stage, spots } = this.c;
    const turn = t * thetaPrinted;
    const d = (a0 + turn) * RAD;
    this.arcPrinted.visible = true;
    this.arcPrinted.setArc(0, 0, 0.3, a0 * RAD, d, 199);
    aim(this.ghost, 0, 0, Math.cos(d), Math.sin(d), 0.35);
    stage.label('printed', tr(`인쇄된 식: ${fmtAngle(thetaPrinted)}`, `Printed formula: ${fmtAngle(thetaPrinted)}`), 'var(--scene-muted)');
    spots.tip('printed', Math.cos(d), Math.sin(d), 6);
    stage.showLabel('printed', true);
  }
}
