// One way of turning the box in `rotate-about-point`: its box (the cyclone Mover with the corner
// edge marked), the arc that shows what swings where, the vertical it turns about, and its labels.
// The scene has two: m2·m = R·T (about the origin) and [R | t] = T·R (about the box's centre).
import {
  BoxGeometry,
  CylinderGeometry,
  EdgesGeometry,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  type Line,
} from 'three';
import { Mover } from '../kit/3d/mover';
import { polyline, setPoints } from '../kit/3d/lines';
import type { LabelLayer } from '../kit/labels';
import type { Vec3 } from '../../math';
import { ARC_POINTS, CORNER_LOCAL, HALF } from './logic';

const CORNER_COLOR = '#24292f';

/** The corner-edge marker (the "왼쪽 아래 꼭짓점" seen from above: the vertical edge at x = z = −1.5), one geometry for all boxes. */
export class CornerMarker {
  private readonly geometry = new CylinderGeometry(0.08, 0.08, 2 * HALF + 0.06, 10);
  private readonly material = new MeshBasicMaterial({ color: CORNER_COLOR });

  /** Adds a marker to `parent` (a box's own frame). */
  addTo(parent: Group): void {
    const c = new Mesh(this.geometry, this.material);
    c.position.set(CORNER_LOCAL[0], 0, CORNER_LOCAL[2]);
    parent.add(c);
  }
}

/** The box after m only (translated, not rotated): a faint fill and its edges. */
export function ghostBox(corner: CornerMarker, edgeColor: string): { group: Group; edges: LineBasicMaterial } {
  const group = new Group();
  group.matrixAutoUpdate = false;
  const box = new BoxGeometry(2 * HALF, 2 * HALF, 2 * HALF);
  const fill = new MeshLambertMaterial({ color: '#8c959f', transparent: true, opacity: 0.18, depthWrite: false });
  const edges = new LineBasicMaterial({ color: edgeColor });
  group.add(new Mesh(box, fill), new LineSegments(new EdgesGeometry(box), edges));
  corner.addTo(group);
  return { group, edges };
}

/** The arcs are drawn just above the boxes' top faces (y = 1.5), where they are not hidden. */
const ARC_Y = HALF + 0.04;
/** The pivot line runs from y = −2 to y = 2.8. */
const PIVOT_Y: readonly [number, number] = [-2, 2.8];

export class Way {
  readonly mover: Mover;
  readonly arc: Line;
  readonly pivot: Line;
  private readonly lifted: [number, number, number][] = Array.from({ length: ARC_POINTS }, () => [0, 0, 0]);
  private readonly ends: [number, number, number][] = [
    [0, 0, 0],
    [0, 0, 0],
  ];

  constructor(
    color: string,
    lineColor: string,
    corner: CornerMarker,
    private readonly labels: LabelLayer,
    /** This way's label keys (shown with it). */
    private readonly keys: readonly string[],
  ) {
    this.mover = new Mover(color);
    corner.addTo(this.mover.body);
    this.mover.shadow.visible = false; // the box straddles the ground (y from −1.5 to 1.5, as in the slide code)
    this.arc = polyline(ARC_POINTS, new LineBasicMaterial({ color: lineColor }));
    this.pivot = polyline(2, new LineBasicMaterial({ color: lineColor }));
  }

  /** Shows or hides this way. */
  show(on: boolean): void {
    this.mover.body.visible = this.arc.visible = this.pivot.visible = on;
    for (const k of this.keys) this.labels.show(k, on);
  }

  /** The arc through `points` (lifted to the top faces) and the vertical pivot through (x, z). */
  set(points: readonly Vec3[], pivotX: number, pivotZ: number): void {
    points.forEach((p, i) => {
      const d = this.lifted[i];
      d[0] = p[0];
      d[1] = ARC_Y;
      d[2] = p[2];
    });
    setPoints(this.arc, this.lifted);
    this.ends.forEach((e, i) => {
      e[0] = pivotX;
      e[1] = PIVOT_Y[i];
      e[2] = pivotZ;
    });
    setPoints(this.pivot, this.ends);
  }
}
