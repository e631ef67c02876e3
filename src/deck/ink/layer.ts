// Ink layer: one SVG in the 1280×720 logical frame (viewBox), stretched over its parent: a slide's
// section, or the presenter's preview of the current slide. Each stroke is one filled <path>, kept
// across renders by stroke id, so a stroke that goes from live to finished keeps its element.
import { finishedPath, strokePath } from './render';
import type { Stroke } from './model';

const SVG = 'http://www.w3.org/2000/svg';

/** A stroke still being drawn, here or in another window. */
export interface LiveStroke extends Omit<Stroke, 'pts'> {
  pts: number[];
}

export class InkLayer {
  readonly svg: SVGSVGElement;
  private readonly paths = new Map<string, SVGPathElement>();
  /** The path data each element shows, so an unchanged stroke is not re-parsed. */
  private readonly shown = new WeakMap<SVGPathElement, string>();

  /** Appends the layer to `parent` (or leaves placing it to the caller). */
  constructor(parent: Element | null) {
    this.svg = document.createElementNS(SVG, 'svg');
    this.svg.setAttribute('viewBox', '0 0 1280 720');
    this.svg.setAttribute('preserveAspectRatio', 'none');
    this.svg.setAttribute('class', 'ink-layer');
    this.svg.setAttribute('aria-hidden', 'true');
    this.svg.dataset.ink = '';
    parent?.append(this.svg);
  }

  /** Shows `strokes` in order, then the `live` ones; strokes in `hidden` (being erased) are left out. */
  render(strokes: readonly Stroke[], live: Iterable<LiveStroke> = [], hidden: ReadonlySet<string> | null = null): void {
    const keep = new Set<string>();
    let i = 0;
    const place = (id: string, s: Omit<Stroke, 'pts'>, d: string, isLive: boolean) => {
      keep.add(id);
      let path = this.paths.get(id);
      if (!path) {
        path = document.createElementNS(SVG, 'path');
        this.paths.set(id, path);
      }
      if (this.shown.get(path) !== d) {
        path.setAttribute('d', d);
        this.shown.set(path, d);
      }
      path.setAttribute('class', `ink-${s.tool} ink-${s.color}`);
      path.toggleAttribute('data-live', isLive);
      path.dataset.id = id;
      if (this.svg.children[i] !== path) this.svg.insertBefore(path, this.svg.children[i] ?? null);
      i++;
    };
    for (const s of strokes) if (!hidden?.has(s.id)) place(s.id, s, finishedPath(s), false);
    for (const s of live) if (!keep.has(s.id)) place(s.id, s, strokePath(s, false), true);
    for (const [id, path] of this.paths) {
      if (keep.has(id)) continue;
      path.remove();
      this.paths.delete(id);
    }
  }

  destroy(): void {
    this.svg.remove();
    this.paths.clear();
  }
}
