// The 2D scenes' drawing pieces: thick strokes (solid or dashed), filled sectors, dots, drag
// knobs, and aim() for arrows in the plane. All update in place (preallocated buffers): nothing
// is allocated while drawing. Each piece keeps its pixel size under the stage's zoom.
import {
  BufferAttribute,
  BufferGeometry,
  CircleGeometry,
  Group,
  Mesh,
  MeshBasicMaterial,
  type Color,
  type ColorRepresentation,
} from 'three';
import { disposeObject } from '../dispose';

/** The stage's zoom factor, shared with the pieces drawn on it (k = 2: twice as much world in view). */
export interface Zoom {
  k: number;
}

/** Writes the triangle (x0, y0), (x1, y1), (x2, y2) at layer z into `p` from index i (9 floats). */
function putTriangle(p: Float32Array, i: number, x0: number, y0: number, x1: number, y1: number, x2: number, y2: number, z: number): void {
  p[i] = x0;
  p[i + 1] = y0;
  p[i + 2] = z;
  p[i + 3] = x1;
  p[i + 4] = y1;
  p[i + 5] = z;
  p[i + 6] = x2;
  p[i + 7] = y2;
  p[i + 8] = z;
}

export interface StrokeOptions {
  /** Dash pattern in world units: [on, off]. */
  readonly dash?: readonly [number, number];
  readonly opacity?: number;
  /** Layer: larger z is drawn over smaller z. */
  readonly z?: number;
  /** Quads available (default: the number of points; dashes need more). */
  readonly maxQuads?: number;
  /** The stage's zoom: width and dashes keep their pixel size when the extent changes. */
  readonly zoom?: Zoom;
}

const scratchPts: number[] = [];

/** A thick polyline (or separate segments) in the z = 0 plane, optionally dashed; updated in place. Setting points never changes `visible`. */
export class Stroke extends Mesh<BufferGeometry, MeshBasicMaterial> {
  private readonly pos: Float32Array;
  private readonly maxQuads: number;
  private readonly dash: readonly [number, number] | null;
  private quads = 0;
  private readonly layer: number;
  private readonly zoom: Zoom | null;

  constructor(
    maxPoints: number,
    color: ColorRepresentation,
    public width: number,
    opts: StrokeOptions = {},
  ) {
    const maxQuads = opts.maxQuads ?? Math.max(1, maxPoints);
    const pos = new Float32Array(maxQuads * 18);
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(pos, 3));
    const opacity = opts.opacity ?? 1;
    super(geometry, new MeshBasicMaterial({ color, transparent: opacity < 1, opacity, depthWrite: opacity >= 1 }));
    this.pos = pos;
    this.maxQuads = maxQuads;
    this.dash = opts.dash && opts.dash[0] > 0 && opts.dash[1] >= 0 ? opts.dash : null;
    this.layer = opts.z ?? 0;
    this.zoom = opts.zoom ?? null;
    this.frustumCulled = false;
    geometry.setDrawRange(0, 0);
  }

  private begin(): void {
    this.quads = 0;
  }

  private quad(x0: number, y0: number, x1: number, y1: number): void {
    if (this.quads >= this.maxQuads) return;
    const dx = x1 - x0,
      dy = y1 - y0;
    const len = Math.hypot(dx, dy);
    if (len < 1e-12) return;
    const h = (this.width * (this.zoom?.k ?? 1)) / 2;
    // Extend both ends by half the width (square caps) so joints close when opaque.
    const ext = this.material.transparent ? 0 : h;
    const ux = dx / len,
      uy = dy / len;
    const ax = x0 - ux * ext,
      ay = y0 - uy * ext,
      bx = x1 + ux * ext,
      by = y1 + uy * ext;
    const nx = -uy * h,
      ny = ux * h;
    const z = this.layer;
    const i = this.quads * 18;
    putTriangle(this.pos, i, ax + nx, ay + ny, ax - nx, ay - ny, bx + nx, by + ny, z);
    putTriangle(this.pos, i + 9, bx + nx, by + ny, ax - nx, ay - ny, bx - nx, by - ny, z);
    this.quads++;
  }

  private end(): void {
    this.geometry.setDrawRange(0, this.quads * 6);
    (this.geometry.attributes.position as BufferAttribute).needsUpdate = true;
  }

  /** The polyline through `count` points (flat x, y pairs). */
  setPoints(pts: ArrayLike<number>, count: number): this {
    this.begin();
    if (!this.dash) {
      for (let k = 0; k + 1 < count; k++) this.quad(pts[2 * k], pts[2 * k + 1], pts[2 * k + 2], pts[2 * k + 3]);
    } else {
      const zoom = this.zoom?.k ?? 1;
      const on = this.dash[0] * zoom,
        period = (this.dash[0] + this.dash[1]) * zoom;
      let s = 0; // arc length at the segment start
      for (let seg = 0; seg + 1 < count; seg++) {
        const x0 = pts[2 * seg],
          y0 = pts[2 * seg + 1],
          x1 = pts[2 * seg + 2],
          y1 = pts[2 * seg + 3];
        const len = Math.hypot(x1 - x0, y1 - y0);
        if (len < 1e-12) continue;
        // Dashes k cover arc length [k·period, k·period + on]; cut each with [s, s + len].
        for (let k = Math.floor(s / period); k * period < s + len && this.quads < this.maxQuads; k++) {
          const a = Math.max(0, k * period - s),
            b = Math.min(len, k * period + on - s);
          if (b > a)
            this.quad(x0 + ((x1 - x0) * a) / len, y0 + ((y1 - y0) * a) / len, x0 + ((x1 - x0) * b) / len, y0 + ((y1 - y0) * b) / len);
        }
        s += len;
      }
    }
    this.end();
    return this;
  }

  /** Separate segments: `count` × (x0, y0, x1, y1). */
  setSegments(segs: ArrayLike<number>, count: number): this {
    this.begin();
    for (let k = 0; k < count; k++) this.quad(segs[4 * k], segs[4 * k + 1], segs[4 * k + 2], segs[4 * k + 3]);
    this.end();
    return this;
  }

  /** One segment. */
  setLine(x0: number, y0: number, x1: number, y1: number): this {
    scratchPts.length = 4;
    scratchPts[0] = x0;
    scratchPts[1] = y0;
    scratchPts[2] = x1;
    scratchPts[3] = y1;
    return this.setPoints(scratchPts, 2);
  }

  /** The arc of radius r about (cx, cy) from angle a0 to a1 (radians, either direction). */
  setArc(cx: number, cy: number, r: number, a0: number, a1: number, segments = 48): this {
    const n = Math.max(1, Math.min(segments, Math.ceil((Math.abs(a1 - a0) / (2 * Math.PI)) * segments) || 1));
    scratchPts.length = 2 * (n + 1);
    for (let k = 0; k <= n; k++) {
      const a = a0 + ((a1 - a0) * k) / n;
      scratchPts[2 * k] = cx + r * Math.cos(a);
      scratchPts[2 * k + 1] = cy + r * Math.sin(a);
    }
    return this.setPoints(scratchPts, n + 1);
  }

  /** A spiral from angle a0 to a1 whose radius goes from r0 to r1: a swept angle of more than one turn stays readable. */
  setSpiral(a0: number, a1: number, r0: number, r1: number, segments = 96): this {
    const n = Math.max(1, Math.min(segments, Math.ceil((Math.abs(a1 - a0) / (2 * Math.PI)) * 64)));
    scratchPts.length = 2 * (n + 1);
    for (let k = 0; k <= n; k++) {
      const s = k / n,
        a = a0 + (a1 - a0) * s,
        r = r0 + (r1 - r0) * s;
      scratchPts[2 * k] = r * Math.cos(a);
      scratchPts[2 * k + 1] = r * Math.sin(a);
    }
    return this.setPoints(scratchPts, n + 1);
  }

  override dispose(): void {
    disposeObject(this);
  }
}

/** A filled ring sector (r0 = 0: a pie slice) from angle a0 to a1, updated in place. */
export class Sector extends Mesh<BufferGeometry, MeshBasicMaterial> {
  private readonly pos: Float32Array;
  constructor(
    private readonly maxSegments: number,
    color: ColorRepresentation,
    opacity = 0.18,
    private readonly layer = -0.5,
  ) {
    const pos = new Float32Array(maxSegments * 18);
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(pos, 3));
    super(geometry, new MeshBasicMaterial({ color, transparent: true, opacity, depthWrite: false }));
    this.pos = pos;
    this.frustumCulled = false;
    geometry.setDrawRange(0, 0);
  }

  set(cx: number, cy: number, r0: number, r1: number, a0: number, a1: number): this {
    const n = Math.max(1, Math.min(this.maxSegments, Math.ceil((Math.abs(a1 - a0) / (2 * Math.PI)) * 96)));
    const z = this.layer;
    for (let k = 0; k < n; k++) {
      const b0 = a0 + ((a1 - a0) * k) / n;
      const b1 = a0 + ((a1 - a0) * (k + 1)) / n;
      const c0 = Math.cos(b0);
      const s0 = Math.sin(b0);
      const c1 = Math.cos(b1);
      const s1 = Math.sin(b1);
      const i = k * 18;
      putTriangle(this.pos, i, cx + r0 * c0, cy + r0 * s0, cx + r1 * c0, cy + r1 * s0, cx + r1 * c1, cy + r1 * s1, z);
      putTriangle(this.pos, i + 9, cx + r0 * c0, cy + r0 * s0, cx + r1 * c1, cy + r1 * s1, cx + r0 * c1, cy + r0 * s1, z);
    }
    this.geometry.setDrawRange(0, Math.abs(a1 - a0) > 1e-12 && r1 > r0 ? n * 6 : 0);
    (this.geometry.attributes.position as BufferAttribute).needsUpdate = true;
    return this;
  }

  override dispose(): void {
    disposeObject(this);
  }
}

/** A filled dot of radius r (world units). */
export class Dot extends Mesh<CircleGeometry, MeshBasicMaterial> {
  constructor(
    r: number,
    color: ColorRepresentation,
    z = 0.5,
    opacity = 1,
    private readonly zoom: Zoom | null = null,
  ) {
    super(new CircleGeometry(r, 24), new MeshBasicMaterial({ color, transparent: opacity < 1, opacity, depthWrite: opacity >= 1 }));
    this.position.z = z;
  }
  at(x: number, y: number): this {
    this.position.x = x;
    this.position.y = y;
    if (this.zoom) this.scale.setScalar(this.zoom.k);
    return this;
  }
  override dispose(): void {
    disposeObject(this);
  }
}

/** A drag knob: a coloured ring with a background-coloured middle, so it reads as "grab here". */
export class Knob extends Group {
  private readonly ring: Dot;
  private readonly hole: Dot;
  constructor(
    /** Radius, world units at zoom 1 (labels keep clear of it). */
    readonly radius: number,
    color: ColorRepresentation,
    background: Color,
    z = 0.8,
    readonly zoom: Zoom | null = null,
  ) {
    super();
    const r = radius;
    this.ring = new Dot(r, color, z, 1, zoom);
    this.hole = new Dot(r * 0.55, background, z + 0.01, 1, zoom);
    this.add(this.ring, this.hole);
  }
  at(x: number, y: number): this {
    this.ring.at(x, y);
    this.hole.at(x, y);
    return this;
  }
  /** Where the knob is (world x, y), into `out`: a drag handle's pos. */
  pos(out: number[]): void {
    out[0] = this.ring.position.x;
    out[1] = this.ring.position.y;
  }
  setBackground(c: Color): void {
    this.hole.material.color.copy(c);
  }
  setColor(c: ColorRepresentation): void {
    this.ring.material.color.set(c);
  }
  override dispose(): void {
    disposeObject(this);
  }
}

/** Aims `arrow` (kit/arrow.ts) in the plane from (x0, y0) to (x1, y1) at layer z. */
export function aim(
  arrow: {
    setXYZ(fx: number, fy: number, fz: number, tx: number, ty: number, tz: number): unknown;
    scale: { setScalar(k: number): unknown };
  },
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  z = 0.5,
  zoom: Zoom | null = null,
): void {
  // With a zoom k the arrow is drawn k times larger (radius and head keep their pixel size), so
  // its local length is the world length / k.
  const k = zoom?.k ?? 1;
  arrow.scale.setScalar(k);
  arrow.setXYZ(x0, y0, z, x0 + (x1 - x0) / k, y0 + (y1 - y0) / k, z);
}
