// QR controller (Q, or the toolbar button in either window): a large QR code of the audience
// window's address — slide and scene state included — so a student's phone opens exactly what is
// projected. The presenter window asks the audience window to show it (topic 'qr'). The encoder
// and the picture (qr-view.ts) load on first use.
import type { KeyboardController } from './keyboard';
import type { Role, SyncController } from './sync';
import type { QrView } from './qr-view';

export class QrController {
  private view: QrView | null = null;
  private loading: Promise<QrView> | null = null;
  private shown = false;
  private destroyed = false;
  private readonly offSync: () => void;

  constructor(
    private readonly role: Role,
    private readonly keyboard: KeyboardController,
    private readonly sync: SyncController,
    /** Told when the code opens or closes (the toolbar shows it, in both windows). */
    private readonly onOpen: (open: boolean) => void = () => {},
  ) {
    this.offSync = sync.listen('qr', (body) => {
      const m = (body ?? {}) as { op?: unknown; open?: unknown };
      if (m.op === 'toggle' && role === 'audience') this.toggle();
      else if (m.op === 'state' && typeof m.open === 'boolean' && role === 'presenter') this.changed(m.open);
    });
  }

  get open(): boolean {
    return this.shown;
  }

  toggle(): void {
    if (this.role === 'presenter') return this.sync.send('qr', { op: 'toggle' });
    if (this.shown) return this.view?.close();
    this.shown = true;
    this.loading ??= import('./qr-view').then(({ QrView }) => {
      const view = new QrView(this.keyboard, () => this.changed(false));
      if (this.destroyed) view.destroy();
      else this.view = view;
      return view;
    });
    void this.loading.then((v) => {
      if (this.view !== v || !this.shown) return;
      v.show();
      this.sync.send('qr', { op: 'state', open: true });
      this.onOpen(true);
    });
  }

  /** Tells a window that has just connected whether the code is showing. */
  announce(): void {
    if (this.role === 'audience' && this.shown) this.sync.send('qr', { op: 'state', open: true });
  }

  private changed(open: boolean): void {
    this.shown = open;
    if (this.role === 'audience') this.sync.send('qr', { op: 'state', open });
    this.onOpen(open);
  }

  destroy(): void {
    this.destroyed = true;
    this.offSync();
    this.view?.destroy();
    this.view = null;
  }
}
