// The belt trick (Dirac; @slide belt-trick): a box tied to a wall by a ribbon. Turning the box by θ
// about the ribbon's direction (x) twists the ribbon: its frame at s (0 at the wall, 1 at the box) is
// the quaternion path fromAxisAngle(x, θ·s). At 720° (q = 1) "풀기" deforms that path, the box's end
// held fixed, until every frame is 1: the ribbon is flat and the box never turned. At 360° (q = −1) the
// same move only flips the twist to the opposite one: no deformation reaches flat (logic.ribbonFrame).
import {
  BufferAttribute,
  BufferGeometry,
  BackSide,
  BoxGeometry,
  FrontSide,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
} from 'three';
import type { View } from '../kit/views';
import type { Animation } from '../kit/scene';
import { ACCENT, GREY, TEAL } from '../kit/constants';
import { quat, type Quat, type Vec3 } from '../../math';
import { beltPhase, ribbonFrames, ribbonTwist } from './logic';
import { SmallBox } from './figure';
import { hideLabels, panel, type Ctx } from './context';
import { beltLines, beltNote } from './text';
import { describeBelt } from './describe';
import { tr } from '../../i18n/text';

/** The ribbon's direction: the box turns about it. */
export const RIBBON_AXIS: Vec3 = [1, 0, 0];
const SAMPLES = 96;
const WALL_X = -3;
const BOX_X = 2.4;
const HALF_WIDTH = 0.38;
const WIDTH: Vec3 = [0, 0, HALF_WIDTH];
const RIB_EVERY = 6;
const LABELS = ['wall', 'box'] as const;

/** Writes the ribbon's two edge points at x ± wv into `buf` as pair `i`. */
function edge(buf: Float32Array, i: number, x: number, wv: Vec3): void {
  const k = i * 6;
  buf[k] = x - wv[0];
  buf[k + 1] = -wv[1];
  buf[k + 2] = -wv[2];
  buf[k + 3] = x + wv[0];
  buf[k + 4] = wv[1];
  buf[k + 5] = wv[2];
}

export class BeltView implements View {
  readonly layer = new Group();
  readonly panel;
  readonly controls = ['theta', 'untwist'];
  private readonly show;
  private readonly positions = new Float32Array((SAMPLES + 1) * 2 * 3);
  private readonly ribs = new Float32Array((Math.floor(SAMPLES / RIB_EVERY) + 1) * 2 * 3);
  private readonly ribbon = new BufferGeometry();
  private readonly ribLines: LineSegments;
  private readonly box = new SmallBox(0.9);
  private frames: Quat[] = [];
  private edges: LineBasicMaterial;

  constructor(private readonly ctx: Ctx) {
    const index: number[] = [];
    for (let i = 0; i < SAMPLES; i++) index.push(2 * i, 2 * i + 1, 2 * i + 2, 2 * i + 1, 2 * i + 3, 2 * i + 2);
    this.ribbon.setAttribute('position', new BufferAttribute(this.positions, 3));
    this.ribbon.setIndex(index);
    const front = new Mesh(this.ribbon, new MeshBasicMaterial({ color: TEAL, side: FrontSide }));
    const back = new Mesh(this.ribbon, new MeshBasicMaterial({ color: ACCENT, side: BackSide }));
    front.frustumCulled = back.frustumCulled = false;
    this.edges = new LineBasicMaterial({ color: ctx.kit.host.colors().foreground });
    const ribGeometry = new BufferGeometry().setAttribute('position', new BufferAttribute(this.ribs, 3));
    this.ribLines = new LineSegments(ribGeometry, this.edges);
    this.ribLines.frustumCulled = false;
    const wall = new Mesh(new BoxGeometry(0.12, 2.4, 2.4), new MeshLambertMaterial({ color: GREY }));
    wall.position.set(WALL_X - 0.06, 0, 0);
    this.layer.add(wall, front, back, this.ribLines, this.box.group);
    ctx.stage.root.add(this.layer);
    const p = panel(ctx.kit, 2);
    this.panel = p.el;
    this.show = p.show;
    this.theme();
  }

  update(): void {
    const { state } = this.ctx.kit;
    const frames = (this.frames = ribbonFrames(state.theta, RIBBON_AXIS, state.untwist, SAMPLES));
    const pos = this.positions;
    let r = 0;
    for (let i = 0; i <= SAMPLES; i++) {
      const x = WALL_X + ((BOX_X - WALL_X) * i) / SAMPLES;
      const wv = quat.rotate(frames[i], WIDTH);
      edge(pos, i, x, wv);
      if (i % RIB_EVERY === 0) edge(this.ribs, r++, x, wv);
    }
    this.ribbon.getAttribute('position').needsUpdate = true;
    this.ribLines.geometry.getAttribute('position').needsUpdate = true;
    this.box.set(frames[SAMPLES], [BOX_X, 0, 0]);
  }

  describe(): string {
    const { state } = this.ctx.kit;
    return describeBelt(state.theta, this.frames[SAMPLES] ?? quat.identity(), ribbonTwist(this.frames), state.untwist);
  }

  readout(): void {
    const { state } = this.ctx.kit;
    const box = this.frames[SAMPLES] ?? quat.identity();
    this.show(beltLines(state.theta, box, ribbonTwist(this.frames), state.untwist), beltNote(state.theta, state.untwist));
  }

  placeLabels(w: number, h: number): void {
    const { labels, stage } = this.ctx;
    labels.frame(stage.camera, w, h);
    for (const k of LABELS) labels.show(k, true);
    labels.at('wall', WALL_X, 1.35, 0);
    labels.at('box', BOX_X, 0.95, 0);
  }

  hide(): void {
    hideLabels(this.ctx, LABELS);
  }

  /** The main play: the box turns from 0 to 720°, the ribbon flat to start with. */
  play(): Animation {
    const { state } = this.ctx.kit;
    state.untwist = 0;
    return {
      seconds: 8,
      frame: (p) => {
        state.theta = Math.round(720 * p);
      },
    };
  }

  /** "풀기": u from 0 to 1 at ±360° or ±720° (null elsewhere: nothing to undo). */
  untwist(): Animation | null {
    const { state } = this.ctx.kit;
    if (beltPhase(state.theta) === 'twist') return null;
    const from = state.untwist >= 1 ? 1 : 0;
    return {
      seconds: 5,
      frame: (p) => {
        state.untwist = from === 1 ? 1 - p : p;
      },
    };
  }

  theme(): void {
    const c = this.ctx.kit.host.colors();
    this.edges.color.set(c.foreground);
    this.ctx.labels.set('wall', tr('벽', 'wall'), c.foreground);
    this.ctx.labels.set('box', tr('박스', 'box'), c.foreground);
  }
}
