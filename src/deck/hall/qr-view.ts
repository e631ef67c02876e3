// The QR code dialog (loaded on first use): the page's own address encoded in the page (uqr, no
// request), drawn as one SVG path of dark modules, black on white in either theme for the
// cameras, with the address printed under it. It follows the address while open (slide changes
// and scene state written into the URL); Esc, Q or a click closes it.
import './qr.css';
import { encode } from 'uqr';
import type { KeyboardController } from '../keyboard';

/** Dark modules of `text` as SVG path data, and the code's size in modules (quiet zone included). */
export function qrPath(text: string): { d: string; size: number } {
  const qr = encode(text, { ecc: 'M', border: 4 });
  let d = '';
  qr.data.forEach((row, y) =>
    row.forEach((dark, x) => {
      if (dark) d += `M${x} ${y}h1v1h-1z`;
    }),
  );
  return { d, size: qr.size };
}

export class QrView {
  private readonly dialog: HTMLDialogElement;
  private readonly svg: SVGSVGElement;
  private readonly url: HTMLElement;
  private shownHref = '';
  private timer = 0;
  private releaseKeys: (() => void) | null = null;
  private readonly onClose = () => {
    window.clearInterval(this.timer);
    this.releaseKeys?.();
    this.releaseKeys = null;
    this.closed();
  };
  private readonly onClick = () => this.close();

  constructor(
    private readonly keyboard: KeyboardController,
    private readonly closed: () => void,
  ) {
    this.dialog = document.createElement('dialog');
    this.dialog.className = 'qr-dialog';
    this.dialog.dataset.qr = '';
    this.dialog.setAttribute('aria-labelledby', 'qr-title');
    this.dialog.innerHTML = `<h2 id="qr-title" class="qr-title">휴대폰 카메라로 스캔하면 지금 화면이 열립니다</h2>
      <svg class="qr-code" role="img" aria-label="지금 화면 주소의 QR 코드" shape-rendering="crispEdges"><rect width="100%" height="100%" fill="#fff"/><path fill="#000"/></svg>
      <p class="qr-url"></p>`;
    this.svg = this.dialog.querySelector('svg')!;
    this.url = this.dialog.querySelector('.qr-url')!;
    this.dialog.addEventListener('close', this.onClose);
    this.dialog.addEventListener('click', this.onClick);
    document.body.append(this.dialog);
  }

  show(): void {
    this.update();
    if (!this.dialog.open) this.dialog.showModal();
    // Esc closes the dialog itself; the deck must not also open its overview.
    this.releaseKeys ??= this.keyboard.intercept((e) => e.key === 'Escape');
    window.clearInterval(this.timer);
    this.timer = window.setInterval(() => this.update(), 400);
  }

  close(): void {
    if (this.dialog.open) this.dialog.close();
  }

  /** Encodes the address again if it has changed. */
  private update(): void {
    const href = location.href;
    if (href === this.shownHref) return;
    this.shownHref = href;
    const { d, size } = qrPath(href);
    this.svg.setAttribute('viewBox', `0 0 ${size} ${size}`);
    this.svg.querySelector('path')!.setAttribute('d', d);
    this.svg.dataset.text = href;
    this.url.textContent = href;
  }

  destroy(): void {
    window.clearInterval(this.timer);
    this.releaseKeys?.();
    this.dialog.removeEventListener('close', this.onClose);
    this.dialog.removeEventListener('click', this.onClick);
    this.dialog.remove();
  }
}
