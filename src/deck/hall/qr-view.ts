// The QR code dialog (loaded on first use): the page's own address encoded in the page (uqr, no
// request), drawn as one SVG path of dark modules, black on white in either theme for the
// cameras, with the address printed under it. It follows the address while open (slide changes
// and scene state written into the URL); Esc, Q or a click closes it. An address too long for a
// code never throws: when its scene state (`?…` after `#/N`) is what makes it long, the code holds
// the slide's address alone and the dialog says so; when even that is too long, only a message.
import './qr.css';
import { encode } from 'uqr';
import type { KeyboardController } from '../keyboard';
import { tr } from '../../i18n/text';

/**
 * The most UTF-8 bytes a code holds: uqr at error-correction level M, version 40, in byte mode
 * (an address always has lower-case letters, so it is never numeric or alphanumeric). Measured:
 * 2,331 bytes encode, 2,332 throw "Data too long" (tests/deck/qr.test.ts).
 */
export const QR_MAX_BYTES = 2331;

const bytes = (text: string): number => new TextEncoder().encode(text).length;

/** Dark modules of `text` as SVG path data, and the code's size in modules (quiet zone included); null when `text` is too long for a code. */
export function qrPath(text: string): { d: string; size: number } | null {
  if (bytes(text) > QR_MAX_BYTES) return null;
  let qr;
  try {
    qr = encode(text, { ecc: 'M', border: 4 });
  } catch {
    return null; // the encoder's own limit, whatever it is (the check above should have caught it)
  }
  let d = '';
  qr.data.forEach((row, y) =>
    row.forEach((dark, x) => {
      if (dark) d += `M${x} ${y}h1v1h-1z`;
    }),
  );
  return { d, size: qr.size };
}

/** What the dialog shows for an address: the whole address, the slide's address alone, or no code. */
export type QrContent =
  | { readonly state: 'full' | 'short'; readonly text: string; readonly d: string; readonly size: number }
  | { readonly state: 'none'; readonly bytes: number };

/** `href` without its scene state (`…#/N?k=v&…` → `…#/N`), or null when it has none. */
export function withoutSceneState(href: string): string | null {
  const m = /^([^#]*#\/[^?]*)\?/.exec(href);
  return m ? m[1] : null;
}

/** The code for `href`; never throws. */
export function qrContent(href: string): QrContent {
  const full = qrPath(href);
  if (full) return { state: 'full', text: href, ...full };
  const short = withoutSceneState(href);
  const code = short === null ? null : qrPath(short);
  if (short !== null && code) return { state: 'short', text: short, ...code };
  return { state: 'none', bytes: bytes(href) };
}

const TITLE = {
  full: tr('휴대폰 카메라로 스캔하면 지금 화면이 열립니다', 'Scan with a phone camera to open this view'),
  short: tr('휴대폰 카메라로 스캔하면 이 슬라이드가 열립니다', 'Scan with a phone camera to open this slide'),
  none: tr('주소가 너무 길어 QR 코드로 만들 수 없습니다', 'The address is too long for a QR code'),
} as const;
const CLASS_TITLE = tr(
  '휴대폰 카메라로 스캔하면 수업에 들어옵니다: 내 화면이 강의를 따라갑니다',
  'Scan with a phone camera to join the class: your screen follows the lecture',
);
const LABEL = {
  full: tr('지금 화면 주소의 QR 코드', 'QR code of this view’s address'),
  short: tr('이 슬라이드 주소의 QR 코드', 'QR code of this slide’s address'),
} as const;
const count = (n: number): string => n.toLocaleString('ko-KR');

export class QrView {
  private readonly dialog: HTMLDialogElement;
  private readonly title: HTMLElement;
  private readonly note: HTMLElement;
  private readonly svg: SVGSVGElement;
  private readonly url: HTMLElement;
  private shownHref: string | null = null;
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
    /** The students' link while a class is open, else null (the code is this window's address). */
    private readonly classLink: () => string | null = () => null,
  ) {
    this.dialog = document.createElement('dialog');
    this.dialog.className = 'qr-dialog';
    this.dialog.dataset.qr = '';
    this.dialog.setAttribute('aria-labelledby', 'qr-title');
    this.dialog.setAttribute('aria-describedby', 'qr-note');
    this.dialog.innerHTML = `<h2 id="qr-title" class="qr-title"></h2>
      <p id="qr-note" class="qr-note"></p>
      <svg class="qr-code" role="img" shape-rendering="crispEdges"><rect width="100%" height="100%" fill="#fff"/><path fill="#000"/></svg>
      <p class="qr-url"></p>`;
    this.title = this.dialog.querySelector('.qr-title')!;
    this.note = this.dialog.querySelector('.qr-note')!;
    this.svg = this.dialog.querySelector('svg')!;
    this.url = this.dialog.querySelector('.qr-url')!;
    this.dialog.addEventListener('close', this.onClose);
    this.dialog.addEventListener('click', this.onClick);
    document.body.append(this.dialog);
  }

  /** Whether the dialog is showing. */
  get open(): boolean {
    return this.dialog.open;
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
    const joinLink = this.classLink();
    const href = joinLink ?? location.href;
    if (href === this.shownHref) return;
    this.shownHref = href;
    const c = qrContent(href);
    this.dialog.dataset.state = c.state;
    this.dialog.toggleAttribute('data-qr-class', joinLink !== null);
    this.title.textContent = joinLink !== null && c.state !== 'none' ? CLASS_TITLE : TITLE[c.state];
    this.note.textContent =
      c.state === 'short'
        ? tr(
            '장면 상태가 길어 QR에는 슬라이드 주소만 담았습니다. 장면은 처음 상태로 열립니다.',
            'The scene’s state is too long: the QR code holds the slide’s address only, and the scene opens as it starts.',
          )
        : c.state === 'none'
          ? tr(
              `QR 코드에는 ${count(QR_MAX_BYTES)}바이트까지 담기는데 이 주소는 ${count(c.bytes)}바이트입니다.`,
              `A QR code holds up to ${count(QR_MAX_BYTES)} bytes; this address has ${count(c.bytes)}.`,
            )
          : '';
    this.note.hidden = c.state === 'full';
    const path = this.svg.querySelector('path')!;
    if (c.state === 'none') {
      this.svg.removeAttribute('viewBox');
      this.svg.setAttribute('aria-hidden', 'true');
      this.svg.removeAttribute('aria-label');
      path.removeAttribute('d');
      delete this.svg.dataset.text;
      this.url.textContent = '';
      return;
    }
    this.svg.setAttribute('viewBox', `0 0 ${c.size} ${c.size}`);
    this.svg.removeAttribute('aria-hidden');
    this.svg.setAttribute('aria-label', LABEL[c.state]);
    path.setAttribute('d', c.d);
    this.svg.dataset.text = c.text;
    this.url.textContent = c.text;
  }

  destroy(): void {
    window.clearInterval(this.timer);
    this.releaseKeys?.();
    this.dialog.removeEventListener('close', this.onClose);
    this.dialog.removeEventListener('click', this.onClick);
    this.dialog.remove();
  }
}
