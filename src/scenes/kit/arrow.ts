// A solid arrow (shaft + head) that can be re-aimed every frame without allocating.
import { ConeGeometry, CylinderGeometry, Group, Mesh, MeshBasicMaterial, Quaternion, Vector3, type ColorRepresentation } from 'three';
import { disposeObject } from './dispose';

/** A point as plain numbers, e.g. a Vec3 from src/math. */
type Point = readonly [number, number, number];

const UP = new Vector3(0, 1, 0);
const scratchDir = new Vector3();
const scratchQ = new Quaternion();

export class Arrow extends Group {
  private readonly shaft: Mesh;
  private readonly head: Mesh;
  readonly material: MeshBasicMaterial;
  /** Where it was last aimed, in its parent's space (labels keep off the line between). */
  readonly from = new Vector3();
  readonly to = new Vector3();
  /** An axis's letter ('x', 'y′'…: its colour is the letter's), shown at its tip by the 3D stage: colour is not the only cue. */
  letter = '';

  constructor(
    color: ColorRepresentation,
    radius = 0.035,
    private readonly headLength = 0.22,
  ) {
    super();
    this.material = new MeshBasicMaterial({ color });
    this.shaft = new Mesh(new CylinderGeometry(radius, radius, 1, 12), this.material);
    this.head = new Mesh(new ConeGeometry(radius * 3, 1, 16), this.material);
    this.add(this.shaft, this.head);
  }

  /** Points the arrow from `from` to `to` (world units; vectors or [x, y, z]). A zero-length arrow hides. */
  set(from: Vector3 | Point, to: Vector3 | Point): this {
    if (!(from instanceof Vector3)) from = a.fromArray(from);
    if (!(to instanceof Vector3)) to = b.fromArray(to);
    this.from.copy(from);
    this.to.copy(to);
    scratchDir.subVectors(to, from);
    const len = scratchDir.length();
    this.visible = len > 1e-6;
    if (!this.visible) return this;
    scratchDir.divideScalar(len);
    const head = Math.min(this.headLength, len * 0.45);
    this.position.copy(from);
    this.quaternion.copy(scratchQ.setFromUnitVectors(UP, scratchDir));
    this.shaft.scale.set(1, len - head, 1);
    this.shaft.position.set(0, (len - head) / 2, 0);
    this.head.scale.set(1, head, 1);
    this.head.position.set(0, len - head / 2, 0);
    return this;
  }

  /** Same, from plain numbers. */
  setXYZ(fx: number, fy: number, fz: number, tx: number, ty: number, tz: number): this {
    return this.set(a.set(fx, fy, fz), b.set(tx, ty, tz));
  }

  /** From the origin to `to`. */
  fromOrigin(to: Vector3 | Point): this {
    return this.set(ORIGIN, to);
  }

  override dispose(): void {
    disposeObject(this);
  }
}

const a = new Vector3();
const b = new Vector3();
const ORIGIN = new Vector3();
