// The cyclone practice's "Mover": a 3×3×3 box with its own axis lines, placed by a 4×4 matrix
// from src/math, and its shadow drawn the way the cyclone code does it: the same box squashed
// flat onto the ground plane (no shadow map: cheap on any GPU).
import {
  BoxGeometry,
  CustomBlending,
  Group,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  type ColorRepresentation,
  type Object3D,
} from 'three';
import type { Mat4 } from '../../../math';
import { mat4 } from '../../../math';
import { Arrow } from '../arrow';
import { AXIS_COLORS } from '../constants';
import { disposeObject } from '../dispose';

const FLATTEN = new Matrix4().makeScale(1, 0, 1).setPosition(0, 0.01, 0);

/** Places `obj` by the row-major transform `m` (v' = M v) from src/math, as cyclone's transformMatrix. */
export function setObjectMatrix(obj: Object3D, m: Mat4): void {
  obj.matrixAutoUpdate = false;
  obj.matrix.fromArray(mat4.toColumnMajor(m));
  obj.matrixWorldNeedsUpdate = true;
}

export class Mover {
  /** Holds the box and its axes; its matrix is set from a row-major Mat4. */
  readonly body = new Group();
  readonly shadow: Mesh;
  readonly box: Mesh;

  constructor(color: ColorRepresentation = '#e5534b', size = 3, axisLength = 3.2, opacity = 1) {
    const geometry = new BoxGeometry(size, size, size);
    this.box = new Mesh(geometry, new MeshLambertMaterial({ color, transparent: opacity < 1, opacity }));
    this.box.userData.hidesLetters = true; // an axis letter behind it is not shown (3d/stage.ts)
    this.body.add(this.box);
    AXIS_COLORS.forEach((c, i) => {
      const a = new Arrow(c, 0.05, 0.3);
      a.letter = `${'xyz'[i]}′`; // the box's own axes, primed as a rotated frame's are
      a.setXYZ(0, 0, 0, i === 0 ? axisLength : 0, i === 1 ? axisLength : 0, i === 2 ? axisLength : 0);
      this.body.add(a);
    });
    this.body.matrixAutoUpdate = false;
    // Blended in the opaque pass, before it (renderOrder −1): it darkens the ground and not the lines
    // that pass behind it, which on the dark background it would sink under 3:1.
    const shade = new MeshBasicMaterial({ color: 0x000000, opacity: 0.22, blending: CustomBlending, depthWrite: false });
    this.shadow = new Mesh(geometry, shade);
    this.shadow.renderOrder = -1;
    this.shadow.matrixAutoUpdate = false;
  }

  /** Adds box and shadow to `parent`. */
  addTo(parent: Group): this {
    parent.add(this.body, this.shadow);
    return this;
  }

  /** Places the mover by the row-major transform `m` (v' = M v), as cyclone's transformMatrix. */
  setMatrix(m: Mat4): void {
    setObjectMatrix(this.body, m);
    this.shadow.matrix.multiplyMatrices(FLATTEN, this.body.matrix);
    this.shadow.matrixWorldNeedsUpdate = true;
  }

  set visible(v: boolean) {
    this.body.visible = v;
    this.shadow.visible = v;
  }

  dispose(): void {
    disposeObject(this.body);
    disposeObject(this.shadow);
  }
}
