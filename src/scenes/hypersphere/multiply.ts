// The multiplication view (@slide quat-left-right): every point q of a set on S³ multiplied by a fixed unit
// p = (cos θ/2, sin θ/2·r̂) on the left (p·q) and on the right (q·p). As θ runs through 720° each point
// goes once round a circle; the left and the right products move the same points along two different
// families of circles (Clifford parallels). p·q applies p after q, about the world's axes; q·p
// applies p first, about the body's own (local) axes: chapter 10's world vs local axes.
import { Group, LineBasicMaterial } from 'three';
import type { View } from '../kit/views';
import type { Animation } from '../kit/scene';
import { ACCENT, TEAL } from '../kit/constants';
import { quat, stereo, toRadians, vec, type Quat, type Vec3 } from '../../math';
import { drawnPoint, multiplied, orbit, ORBIT_POINTS, type Side } from './logic';
import { dot, ProjectedPath, SCALE, unitSphere } from './figure';
import { hideLabels, panel, type Ctx } from './context';
import { MULTIPLY_NOTE, multiplyLines } from './text';
import { describeMultiply } from './describe';

const ORBIT_SAMPLES = 128;
const SIDES: readonly Side[] = ['left', 'right'];
const COLORS: Readonly<Record<Side, string>> = { left: TEAL, right: ACCENT };

/** One side's circles and dots. */
class Family {
  readonly group = new Group();
  readonly paths: ProjectedPath[];
  readonly dots;

  constructor(color: string) {
    const material = new LineBasicMaterial({ color });
    this.paths = ORBIT_POINTS.map(() => new ProjectedPath(ORBIT_SAMPLES, material));
    this.dots = ORBIT_POINTS.map(() => dot(color, 0.075));
    this.group.add(...this.paths.map((p) => p.line), ...this.dots);
  }
}

export class MultiplyView implements View {
  readonly layer = new Group();
  readonly panel;
  readonly controls = ['theta', 'axis', 'side'];
  private readonly show;
  private readonly sphere;
  private readonly families: Record<Side, Family> = { left: new Family(COLORS.left), right: new Family(COLORS.right) };
  /** The orbits depend on the axis and the side only: drawn again when they change. */
  private drawnFor = '';
  private p: Quat = quat.identity();

  constructor(private readonly ctx: Ctx) {
    const c = ctx.kit.host.colors();
    this.sphere = unitSphere(c.muted, c.grid);
    this.layer.add(this.sphere.group, this.families.left.group, this.families.right.group);
    ctx.stage.root.add(this.layer);
    const p = panel(ctx.kit, 1);
    this.panel = p.el;
    this.show = p.show;
  }

  update(): void {
    const { state } = this.ctx.kit;
    const axis: Vec3 = vec.length(state.axis) === 0 ? [0, 0, 1] : state.axis;
    this.p = quat.fromAxisAngle(axis, toRadians(state.theta));
    const key = `${axis.join(',')}|${state.side}`;
    for (const side of SIDES) {
      const f = this.families[side];
      f.group.visible = state.side === 'both' || state.side === side;
      if (!f.group.visible) continue;
      if (key !== this.drawnFor)
        ORBIT_POINTS.forEach((q, i) => f.paths[i].set(orbit(side, axis, q, ORBIT_SAMPLES).map(stereo.projectS3), SCALE, true));
      ORBIT_POINTS.forEach((q, i) => f.dots[i].place(drawnPoint(stereo.projectS3(multiplied(side, this.p, q)), SCALE)));
    }
    this.drawnFor = key;
  }

  describe(): string {
    const { state } = this.ctx.kit;
    const axis: Vec3 = vec.length(state.axis) === 0 ? [0, 0, 1] : state.axis;
    return describeMultiply(this.p, vec.normalize(axis), state.theta, state.side);
  }

  readout(): void {
    this.show(multiplyLines(this.p, this.ctx.kit.state.side), MULTIPLY_NOTE);
  }

  placeLabels(): void {}

  hide(): void {
    hideLabels(this.ctx, []);
  }

  play(): Animation {
    const { state } = this.ctx.kit;
    return {
      seconds: 9,
      frame: (p) => {
        state.theta = Math.round(720 * p);
      },
    };
  }

  theme(): void {
    const c = this.ctx.kit.host.colors();
    this.sphere.shell.color.set(c.muted);
    this.sphere.lines.color.set(c.grid);
  }
}
