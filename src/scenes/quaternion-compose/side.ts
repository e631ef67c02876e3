// One half of the `quaternion-compose` scene: a box turned by one order of the two rotations, the
// ghost of its state before the step being turned, the arc of that step with an arrowhead, and the
// step's label ("Y축 45°") at the middle of the arc.
import {
  ConeGeometry,
  LineBasicMaterial,
  Mesh,
  MeshBasicMaterial,
  Quaternion,
  Vector3,
  type EdgesGeometry,
  type Group,
  LineSegments,
  type Line,
} from 'three';
import { Mover, setObjectMatrix } from '../kit/3d/mover';
import { polyline, setPoints } from '../kit/3d/lines';
import { AXIS_X, AXIS_Y } from '../kit/constants';
import { fmtDeg } from '../kit/format';
import { ARC_POINTS, stepArc, type ComposeSide } from './logic';
import { tr } from '../../i18n/text';

const UP = new Vector3(0, 1, 0);
const BOX_COLORS = ['#f3b27a', '#c4b0f0'] as const;

/** What both halves share: the ghost's edges and material, the arrowhead's cone. */
export interface SideParts {
  readonly ghostGeometry: EdgesGeometry;
  readonly ghostMaterial: LineBasicMaterial;
  readonly headGeometry: ConeGeometry;
}

export class BoxSide {
  readonly mover: Mover;
  /** Where the step's label sits (the middle of its arc), set by update(). */
  readonly anchor = new Vector3();
  /** The step's label text ('' at step 0) and colour. */
  label = '';
  labelColor = AXIS_Y;
  private readonly ghost: LineSegments;
  private readonly arcMaterial = new LineBasicMaterial({ color: AXIS_Y });
  private readonly arc: Line = polyline(ARC_POINTS, this.arcMaterial);
  private readonly headMaterial = new MeshBasicMaterial({ color: AXIS_Y });
  private readonly head: Mesh;
  private readonly dir = new Vector3();
  private readonly q3 = new Quaternion();
  private s: ComposeSide | null = null;

  constructor(index: 0 | 1, root: Group, parts: SideParts) {
    this.mover = new Mover(BOX_COLORS[index]).addTo(root);
    this.ghost = new LineSegments(parts.ghostGeometry, parts.ghostMaterial);
    this.ghost.matrixAutoUpdate = false;
    this.head = new Mesh(parts.headGeometry, this.headMaterial);
    root.add(this.ghost, this.arc, this.head);
  }

  /** The box, ghost and arc for side `s` of the model. */
  update(s: ComposeSide): void {
    this.s = s;
    this.mover.setMatrix(s.matrix);
    setObjectMatrix(this.ghost, s.beforeMatrix);
    const a = s.active;
    this.label = a ? tr(`${a.axis.toUpperCase()}축 `, `${a.axis.toUpperCase()} `) + fmtDeg(a.deg, a.deg % 1 ? 1 : 0) : '';
    this.labelColor = a?.axis === 'x' ? AXIS_X : AXIS_Y;
    if (!a || a.deg <= 0.01) return;
    const arc = stepArc(a.axis, a.deg);
    setPoints(this.arc, arc.points);
    const color = a.axis === 'x' ? AXIS_X : AXIS_Y;
    this.arcMaterial.color.set(color);
    this.headMaterial.color.set(color);
    const end = arc.points[arc.points.length - 1];
    this.head.position.set(end[0], end[1], end[2]);
    this.head.quaternion.copy(this.q3.setFromUnitVectors(UP, this.dir.set(...arc.endTangent).normalize()));
    const mid = stepArc(a.axis, a.deg / 2).points[ARC_POINTS - 1];
    this.anchor.set(mid[0] * 1.22, mid[1] + (a.axis === 'y' ? 0.7 : 0.1), mid[2] * 1.22);
  }

  /** Shows this half's objects (`on`: the half being drawn) or hides them. */
  show(on: boolean): void {
    const a = this.s?.active ?? null;
    this.mover.visible = on;
    this.ghost.visible = on && a !== null;
    this.arc.visible = this.head.visible = on && a !== null && a.deg > 0.01;
  }

  /** True while a step is shown (the label has somewhere to be). */
  get active(): boolean {
    return this.s?.active != null;
  }
}
