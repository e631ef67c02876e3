// Presenter view (the window S opens): current and next slide as text-only previews, the speaker
// notes, an elapsed timer and the clock. It drives the same Deck state, synced to the audience
// window; it never mounts a scene (no extra WebGL context).
import type { Deck } from './deck';
import type { Actions } from './actions';
import { setMode } from './shell';
import { slideThumbnail, type SceneSnapshot } from './thumbnail';
import { SLIDE_WIDTH } from './scale';
import { tr } from '../i18n/text';

const pad = (n: number): string => String(n).padStart(2, '0');
/** Scene pictures kept: enough for going back a few slides; each is bounded by the sync controller. */
const MAX_SNAPSHOTS = 12;

export class PresenterView {
  private readonly root: HTMLElement;
  private readonly current: HTMLElement;
  private readonly upcoming: HTMLElement;
  private readonly notes: HTMLElement;
  private readonly counter: HTMLElement;
  private readonly timer: HTMLElement;
  private readonly clock: HTMLElement;
  private readonly pauseBtn: HTMLButtonElement;
  private started = performance.now();
  private pausedAt: number | null = null;
  private readonly tick: number;
  /** Scales the slide-sized previews to their frames. */
  private readonly sizer = new ResizeObserver((entries) => {
    for (const e of entries)
      (e.target as HTMLElement).style.setProperty('--thumb-scale', String((e.target as HTMLElement).clientWidth / SLIDE_WIDTH));
  });
  private readonly off: () => void;
  private readonly offContent: () => void;
  /** The audience window's latest picture of each slide's live scene (the MAX_SNAPSHOTS most recent slides). */
  private readonly snapshots = new Map<number, SceneSnapshot>();
  /** Layers kept over the current-slide preview across re-renders (ink, pointer). */
  private readonly overlays: Element[] = [];
  private readonly onClick = (e: MouseEvent) => {
    const action = (e.target as Element).closest<HTMLElement>('[data-action]')?.dataset.action;
    if (action === 'prev' || action === 'next') this.actions.run(action, 'button');
    else if (action === 'pause') this.togglePause();
    else if (action === 'reset') this.resetTimer();
  };

  constructor(
    private readonly deck: Deck,
    private readonly actions: Actions,
  ) {
    setMode('presenter', true);
    this.root = document.createElement('div');
    this.root.className = 'presenter';
    this.root.innerHTML = `
      <header class="presenter-bar">
        <span class="presenter-counter" aria-live="polite"></span>
        <span class="presenter-timer" role="timer" aria-label="${tr('경과 시간', 'Elapsed time')}">00:00:00</span>
        <button type="button" class="btn" data-action="pause">${tr('일시정지', 'Pause')}</button>
        <button type="button" class="btn" data-action="reset">${tr('타이머 초기화', 'Reset timer')}</button>
        <span class="presenter-clock" aria-label="${tr('현재 시각', 'Current time')}"></span>
        <button type="button" class="btn" data-action="prev" aria-label="${tr('이전', 'Previous')}">◀</button>
        <button type="button" class="btn" data-action="next" aria-label="${tr('다음', 'Next')}">▶</button>
      </header>
      <section class="presenter-current" aria-label="${tr('현재 슬라이드', 'Current slide')}"><h2 class="presenter-label">${tr('현재', 'Current')}</h2><div class="presenter-frame"></div></section>
      <section class="presenter-next" aria-label="${tr('다음 슬라이드', 'Next slide')}"><h2 class="presenter-label">${tr('다음', 'Next')}</h2><div class="presenter-frame"></div></section>
      <section class="presenter-notes" aria-label="${tr('발표자 노트', 'Speaker notes')}"><h2 class="presenter-label">${tr('노트', 'Notes')}</h2><div class="presenter-notes-body"></div></section>`;
    const q = <T extends HTMLElement>(s: string) => this.root.querySelector<T>(s)!;
    this.current = q('.presenter-current .presenter-frame');
    this.upcoming = q('.presenter-next .presenter-frame');
    this.notes = q('.presenter-notes-body');
    this.counter = q('.presenter-counter');
    this.timer = q('.presenter-timer');
    this.clock = q('.presenter-clock');
    this.pauseBtn = q<HTMLButtonElement>('[data-action="pause"]');
    this.root.addEventListener('click', this.onClick);
    document.body.append(this.root);
    this.sizer.observe(this.current);
    this.sizer.observe(this.upcoming);
    this.off = deck.onChange(() => this.render());
    // Previews and notes of slides whose content arrives later are drawn again when it does.
    this.offContent = deck.onContent((i) => (i === deck.state.index || i === deck.state.index + 1) && this.render());
    this.render();
    this.tick = window.setInterval(() => this.updateClock(), 500);
    this.updateClock();
  }

  private render(): void {
    const { index, step } = this.deck.state;
    void this.deck.ensureContent(index);
    void this.deck.ensureContent(index + 1);
    const total = this.deck.count;
    this.counter.textContent =
      `${index + 1} / ${total}` + (this.deck.shape.steps[index] ? ` · ${tr('단계', 'step')} ${step}/${this.deck.shape.steps[index]}` : '');
    const cur = slideThumbnail(this.deck.sections[index], this.snapshots.get(index));
    cur.querySelectorAll<HTMLElement>('.step').forEach((el) => el.classList.toggle('is-shown', Number(el.dataset.step) <= step));
    // The overlays stay attached (a pen drawing on the preview keeps its pointer capture).
    for (const el of Array.from(this.current.children)) if (!this.overlays.includes(el)) el.remove();
    this.current.prepend(cur);
    this.upcoming.replaceChildren(
      index + 1 < total
        ? slideThumbnail(this.deck.sections[index + 1], this.snapshots.get(index + 1))
        : Object.assign(document.createElement('p'), {
            className: 'presenter-end',
            textContent: tr('마지막 슬라이드입니다', 'This is the last slide'),
          }),
    );
    const section = this.deck.sections[index];
    const notes = section.querySelector('aside.notes');
    this.notes.innerHTML = notes ? notes.innerHTML : this.deck.hasContent(index) ? tr('<p>노트 없음</p>', '<p>No notes</p>') : '';
    // The room sees a 정정/추가 box as its tag: its whole text is here, after the notes.
    for (const box of Array.from(section.querySelectorAll('.erratum, .added'))) {
      const body = box.querySelector('.box-body');
      if (!body) continue;
      const copy = Object.assign(document.createElement('div'), { className: `presenter-box ${box.className}` });
      copy.append(
        Object.assign(document.createElement('strong'), {
          textContent: box.classList.contains('erratum') ? tr('정정', 'Correction') : tr('추가', 'Addition'),
        }),
      );
      copy.insertAdjacentHTML('beforeend', body.innerHTML);
      this.notes.append(copy);
    }
  }

  /** The 16:9 box of the current-slide preview (the instructor's tools map pointers in it). */
  get currentFrame(): HTMLElement {
    return this.current;
  }

  /** Keeps `el` over the current-slide preview (a 16:9 box in slide proportions); returns its removal. */
  overlayCurrent(el: Element): () => void {
    this.overlays.push(el);
    this.current.append(el);
    return () => {
      this.overlays.splice(this.overlays.indexOf(el), 1);
      el.remove();
    };
  }

  /** Shows the audience window's picture of slide `index`'s scene. */
  setSnapshot(index: number, src: string, panel: string | null = null): void {
    this.snapshots.delete(index); // re-inserted as the most recent
    this.snapshots.set(index, { src, panel });
    for (const old of this.snapshots.keys()) {
      if (this.snapshots.size <= MAX_SNAPSHOTS) break;
      this.snapshots.delete(old);
    }
    const i = this.deck.state.index;
    if (index === i || index === i + 1) this.render();
  }

  private elapsed(): number {
    return (this.pausedAt ?? performance.now()) - this.started;
  }

  private updateClock(): void {
    const s = Math.floor(this.elapsed() / 1000);
    this.timer.textContent = `${pad(Math.floor(s / 3600))}:${pad(Math.floor(s / 60) % 60)}:${pad(s % 60)}`;
    const now = new Date();
    this.clock.textContent = `${pad(now.getHours())}:${pad(now.getMinutes())}`;
  }

  private togglePause(): void {
    if (this.pausedAt === null) this.pausedAt = performance.now();
    else {
      this.started += performance.now() - this.pausedAt;
      this.pausedAt = null;
    }
    this.pauseBtn.textContent = this.pausedAt === null ? tr('일시정지', 'Pause') : tr('계속', 'Resume');
    this.updateClock();
  }

  private resetTimer(): void {
    this.started = performance.now();
    if (this.pausedAt !== null) this.pausedAt = this.started;
    this.updateClock();
  }

  destroy(): void {
    this.off();
    this.offContent();
    window.clearInterval(this.tick);
    this.sizer.disconnect();
    this.root.removeEventListener('click', this.onClick);
    this.root.remove();
    setMode('presenter', false);
  }
}
