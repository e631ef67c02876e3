// Wake lock controller: the screen stays on while the deck is fullscreen or a presenter window is
// connected (a projector that dims mid-lecture, a laptop that locks while the instructor talks).
// The browser drops the lock when the page is hidden; it is taken again when the page comes back.
export class WakeLockController {
  private sentinel: WakeLockSentinel | null = null;
  private pending = false;
  private readonly onChange = () => this.update();

  constructor(
    /** True while something other than fullscreen wants the screen on (a connected presenter). */
    private readonly connected: () => boolean,
  ) {
    document.addEventListener('fullscreenchange', this.onChange);
    document.addEventListener('visibilitychange', this.onChange);
    this.update();
  }

  /** True while the screen should stay on. */
  get wanted(): boolean {
    return document.visibilityState === 'visible' && (!!document.fullscreenElement || this.connected());
  }

  /** Takes or releases the lock to match `wanted` (call when `connected` may have changed). */
  update(): void {
    if (this.wanted) void this.acquire();
    else if (this.sentinel) {
      const s = this.sentinel;
      this.sentinel = null;
      void s.release().catch(() => undefined);
    }
  }

  private async acquire(): Promise<void> {
    if (this.sentinel || this.pending || !navigator.wakeLock) return;
    this.pending = true;
    try {
      const s = await navigator.wakeLock.request('screen');
      this.sentinel = s;
      s.addEventListener('release', () => {
        if (this.sentinel === s) this.sentinel = null;
      });
      if (!this.wanted) this.update();
    } catch {
      // Refused (battery saver, permissions policy): the deck works on without it.
    } finally {
      this.pending = false;
    }
  }

  destroy(): void {
    document.removeEventListener('fullscreenchange', this.onChange);
    document.removeEventListener('visibilitychange', this.onChange);
    void this.sentinel?.release().catch(() => undefined);
    this.sentinel = null;
  }
}
