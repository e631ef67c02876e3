// The plot under the `spline-paths` numbers: |dp/dt| and |ω| over t (each scaled to its own
// maximum, named in the legend), dashed lines at the keys and joints, a marker at the box's t.
import type { SceneKit } from '../kit/scene';
import { ACCENT, PURPLE } from '../kit/constants';
import { plotOverT, type Plot } from '../kit/plot';
import { fmt } from '../kit/format';
import { innerKeys, joints, speedProfile, type Pose, type SpeedProfile } from './logic';
import { DIGITS } from './text';
import type { SplineShape } from './figure';
import type { OrientKind } from './logic';
import { tr } from '../../i18n/text';

/** Height of the plot in the readout, CSS px. */
const HEIGHT = 88;
const scaled = (v: readonly number[], max: number) => v.map((x) => (max > 0 ? x / max : 0));

export class SpeedPlot {
  private readonly plot: Plot;
  private profile: SpeedProfile | null = null;

  constructor(private readonly kit: SceneKit<'spline-paths'>) {
    this.plot = kit.own(
      plotOverT(kit.host.readout, [
        { key: 'speed', color: ACCENT, label: '' },
        { key: 'angular', color: PURPLE, label: '', dash: '4 2' },
      ]),
    );
    this.plot.setY(0, 1.05, []);
  }

  /** The profile of the curve and orientation choice over the keyframes. */
  draw(s: SplineShape, orient: OrientKind): void {
    const p = (this.profile = speedProfile(s.curve, s.points, s.tangents, orient));
    const n = s.points.length;
    // Keys and joints are sampled on both sides: a jump is drawn as a jump.
    this.plot.setSeries('speed', scaled(p.speed, p.maxSpeed), p.t.length, p.t);
    this.plot.setSeries('angular', scaled(p.angular, p.maxAngular), p.t.length, p.t);
    this.plot.setXMarks([...new Set([...joints(s.curve, n), ...innerKeys(n)])]);
    this.plot.setLegend('speed', tr(`|dp/dt| 최대 ${fmt(p.maxSpeed, DIGITS)}`, `|dp/dt| max ${fmt(p.maxSpeed, DIGITS)}`));
    this.plot.setLegend('angular', tr(`|ω| 최대 ${fmt(p.maxAngular, 0)}°/t`, `|ω| max ${fmt(p.maxAngular, 0)}°/t`));
  }

  /** The marker and the dots at the box's t. */
  mark(pose: Pose): void {
    const p = this.profile;
    if (!p) return;
    this.plot.setMarker(pose.t, {
      speed: p.maxSpeed > 0 ? pose.speed / p.maxSpeed : 0,
      angular: p.maxAngular > 0 ? pose.angularSpeed / p.maxAngular : 0,
    });
  }

  /** Fits the plot to the readout's width (call before drawing a frame). */
  fit(): void {
    this.plot.placeInline(Math.max(120, this.kit.host.readout.clientWidth - 4), HEIGHT);
  }
}
