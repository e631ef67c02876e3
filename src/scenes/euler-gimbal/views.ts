// The demos of `euler-gimbal`, one view each: none (the gimbal alone), lock (a lock pose kept
// locked when the order changes), equivalence (ZYX Euler (90, 90, 90) and (0, 90, 0): ghost + solid
// and the matrix equality) and ghost (x-y-z Euler == z-y-x Fixed: a ghost driven by the converted
// angles). All draw the shared figure; the two ghost views add the equation under the readout.
import type { View } from '../kit/views';
import type { SceneKit } from '../kit/scene';
import { renderTex, setProse, texBlock } from '../kit/tex';
import { fmt } from '../kit/format';
import { euler, toRadians, type Mat3, type Vec3 } from '../../math';
import { demoAngles, EQUIVALENCE, lockPose, sameOrientationPairs, type Ghost } from './logic';
import type { GimbalFigure } from './figure';
import { anglesText, kindName, texSide } from './text';
import { tr } from '../../i18n/text';

type Kit = SceneKit<'euler-gimbal'>;

/** A demo's view; `enter` runs when the demo is picked in the menu (after any step-through stopped). */
export interface DemoView extends View {
  enter(): void;
}

/** Sets the sliders to the lock pose of the order: the middle angle at its singularity (90° Tait-Bryan, 0° proper). */
export function applyLockPose(kit: Kit): void {
  const s = kit.state;
  [s.a0, s.a1, s.a2] = lockPose(s.order, [s.a0, s.a1, s.a2]);
}

const maxDiff = (a: Mat3, b: Mat3): number => Math.max(...a.map((x, i) => Math.abs(x - b[i])));
const rad = (v: Vec3): Vec3 => [toRadians(v[0]), toRadians(v[1]), toRadians(v[2])];

/** The gimbal alone. */
export class FreeView implements DemoView {
  constructor(
    protected readonly fig: GimbalFigure,
    protected readonly kit: Kit,
  ) {}
  enter(): void {
    this.kit.changed();
  }
  update(): void {
    this.fig.draw();
  }
  readout(): void {}
}

/** Sets the sliders to what picking `demo` in the menu shows (logic.ts demoAngles). */
function applyDemoAngles(kit: Kit): void {
  const s = kit.state;
  [s.a0, s.a1, s.a2] = demoAngles(s.demo, s.order, [s.a0, s.a1, s.a2]);
}

/** A lock pose (the scene keeps it locked when the order changes). */
export class LockView extends FreeView {
  override enter(): void {
    applyDemoAngles(this.kit);
    this.kit.changed();
  }
}

/** The ghost's equation under the readout: one element, shown by whichever ghost view is current. */
export class GhostPanel {
  readonly element: HTMLElement;
  readonly tex: HTMLElement;
  readonly caption: HTMLElement;
  constructor(readout: HTMLElement) {
    this.tex = texBlock(readout, ' ');
    this.caption = this.tex.previousElementSibling as HTMLElement;
    this.element = this.tex.parentElement as HTMLElement;
  }
}

/** A ghost airplane beside the solid one, and the equation R(solid) = R(ghost) (or ≠) under the readout. */
abstract class GhostView extends FreeView {
  constructor(
    fig: GimbalFigure,
    kit: Kit,
    private readonly ghostPanel: GhostPanel,
    private readonly startPlay: () => void,
  ) {
    super(fig, kit);
  }

  override update(): void {
    this.ghostPanel.element.hidden = false;
    super.update();
  }

  hide(): void {
    this.ghostPanel.element.hidden = true;
  }

  /** The caption over the equation; `playing` during the step-through. */
  protected abstract captionText(g: Ghost, diff: number, playing: boolean): string;

  /** Shows the demo by playing the step-through. */
  override enter(): void {
    this.kit.changed();
    this.startPlay();
  }

  override readout(): void {
    const { fig, kit } = this;
    const g = fig.model.ghost;
    if (!g) return;
    const s = kit.state;
    const a = fig.angles();
    const ga = fig.ghostDrawn ?? g.angles;
    // Compare what is drawn now (both sides partial during the step-through).
    const diff = maxDiff(fig.modelOf(a).R, euler.toMat3(rad(ga), g.order, g.kind));
    setProse(this.ghostPanel.caption, this.captionText(g, diff, fig.ghostDrawn !== null));
    renderTex(this.ghostPanel.tex, `${texSide(s.order, s.kind, a)} ${diff <= 1e-9 ? '=' : '\\neq'} ${texSide(g.order, g.kind, ga)}`);
  }

  /** "ghost = XYZ Fixed (…): 같은 행렬 ✓" (or how far apart they still are). */
  protected ghostCaption(g: Ghost, diff: number, playing: boolean): string {
    const verdict =
      diff <= 1e-9
        ? tr('같은 행렬 ✓', 'the same matrix ✓')
        : tr(`아직 다름 (최대 차이 ${fmt(diff, 3)})`, `still different (largest difference ${fmt(diff, 3)})`);
    return `ghost = ${g.order} ${kindName(g.kind)} ${anglesText(g.angles)}${playing ? tr(', 단계별 재생 중', ', playing step by step') : ''}: ${verdict}`;
  }
}

/** The order/kind pairs for which (90, 90, 90) = (0, 90, 0), from the math: "ZYX Euler, XYZ Fixed, …". */
const EQUIVALENT_IN = sameOrientationPairs(EQUIVALENCE.from, EQUIVALENCE.to)
  .map((p) => `${p.order} ${kindName(p.kind)}`)
  .join(', ');

/** ZYX Euler (90, 90, 90) = (0, 90, 0): picking it sets (90, 90, 90); the ghost is (0, 90, 0) in the same order and kind. */
export class EquivalenceView extends GhostView {
  override enter(): void {
    applyDemoAngles(this.kit);
    super.enter();
  }

  protected captionText(g: Ghost, diff: number, playing: boolean): string {
    if (playing) return this.ghostCaption(g, diff, playing);
    const s = this.kit.state;
    const name = `${s.order} ${kindName(s.kind)}`;
    return diff <= 1e-9
      ? tr(
          `${name}: 두 각도가 같은 orientation (최대 차이 ${fmt(diff, 3)}) ✓`,
          `${name}: both angle triples give the same orientation (largest difference ${fmt(diff, 3)}) ✓`,
        )
      : tr(
          `${name}: 다른 orientation (최대 차이 ${fmt(diff, 3)}). $(90^\\circ, 90^\\circ, 90^\\circ) = (0^\\circ, 90^\\circ, 0^\\circ)$ 이 성립하는 것: ${EQUIVALENT_IN}`,
          `${name}: a different orientation (largest difference ${fmt(diff, 3)}). $(90^\\circ, 90^\\circ, 90^\\circ) = (0^\\circ, 90^\\circ, 0^\\circ)$ holds for: ${EQUIVALENT_IN}`,
        );
  }
}

/** x-y-z Euler == z-y-x Fixed: the ghost is the other kind, by the converted angles. */
export class KindGhostView extends GhostView {
  protected captionText(g: Ghost, diff: number, playing: boolean): string {
    return this.ghostCaption(g, diff, playing);
  }
}
