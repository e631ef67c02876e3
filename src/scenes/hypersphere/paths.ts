// The paths view (@slide quat-short-path): slerp between sphere-paths' first two keys is an arc of
// a great circle, drawn in the projection as an arc of a circle (or of a line); the whole circle is
// faint behind it. nlerp runs along the same arc at an uneven speed: ticks at equal steps of t, slerp's
// evenly spaced and nlerp's bunched at the ends. The long way (q₁ → −q₁) goes round the other side,
// through the region far out near −1 (drawn to the edge of the picture).
import { Group, LineBasicMaterial } from 'three';
import type { View } from '../kit/views';
import type { Animation } from '../kit/scene';
import { ACCENT, PURPLE, TEAL } from '../kit/constants';
import { stereo, type Quat, type Vec3 } from '../../math';
import { drawnPoint, greatCircle, nlerpAt, pathKeys, sampled, slerpAt, turnAngle } from './logic';
import { dot, ProjectedPath, SCALE, SmallBox, unitSphere } from './figure';
import { dotObstacle, hideLabels, panel, type Ctx } from './context';
import { pathLines } from './text';
import { describePaths } from './describe';

const ARC_POINTS = 256;
const CIRCLE_POINTS = 256;
const TICKS = 10;
const LABELS = ['q0', 'q1', 'one'] as const;

export class PathsView implements View {
  readonly layer = new Group();
  readonly panel;
  readonly controls = ['t', 'long', 'k0', 'k1'];
  private readonly show;
  private readonly sphere;
  private readonly circle: ProjectedPath;
  private readonly arc = new ProjectedPath(ARC_POINTS, new LineBasicMaterial({ color: TEAL }));
  private readonly slerpTicks = Array.from({ length: TICKS + 1 }, () => dot(TEAL, 0.055));
  private readonly nlerpTicks = Array.from({ length: TICKS + 1 }, () => dot(PURPLE, 0.055));
  private readonly k0 = dot(ACCENT, 0.09);
  private readonly k1 = dot(ACCENT, 0.09);
  private readonly sNow = dot(TEAL, 0.11);
  private readonly nNow = dot(PURPLE, 0.11);
  private readonly box = new SmallBox(0.5);
  private keys: [Quat, Quat];
  private k0At: Vec3 | null = null;
  private k1At: Vec3 | null = null;

  constructor(private readonly ctx: Ctx) {
    const c = ctx.kit.host.colors();
    this.sphere = unitSphere(c.muted, c.grid);
    this.circle = new ProjectedPath(CIRCLE_POINTS, new LineBasicMaterial({ color: c.muted }));
    this.layer.add(this.sphere.group, this.circle.line, this.arc.line, ...this.slerpTicks, ...this.nlerpTicks);
    this.layer.add(this.k0, this.k1, this.sNow, this.nNow, this.box.group);
    ctx.stage.root.add(this.layer);
    const p = panel(ctx.kit, 4);
    this.panel = p.el;
    this.show = p.show;
    this.keys = pathKeys(ctx.kit.state);
    this.theme();
  }

  update(): void {
    const { state } = this.ctx.kit;
    const [a, b] = (this.keys = pathKeys(state));
    this.circle.set(greatCircle(a, b, CIRCLE_POINTS).map(stereo.projectS3), SCALE, true);
    this.arc.set(sampled((t) => slerpAt(a, b, t), ARC_POINTS).map(stereo.projectS3));
    for (let i = 0; i <= TICKS; i++) {
      this.slerpTicks[i].place(drawnPoint(stereo.projectS3(slerpAt(a, b, i / TICKS)), SCALE));
      this.nlerpTicks[i].place(drawnPoint(stereo.projectS3(nlerpAt(a, b, i / TICKS)), SCALE));
    }
    this.k0At = drawnPoint(stereo.projectS3(a), SCALE);
    this.k1At = drawnPoint(stereo.projectS3(b), SCALE);
    this.k0.place(this.k0At);
    this.k1.place(this.k1At);
    const s = slerpAt(a, b, state.t);
    const sAt = drawnPoint(stereo.projectS3(s), SCALE);
    this.sNow.place(sAt);
    this.nNow.place(drawnPoint(stereo.projectS3(nlerpAt(a, b, state.t)), SCALE));
    this.box.set(s, [-2.6, 1.9, 0]);
  }

  describe(): string {
    const { state } = this.ctx.kit;
    const [a, b] = this.keys;
    return describePaths(a, b, slerpAt(a, b, state.t), nlerpAt(a, b, state.t), state.t, turnAngle(a, b), state.long);
  }

  readout(): void {
    const { state } = this.ctx.kit;
    const [a, b] = this.keys;
    this.ctx.labels.set('q1', state.long ? '−q₁' : 'q₁', ACCENT);
    this.show(pathLines(a, b, slerpAt(a, b, state.t), nlerpAt(a, b, state.t), state.t, turnAngle(a, b), state.long), '');
  }

  placeLabels(w: number, h: number): void {
    const { labels, stage } = this.ctx;
    labels.frame(stage.camera, w, h);
    dotObstacle(this.ctx, this.k0At);
    dotObstacle(this.ctx, this.k1At);
    labels.show('q0', this.k0At !== null);
    labels.show('q1', this.k1At !== null);
    labels.show('one', true);
    if (this.k0At) labels.at('q0', ...this.k0At);
    if (this.k1At) labels.at('q1', ...this.k1At);
    labels.at('one', 0, -0.05, 0);
  }

  hide(): void {
    hideLabels(this.ctx, LABELS);
  }

  play(): Animation {
    const { state } = this.ctx.kit;
    return {
      seconds: 5,
      frame: (p) => {
        state.t = p;
      },
    };
  }

  theme(): void {
    const c = this.ctx.kit.host.colors();
    this.sphere.shell.color.set(c.muted);
    this.sphere.lines.color.set(c.grid);
    this.circle.material.color.set(c.muted);
    this.ctx.labels.set('q0', 'q₀', ACCENT);
    this.ctx.labels.set('q1', this.ctx.kit.state.long ? '−q₁' : 'q₁', ACCENT);
    this.ctx.labels.set('one', '1', c.foreground);
  }
}
