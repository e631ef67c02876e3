// The S³ view (@slide quat-hypersphere, quat-double-cover): q = (w, x, y, z) drawn at (x, y, z)/(1 + w).
// The unit sphere is w = 0 (i, j, k …), the three axes' great circles through 1 and −1 are the lines
// through the origin, q moves along its axis's line as θ turns (the trail from θ = 0), off to
// infinity at θ = 360° (q = −1) and back from the other side; a small box beside q turns by q. With
// "q 와 −q", −q is drawn too: two points, one box. Play: θ from 0 to 720°, the double cover.
import { Group, LineBasicMaterial } from 'three';
import type { View } from '../kit/views';
import type { Animation } from '../kit/scene';
import { ACCENT, AXIS_COLORS, PURPLE } from '../kit/constants';
import { quat, stereo, vec, type Vec3 } from '../../math';
import { currentQuat, drawnPoint, trail, DRAW_LIMIT, type QReading } from './logic';
import { dot, ProjectedPath, SCALE, SmallBox, unitSphere } from './figure';
import { dotObstacle, hideLabels, panel, type Ctx } from './context';
import { s3Lines, s3Note } from './text';
import { describeS3 } from './describe';

const TRAIL_POINTS = 240;
const LABELS = ['one', 'i', 'j', 'k', 'q', 'nq'] as const;
/** Where the box sits: beside q, pulled in to this radius when q is far out. */
const BOX_RADIUS = 2.6;
const BOX_OFFSET: Vec3 = [0, 0.75, 0];

export class S3View implements View {
  readonly layer = new Group();
  readonly panel;
  readonly controls = ['theta', 'axis', 'q', 'both'];
  private readonly show;
  private readonly sphere;
  private readonly trail = new ProjectedPath(TRAIL_POINTS, new LineBasicMaterial({ color: ACCENT, depthTest: false }));
  private readonly qDot = dot(ACCENT, 0.1);
  private readonly nDot = dot(PURPLE, 0.1);
  private readonly box = new SmallBox(0.55);
  private reading: QReading;
  private qAt: Vec3 | null = null;
  private nAt: Vec3 | null = null;

  constructor(private readonly ctx: Ctx) {
    const c = ctx.kit.host.colors();
    this.sphere = unitSphere(c.muted, c.grid);
    this.layer.add(this.sphere.group, this.trail.line, this.qDot, this.nDot, this.box.group);
    AXIS_COLORS.forEach((color, a) => {
      const line = new ProjectedPath(1, new LineBasicMaterial({ color }));
      const e = DRAW_LIMIT / SCALE;
      const end: Vec3 = [a === 0 ? e : 0, a === 1 ? e : 0, a === 2 ? e : 0];
      line.set([end, [-end[0], -end[1], -end[2]]]);
      this.layer.add(line.line);
    });
    this.trail.line.renderOrder = 1; // over the axis line it runs along
    ctx.stage.root.add(this.layer);
    const p = panel(ctx.kit, 3);
    this.panel = p.el;
    this.show = p.show;
    this.reading = currentQuat(ctx.kit.state);
    this.theme();
  }

  update(): void {
    const { state } = this.ctx.kit;
    const r = (this.reading = currentQuat(state));
    const axis: Vec3 = r.axis[0] === 0 && r.axis[1] === 0 && r.axis[2] === 0 ? [0, 0, 1] : r.axis;
    // the trail: the great circle through 1 and −1 from θ = 0 to θ (a typed q: from 1 to q)
    this.trail.set(trail(axis, r.theta, TRAIL_POINTS - 1));
    this.qAt = drawnPoint(r.projected, SCALE);
    this.qDot.place(this.qAt);
    this.nAt = state.both ? drawnPoint(stereo.projectS3(quat.negate(r.q)), SCALE) : null;
    this.nDot.place(this.nAt);
    const at = this.qAt ?? vec.scale(axis, DRAW_LIMIT); // q = −1: beside where the line leaves the picture
    const l = Math.hypot(...at);
    const k = l > BOX_RADIUS ? BOX_RADIUS / l : 1;
    this.box.set(r.q, [at[0] * k + BOX_OFFSET[0], at[1] * k + BOX_OFFSET[1], at[2] * k + BOX_OFFSET[2]]);
  }

  describe(): string {
    return describeS3(this.reading, this.ctx.kit.state.both);
  }

  readout(): void {
    const { state } = this.ctx.kit;
    this.show(s3Lines(this.reading, state.both), s3Note(this.reading));
  }

  /** Places the labels (after the stage drew the frame). */
  placeLabels(w: number, h: number): void {
    const { labels, stage } = this.ctx;
    labels.frame(stage.camera, w, h);
    dotObstacle(this.ctx, this.qAt);
    dotObstacle(this.ctx, this.nAt);
    labels.show('q', this.qAt !== null);
    labels.show('nq', this.nAt !== null);
    for (const k of ['one', 'i', 'j', 'k']) labels.show(k, true);
    if (this.qAt) labels.at('q', ...this.qAt);
    if (this.nAt) labels.at('nq', ...this.nAt);
    labels.at('one', 0, -0.05, 0);
    labels.at('i', SCALE, 0, 0);
    labels.at('j', 0, SCALE, 0);
    labels.at('k', 0, 0, SCALE);
  }

  hide(): void {
    hideLabels(this.ctx, LABELS);
  }

  play(): Animation {
    const { kit } = this.ctx;
    kit.state.q = '';
    return {
      seconds: 9,
      frame: (p) => {
        kit.state.theta = Math.round(720 * p);
      },
    };
  }

  theme(): void {
    const c = this.ctx.kit.host.colors();
    this.sphere.shell.color.set(c.muted);
    this.sphere.lines.color.set(c.grid);
    const { labels } = this.ctx;
    labels.set('one', '1', c.foreground);
    labels.set('i', 'i', AXIS_COLORS[0]);
    labels.set('j', 'j', AXIS_COLORS[1]);
    labels.set('k', 'k', AXIS_COLORS[2]);
    labels.set('q', 'q', ACCENT);
    labels.set('nq', '−q', PURPLE);
  }
}
