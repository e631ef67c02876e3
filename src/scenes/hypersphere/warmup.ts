// The warm-ups (@slide quat-hypersphere), as eater.net builds up to S³: the unit circle of complex numbers
// projected from −1 onto the imaginary axis, then the unit sphere S² projected from its pole −1 onto
// the plane through its equator. In both, 1 goes to the origin, the "equator" (the pure imaginary
// units) stays where it is (±i on the line, the unit circle in the plane), and −1 goes to infinity.
// The point is z = cos θ/2 + i sin θ/2 (the half angle), so θ = 360° sends it to −1.
import { Group, LineBasicMaterial, Mesh, MeshBasicMaterial, CircleGeometry, DoubleSide, SphereGeometry } from 'three';
import type { View } from '../kit/views';
import type { Animation } from '../kit/scene';
import { ACCENT, GREY, PURPLE, TEAL } from '../kit/constants';
import type { Vec3 } from '../../math';
import { circleWarmup, DRAW_LIMIT, drawnPoint, sphereWarmup } from './logic';
import { circle, dot, ProjectedPath, SCALE } from './figure';
import { dotObstacle, hideLabels, panel, type Ctx } from './context';
import { circleLines, sphereLines } from './text';
import { describeCircle, describeSphere } from './describe';
import { tr } from '../../i18n/text';

const CIRCLE_LABELS = ['c-minus', 'c-one', 'c-i', 'c-ni', 'c-z', 'c-t'] as const;
const SPHERE_LABELS = ['s-minus', 's-one', 's-p', 's-t'] as const;

/** The θ play of both warm-ups: 0 → 360° (z reaches −1). */
function playTheta(ctx: Ctx): Animation {
  const { state } = ctx.kit;
  return {
    seconds: 6,
    frame: (p) => {
      state.theta = Math.round(360 * p);
    },
  };
}

/** The ray from −1 through the point, on to where it meets the line or plane (or to the drawing's edge). */
function ray(path: ProjectedPath, from: Vec3, through: Vec3 | null, hit: Vec3 | null): void {
  if (through === null) return path.set([]);
  const far = (p: Vec3) => Math.hypot(p[0] - from[0], p[1] - from[1], p[2] - from[2]);
  const end = hit && far(hit) > far(through) ? hit : through;
  path.set([from, end], 1);
}

export class CircleView implements View {
  readonly layer = new Group();
  readonly panel;
  readonly controls = ['theta'];
  private readonly show;
  private readonly ring: LineBasicMaterial;
  private readonly axes = new ProjectedPath(2, new LineBasicMaterial({ color: GREY }));
  private readonly line = new ProjectedPath(1, new LineBasicMaterial({ color: TEAL }));
  private readonly ray = new ProjectedPath(1, new LineBasicMaterial({ color: PURPLE }));
  private readonly zDot = dot(ACCENT, 0.1);
  private readonly tDot = dot(TEAL, 0.1);
  private readonly pole = dot(PURPLE, 0.08);
  private z: Vec3 | null = null;
  private t: Vec3 | null = null;

  constructor(private readonly ctx: Ctx) {
    this.ring = new LineBasicMaterial({ color: ctx.kit.host.colors().foreground });
    this.layer.add(circle(2, SCALE, this.ring), this.axes.line, this.line.line, this.ray.line, this.zDot, this.tDot, this.pole);
    // the real axis (faint) and the imaginary axis, the line the circle is projected onto
    this.axes.set(
      [
        [-DRAW_LIMIT, 0, 0],
        [DRAW_LIMIT, 0, 0],
      ],
      1,
    );
    this.line.set(
      [
        [0, -DRAW_LIMIT, 0],
        [0, DRAW_LIMIT, 0],
      ],
      1,
    );
    this.pole.place([-SCALE, 0, 0]);
    ctx.stage.root.add(this.layer);
    const p = panel(ctx.kit, 2);
    this.panel = p.el;
    this.show = p.show;
    this.theme();
  }

  update(): void {
    const { z, t } = circleWarmup(this.ctx.kit.state.theta);
    this.z = [z.re * SCALE, z.im * SCALE, 0];
    this.t = t === null ? null : drawnPoint([0, t, 0], SCALE);
    this.zDot.place(this.z);
    this.tDot.place(this.t);
    ray(this.ray, [-SCALE, 0, 0], t === null ? null : this.z, this.t);
  }

  describe(): string {
    const th = this.ctx.kit.state.theta;
    const { z, t } = circleWarmup(th);
    return describeCircle(th, z, t);
  }

  readout(): void {
    const th = this.ctx.kit.state.theta;
    const { z, t } = circleWarmup(th);
    this.show(
      circleLines(th, z.re, z.im, t),
      tr(
        '1 은 원점으로, $\\pm i$ 는 $\\pm 1$ 로 (제자리), $-1$ 은 무한히 먼 곳으로.',
        '1 goes to the origin, $\\pm i$ to $\\pm 1$ (where they are), $-1$ infinitely far away.',
      ),
    );
  }

  placeLabels(w: number, h: number): void {
    const { labels, stage } = this.ctx;
    labels.frame(stage.camera, w, h);
    dotObstacle(this.ctx, this.z);
    dotObstacle(this.ctx, this.t);
    dotObstacle(this.ctx, [-SCALE, 0, 0]);
    for (const k of CIRCLE_LABELS) labels.show(k, true);
    labels.show('c-t', this.t !== null);
    labels.at('c-minus', -SCALE - 0.1, 0, 0);
    labels.at('c-one', SCALE + 0.1, 0, 0);
    labels.at('c-i', 0.1, SCALE + 0.1, 0);
    labels.at('c-ni', 0.1, -SCALE - 0.1, 0);
    if (this.z) labels.at('c-z', ...this.z);
    if (this.t) labels.at('c-t', ...this.t);
  }

  hide(): void {
    hideLabels(this.ctx, CIRCLE_LABELS);
  }

  play(): Animation {
    return playTheta(this.ctx);
  }

  theme(): void {
    const c = this.ctx.kit.host.colors();
    this.ring.color.set(c.foreground);
    const { labels } = this.ctx;
    labels.set('c-minus', '−1', PURPLE);
    labels.set('c-one', '1', c.foreground);
    labels.set('c-i', 'i', c.foreground);
    labels.set('c-ni', '−i', c.foreground);
    labels.set('c-z', 'z', ACCENT);
    labels.set('c-t', tr('z 의 사영', 'projection of z'), TEAL);
  }
}

export class SphereView implements View {
  readonly layer = new Group();
  readonly panel;
  readonly controls = ['theta', 'axis'];
  private readonly show;
  private readonly shell: MeshBasicMaterial;
  private readonly plane: MeshBasicMaterial;
  private readonly equator: LineBasicMaterial;
  private readonly ray = new ProjectedPath(1, new LineBasicMaterial({ color: PURPLE }));
  private readonly pDot = dot(ACCENT, 0.1);
  private readonly tDot = dot(TEAL, 0.1);
  private readonly south = dot(PURPLE, 0.08);
  private readonly north = dot(GREY, 0.07);
  private p: Vec3 = [0, SCALE, 0];
  private t: Vec3 | null = null;

  constructor(private readonly ctx: Ctx) {
    const c = ctx.kit.host.colors();
    // w is up (world y): the pole 1 on top, −1 at the bottom; the plane w = 0 is the ground through the centre
    this.shell = new MeshBasicMaterial({ color: c.muted, transparent: true, opacity: 0.1, depthWrite: false });
    this.plane = new MeshBasicMaterial({ color: TEAL, transparent: true, opacity: 0.08, side: DoubleSide, depthWrite: false });
    this.equator = new LineBasicMaterial({ color: TEAL });
    const disc = new Mesh(new CircleGeometry(DRAW_LIMIT, 64), this.plane);
    disc.rotation.x = -Math.PI / 2;
    this.layer.add(new Mesh(new SphereGeometry(SCALE, 40, 20), this.shell), disc, circle(1, SCALE, this.equator));
    this.layer.add(this.ray.line, this.pDot, this.tDot, this.south, this.north);
    this.south.place([0, -SCALE, 0]);
    this.north.place([0, SCALE, 0]);
    ctx.stage.root.add(this.layer);
    const p = panel(ctx.kit, 2);
    this.panel = p.el;
    this.show = p.show;
    this.theme();
  }

  update(): void {
    const { state } = this.ctx.kit;
    const { p, plane } = sphereWarmup(state.theta, state.axis);
    // [w, x, y] → world (x, w, y)
    this.p = [p[1] * SCALE, p[0] * SCALE, p[2] * SCALE];
    this.t = plane === null ? null : drawnPoint([plane[0], 0, plane[1]], SCALE);
    this.pDot.place(this.p);
    this.tDot.place(this.t);
    ray(this.ray, [0, -SCALE, 0], plane === null ? null : this.p, this.t);
  }

  describe(): string {
    const { state } = this.ctx.kit;
    const { p, plane } = sphereWarmup(state.theta, state.axis);
    return describeSphere(state.theta, p, plane);
  }

  readout(): void {
    const { state } = this.ctx.kit;
    const { p, plane } = sphereWarmup(state.theta, state.axis);
    this.show(
      sphereLines(state.theta, p, plane),
      tr(
        '1 (위) 은 원점으로, 적도 (순허수) 는 단위 원 그대로, $-1$ (아래) 은 무한히 먼 곳으로.',
        '1 (top) goes to the origin, the equator (pure imaginary) stays the unit circle, $-1$ (bottom) goes infinitely far away.',
      ),
    );
  }

  placeLabels(w: number, h: number): void {
    const { labels, stage } = this.ctx;
    labels.frame(stage.camera, w, h);
    dotObstacle(this.ctx, this.p);
    dotObstacle(this.ctx, this.t);
    dotObstacle(this.ctx, [0, -SCALE, 0]);
    for (const k of SPHERE_LABELS) labels.show(k, true);
    labels.show('s-t', this.t !== null);
    labels.at('s-minus', 0, -SCALE - 0.15, 0);
    labels.at('s-one', 0, SCALE + 0.15, 0);
    labels.at('s-p', ...this.p);
    if (this.t) labels.at('s-t', ...this.t);
  }

  hide(): void {
    hideLabels(this.ctx, SPHERE_LABELS);
  }

  play(): Animation {
    return playTheta(this.ctx);
  }

  theme(): void {
    const c = this.ctx.kit.host.colors();
    this.shell.color.set(c.muted);
    const { labels } = this.ctx;
    labels.set('s-minus', '−1', PURPLE);
    labels.set('s-one', '1', c.foreground);
    labels.set('s-p', 'p', ACCENT);
    labels.set('s-t', tr('p 의 사영', 'projection of p'), TEAL);
  }
}
