// A direction parameter (a vec3 of the catalog) shown as two sliders, azimuth and elevation, and the
// conversions between the two. y is up (the 3D stage): azimuth φ about +y measured from +x toward
// −z, elevation ε above the xz plane (degrees); v = (cos ε cos φ, sin ε, −cos ε sin φ).
import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import { toDegrees, toRadians, vec, type Vec3 } from '../../../math';

/** The unit direction of slider angles (azimuth, elevation), in degrees. */
export function fromAzEl(azimuth: number, elevation: number): Vec3 {
  const a = toRadians(azimuth);
  const e = toRadians(elevation);
  const x = Math.cos(e) * Math.cos(a),
    y = Math.sin(e),
    z = -Math.cos(e) * Math.sin(a);
  // Exact zeros at the poles and on the axes (no 6e-17 residues in readouts).
  const clean = (c: number) => (Math.abs(c) < 1e-15 ? 0 : c);
  return [clean(x), clean(y), clean(z)];
}

/** The slider angles of direction v (any length); at a pole the azimuth is `keepAzimuth`. Zero v → (keepAzimuth, 0). */
export function toAzEl(v: Vec3, keepAzimuth = 0): { azimuth: number; elevation: number } {
  const len = vec.length(v);
  if (len === 0) return { azimuth: keepAzimuth, elevation: 0 };
  const h = Math.hypot(v[0], v[2]);
  const elevation = toDegrees(Math.atan2(v[1], h));
  const azimuth = h < 1e-12 * len ? keepAzimuth : toDegrees(Math.atan2(-v[2], v[0]));
  return { azimuth: azimuth + 0, elevation: elevation + 0 };
}

/**
 * Two sliders (azimuth −180…180°, elevation −90…90°, `step` degrees) for the direction `dir()`
 * reads; moving one calls `set` with the new unit direction. The vector keeps full precision: only
 * the sliders show rounded angles.
 */
export class DirectionSliders {
  private readonly angles = { az: 0, el: 0 };
  readonly controllers: readonly Controller[];

  constructor(gui: GUI, names: readonly [string, string], step: number, dir: () => Vec3, set: (d: Vec3) => void) {
    this.read(dir());
    const onChange = () => set(fromAzEl(this.angles.az, this.angles.el));
    this.controllers = [
      gui.add(this.angles, 'az', -180, 180, step).name(names[0]).decimals(1).onChange(onChange),
      gui.add(this.angles, 'el', -90, 90, step).name(names[1]).decimals(1).onChange(onChange),
    ];
  }

  /** The sliders' direction (unit). */
  get direction(): Vec3 {
    return fromAzEl(this.angles.az, this.angles.el);
  }

  /** The sliders' angles for direction `d`; at a pole the azimuth stays `keepAzimuth` (default: the slider's). */
  read(d: Vec3, keepAzimuth = this.angles.az): void {
    const { azimuth, elevation } = toAzEl(d, keepAzimuth);
    this.angles.az = azimuth;
    this.angles.el = elevation;
  }
}
