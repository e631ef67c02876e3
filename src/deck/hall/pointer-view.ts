// Pictures of the pointer (loaded on first use by the pointer controller). In the audience
// window: the laser dot `[data-laser]`, its trail (a canvas; the last second of positions, fading;
// none with prefers-reduced-motion) and the spotlight (everything dimmed but a circle). In the
// presenter window: an echo of the dot (and of the spotlight's circle) over the preview.
import './pointer.css';
import { clientPoint } from '../frame';
import { setMode } from '../shell';
import type { PointerState } from './pointer';

const TRAIL_MS = 1000;
/** The spotlight's radius in logical px. */
const SPOT_RADIUS = 150;

export class PointerView {
  private readonly dot: HTMLElement;
  private readonly trail: HTMLCanvasElement | null;
  private readonly spot: HTMLElement | null;
  private readonly echo: HTMLElement | null;
  private readonly points: { x: number; y: number; t: number }[] = [];
  private readonly reduce = matchMedia('(prefers-reduced-motion: reduce)');
  private last: PointerState = { laser: false, spot: false, pos: null };
  private frame = 0;
  private readonly removeEcho: (() => void) | null = null;
  private readonly onResize = () => this.render(this.last);

  constructor(
    private readonly box: () => Element | null,
    overlay: ((el: Element) => () => void) | null,
  ) {
    const el = (cls: string) => Object.assign(document.createElement('div'), { className: cls, hidden: true });
    this.dot = el('laser-dot');
    this.dot.dataset.laser = '';
    this.dot.setAttribute('aria-hidden', 'true');
    if (overlay) {
      // Presenter: the dot lives over the preview, in % of its box.
      this.echo = el('pointer-echo');
      this.echo.setAttribute('aria-hidden', 'true');
      this.echo.append(this.dot);
      this.removeEcho = overlay(this.echo);
      this.trail = null;
      this.spot = null;
      return;
    }
    this.echo = null;
    this.spot = el('spotlight');
    this.trail = Object.assign(document.createElement('canvas'), { className: 'laser-trail' });
    this.trail.setAttribute('aria-hidden', 'true');
    document.body.append(this.spot, this.trail, this.dot);
    window.addEventListener('resize', this.onResize);
  }

  render(state: PointerState): void {
    this.last = { ...state, pos: state.pos && { ...state.pos } };
    const { laser, spot, pos } = state;
    setMode('laser', laser);
    if (this.echo) return this.renderEcho(state);
    const box = this.box();
    const at = box && pos ? clientPoint(box, pos.x, pos.y) : null;
    this.dot.hidden = !(laser && at);
    if (at && laser) {
      this.dot.style.transform = `translate(${at.x}px, ${at.y}px) scale(${at.scale})`;
      if (!this.reduce.matches) this.points.push({ x: at.x, y: at.y, t: performance.now() });
    }
    if (!laser) this.points.length = 0;
    this.renderSpot(spot, box);
    this.frame ||= requestAnimationFrame(() => this.drawTrail());
  }

  private renderEcho({ laser, spot, pos }: PointerState): void {
    const echo = this.echo!;
    echo.hidden = !(pos && (laser || spot));
    echo.classList.toggle('is-spot', spot);
    this.dot.hidden = !laser;
    if (pos) {
      echo.style.left = `${(pos.x / 1280) * 100}%`;
      echo.style.top = `${(pos.y / 720) * 100}%`;
    }
    const box = this.box();
    if (spot && box) echo.style.setProperty('--ring', `${(box.getBoundingClientRect().width * 2 * SPOT_RADIUS) / 1280}px`);
  }

  private renderSpot(on: boolean, box: Element | null): void {
    const spot = this.spot!;
    spot.hidden = !on || !box;
    if (spot.hidden || !box) return;
    const pos = this.last.pos ?? { x: 640, y: 360 };
    const at = clientPoint(box, pos.x, pos.y);
    spot.style.setProperty('--spot-x', `${at.x}px`);
    spot.style.setProperty('--spot-y', `${at.y}px`);
    spot.style.setProperty('--spot-r', `${SPOT_RADIUS * at.scale}px`);
  }

  /** Draws the trail's last second, fading with age; runs only while there is a trail. */
  private drawTrail(): void {
    this.frame = 0;
    const c = this.trail!;
    const now = performance.now();
    while (this.points.length && now - this.points[0].t > TRAIL_MS) this.points.shift();
    if (c.width !== innerWidth || c.height !== innerHeight) Object.assign(c, { width: innerWidth, height: innerHeight });
    const g = c.getContext('2d');
    if (!g) return;
    g.clearRect(0, 0, c.width, c.height);
    const p = this.points;
    const scale = this.box() ? clientPoint(this.box()!, 0, 0).scale : 1;
    g.lineCap = 'round';
    for (let i = 1; i < p.length; i++) {
      const life = 1 - (now - p[i].t) / TRAIL_MS;
      g.strokeStyle = `rgba(255, 40, 40, ${(0.8 * life).toFixed(3)})`;
      g.lineWidth = Math.max(1, 10 * life * scale);
      g.beginPath();
      g.moveTo(p[i - 1].x, p[i - 1].y);
      g.lineTo(p[i].x, p[i].y);
      g.stroke();
    }
    if (p.length) this.frame = requestAnimationFrame(() => this.drawTrail());
  }

  destroy(): void {
    cancelAnimationFrame(this.frame);
    window.removeEventListener('resize', this.onResize);
    setMode('laser', false);
    this.removeEcho?.();
    this.dot.remove();
    this.trail?.remove();
    this.spot?.remove();
  }
}
