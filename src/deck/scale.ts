// Scale controller: the slides have one logical size, scaled to fit the window, as reveal.js and
// Slidev do. A 16:9 frame (1280 × 720) for wide windows; a window nearer 4:3 (a hall's old
// projector) gets the same slides laid out in a 1024 × 768 frame, so its height is used and
// nothing the audience reads shrinks below its projector size (letterboxing 16:9 into 1024 px
// would show the 16 px scene text at 13 px). Print is always the 16:9 page. The factor goes into
// `--slide-scale`, the frame into the page's `data-frame` (the stylesheet sets its size: the overview and print
// read it too).
import { hasMode, onMode } from './shell';

/** The 16:9 frame: ink and pointer positions are kept in it (the 4:3 frame maps onto it). */
export const SLIDE_WIDTH = 1280;
export const SLIDE_HEIGHT = 720;

/** The logical frames (CSS px), by name; base.css sets the sizes of `data-frame="tall"`. */
export const FRAMES = { wide: { width: SLIDE_WIDTH, height: SLIDE_HEIGHT }, tall: { width: 1024, height: 768 } } as const;
export type FrameName = keyof typeof FRAMES;

/** Windows narrower than 3:2 get the 4:3 frame (16:10 laptops keep 16:9 at full width). */
const TALL_BELOW = 1.5;

/** The frame for a `w` × `h` window (the print layout is always wide; the phone's reading layout has none). */
export function frameFor(w: number, h: number, flat: boolean): FrameName {
  return !flat && h > 0 && w / h < TALL_BELOW ? 'tall' : 'wide';
}

export class ScaleController {
  private readonly onResize = () => this.fit();
  private readonly offMode: () => void;
  private frame: FrameName | null = null;

  /** `onFrame` runs after the frame changes (slides laid out anew: their fit must be measured again). */
  constructor(
    private readonly root: HTMLElement,
    private readonly onFrame: (frame: FrameName) => void = () => {},
  ) {
    window.addEventListener('resize', this.onResize);
    this.offMode = onMode((mode) => (mode === 'print' || mode === 'read') && this.fit());
    this.fit();
  }

  fit(): void {
    const frame = frameFor(window.innerWidth, window.innerHeight, hasMode('print') || hasMode('read'));
    const { width, height } = FRAMES[frame];
    const s = Math.min(window.innerWidth / width, window.innerHeight / height);
    this.root.style.setProperty('--slide-scale', String(Math.max(0.1, s)));
    if (frame === this.frame) return;
    const first = this.frame === null;
    this.frame = frame;
    const html = document.documentElement;
    if (frame === 'tall') html.dataset.frame = frame;
    else delete html.dataset.frame;
    if (!first) this.onFrame(frame);
  }

  destroy(): void {
    window.removeEventListener('resize', this.onResize);
    this.offMode();
    this.root.style.removeProperty('--slide-scale');
    delete document.documentElement.dataset.frame;
    if (!this.root.style.length) this.root.removeAttribute('style');
  }
}
