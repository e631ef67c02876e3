// QR controller (Q, or the toolbar button in either window): a large QR code of the audience
// window's address — slide and scene state included — so a student's phone opens exactly what is
// projected. The presenter window asks the audience window to show it (topic 'qr'). The encoder
// and the picture (qr-view.ts) load on first use. Nothing sticks: Q while the code still loads
// cancels it, and code that failed to load (or a dialog that failed to open) is tried afresh.
// While a class is open (src/class/) the code is the students' link instead: it joins the class.
import type { Actions } from '../actions';
import type { KeyboardController } from '../keyboard';
import type { Role, SyncController } from '../sync';
import type { QrView } from './qr-view';
import { tr } from '../../i18n/text';

export class QrController {
  private view: QrView | null = null;
  private loading: Promise<QrView> | null = null;
  private shown = false;
  private destroyed = false;
  private readonly offs: (() => void)[];

  constructor(
    private readonly role: Role,
    private readonly actions: Actions,
    private readonly keyboard: KeyboardController,
    private readonly sync: SyncController,
    /** The students' link while a class is open: the code holds it in place of this window's address. */
    private readonly classLink: () => string | null = () => null,
  ) {
    this.offs = [
      actions.add({
        name: 'qr',
        keys: ['q', 'Q'],
        keyLabel: 'Q',
        label: tr('QR 코드', 'QR code'),
        help: tr('지금 화면의 QR 코드 (학생 휴대폰으로 열기)', 'QR code of this view (for students’ phones)'),
        icon: '<rect x="3" y="3" width="5" height="5"/><rect x="12" y="3" width="5" height="5"/><rect x="3" y="12" width="5" height="5"/><path d="M12 12h2v2h-2zM15 15h2v2h-2zM12 16v1M16 12h1"/>',
        pressed: () => this.shown,
        run: () => this.toggle(),
      }),
      sync.listen('qr', (body) => {
        const m = (body ?? {}) as { op?: unknown; open?: unknown };
        if (m.op === 'toggle' && role === 'audience') this.toggle();
        else if (m.op === 'state' && typeof m.open === 'boolean' && role === 'presenter') this.changed(m.open);
      }),
    ];
  }

  toggle(): void {
    if (this.role === 'presenter') return this.sync.send('qr', { op: 'toggle' });
    if (this.shown) {
      // Its close event reports the change; a dialog not open yet (its code still loading) just is not shown.
      if (this.view?.open) return this.view.close();
      return this.changed(false);
    }
    this.shown = true;
    this.loading ??= import('./qr-view').then(({ QrView }) => {
      const view = new QrView(this.keyboard, () => this.changed(false), this.classLink);
      if (this.destroyed) view.destroy();
      else this.view = view;
      return view;
    });
    void this.loading.then(
      (v) => {
        if (this.view !== v || !this.shown) return;
        try {
          v.show();
        } catch (e) {
          // Never stuck open: the next Q starts afresh.
          v.close();
          this.changed(false);
          throw e;
        }
        this.sync.send('qr', { op: 'state', open: true });
        this.actions.refresh('qr');
      },
      () => {
        // Its code did not load (offline, a blip): the next Q tries again.
        this.loading = null;
        if (this.shown && !this.destroyed) this.changed(false);
      },
    );
  }

  /** Tells a window that has just connected whether the code is showing. */
  announce(): void {
    if (this.role === 'audience' && this.shown) this.sync.send('qr', { op: 'state', open: true });
  }

  private changed(open: boolean): void {
    this.shown = open;
    if (this.role === 'audience') this.sync.send('qr', { op: 'state', open });
    this.actions.refresh('qr');
  }

  destroy(): void {
    this.destroyed = true;
    for (const off of this.offs) off();
    this.view?.destroy();
    this.view = null;
  }
}
