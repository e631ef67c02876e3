// Scale controller: the slides have one logical size (1280 × 720, 16:9) and are scaled to fit the
// window, as reveal.js and Slidev do. The factor goes into `--slide-scale` for the stylesheet.
export const SLIDE_WIDTH = 1280;
export const SLIDE_HEIGHT = 720;

export class ScaleController {
  private readonly onResize = () => this.fit();

  constructor(private readonly root: HTMLElement) {
    window.addEventListener('resize', this.onResize);
    this.fit();
  }

  fit(): void {
    const s = Math.min(window.innerWidth / SLIDE_WIDTH, window.innerHeight / SLIDE_HEIGHT);
    this.root.style.setProperty('--slide-scale', String(Math.max(0.1, s)));
  }

  destroy(): void {
    window.removeEventListener('resize', this.onResize);
    this.root.style.removeProperty('--slide-scale');
    if (!this.root.style.length) this.root.removeAttribute('style');
  }
}
