// Class controller: the lecture on every device. The instructor opens a class (C, or the toolbar's
// "수업 열기" in either window): a room on the relay, with a secret that stays in this browser.
// Then both of the instructor's windows attach their session's documents to the room, and a
// student who opens the students' link (its QR is Q's while a class is open) follows: slide,
// step, scene state, focus, black screen, ink and laser. Any move of their own lets them browse,
// with a bar that says where the lecture is and snaps back (C, or the bar's button).
// The relay (server/relay.mjs) enforces who may write; nothing here trusts what it receives:
// positions are parsed (src/shared/stage.ts), counts too (src/shared/class-protocol.js), and
// every text is set as text.
import './class.css';
import type { Deck } from '../deck/deck';
import type { Actions } from '../deck/actions';
import type { HashController } from '../deck/hash';
import type { SyncController } from '../deck/sync';
import { raiseNotice } from '../deck/notice';
import { setBodyData } from '../deck/shell';
import type { CountMessage } from '../shared/class-protocol.js';
import { classRole, closeClass, isClassStorageEvent, openClass, presentedClass, relayFrom, studentLink, type ClassRole } from './config';
import type { LinkStatus } from './relay';
import type { AnswerSink } from './poll';
import type { LiveClass } from './live';
import { tr } from '../i18n/text';

export interface ClassContext {
  readonly deck: Deck;
  readonly actions: Actions;
  readonly sync: SyncController;
  /** Audience windows: the URL (scene state follows through it). */
  readonly hash: HashController | null;
  readonly params: URLSearchParams;
  /** True in the presenter window. */
  readonly presenterWindow: boolean;
}

export class ClassController {
  private role: ClassRole;
  /** The live part (relay, documents, poll), loaded once the session is there. */
  private live: LiveClass | null = null;
  private linking = 0;
  private count: CountMessage | null = null;
  /** Student: following the presenter (else browsing on their own). */
  private following = true;
  private warnedOffline = false;
  private readonly chip: HTMLElement;
  private readonly bar: HTMLElement;
  private readonly offs: (() => void)[] = [];
  private linkOffs: (() => void)[] = [];
  private readonly onStorage = (e: StorageEvent) => {
    if (isClassStorageEvent(e) && this.role?.role !== 'student') this.setRole(presentedOrNull());
  };
  private readonly onClick = (e: MouseEvent) => {
    const action = (e.target as Element).closest<HTMLElement>('[data-class-action]')?.dataset.classAction;
    if (action) this.ctx.actions.run(action, 'button');
  };

  constructor(private readonly ctx: ClassContext) {
    this.role = classRole(ctx.params);
    this.chip = document.createElement('div');
    this.chip.className = 'class-chip';
    this.chip.hidden = true;
    this.bar = document.createElement('div');
    this.bar.className = 'class-bar';
    this.bar.hidden = true;
    this.bar.innerHTML = `<span class="class-bar-text"></span> <button type="button" class="btn" data-class-follow data-class-action="class">${tr('따라가기', 'Follow')}</button>`;
    this.bar.addEventListener('click', this.onClick);
    this.chip.addEventListener('click', this.onClick);
    document.body.append(this.chip, this.bar);
    window.addEventListener('storage', this.onStorage);
    const student = this.role?.role === 'student';
    this.offs.push(
      ctx.actions.add(
        student
          ? {
              name: 'class',
              keys: ['c', 'C'],
              keyLabel: 'C',
              label: tr('강의 따라가기', 'Follow the lecture'),
              help: tr('강의 따라가기 (발표자가 보는 슬라이드로)', 'Follow the lecture (back to the presenter’s slide)'),
              run: () => this.follow(true),
            }
          : {
              name: 'class',
              keys: ['c', 'C'],
              keyLabel: 'C',
              label: tr('수업 열기', 'Open a class'),
              help: tr(
                '수업 열기: 학생들의 기기가 이 강의를 따라옵니다 (열려 있으면 학생 링크의 QR)',
                'Open a class: students’ devices follow this lecture (while open: the students’ link as a QR code)',
              ),
              icon: '<circle cx="7" cy="7" r="2.5"/><circle cx="14" cy="8" r="2"/><path d="M2.5 16c.5-3 2.3-4.5 4.5-4.5s4 1.5 4.5 4.5M11.5 12.5c.8-.8 1.6-1.2 2.5-1.2 1.8 0 3.2 1.3 3.5 4"/>',
              pressed: () => this.role?.role === 'presenter',
              run: () => this.openOrShow(),
            },
      ),
    );
    if (!student)
      this.offs.push(
        ctx.actions.add({
          name: 'class-close',
          label: tr('수업 닫기', 'Close the class'),
          help: tr('수업 닫기 (학생 기기는 따라오지 않습니다)', 'Close the class (students’ devices stop following)'),
          run: () => this.close(),
        }),
      );
    this.offs.push(
      ctx.deck.onChange((c) => {
        if (this.role?.role === 'student' && !this.live?.applying && (c.source === 'user' || c.source === 'hash' || c.source === 'scroll'))
          this.follow(false);
        this.renderBar();
      }),
    );
    if (ctx.hash)
      this.offs.push(
        ctx.hash.onQuerySet((q) => {
          if (this.role?.role === 'student' && this.live && !this.live.applying && q !== this.live.followedQuery) this.follow(false);
        }),
      );
    this.setRole(this.role);
  }

  /** The students' link while this browser presents a class, for the QR code; else null. */
  studentLink(): string | null {
    return this.role?.role === 'presenter' ? studentLink(this.role.cls, location.hash.replace(/\?.*$/, '')) : null;
  }

  /** The exercise cards' way to send an answer to the class poll (students), or null. */
  get answers(): AnswerSink | null {
    return this.role?.role === 'student' ? this.sink : null;
  }

  private readonly pollListeners = new Set<() => void>();
  private readonly sink: AnswerSink = {
    isOpen: (id) => this.live?.poll.isOpen(id) ?? false,
    onChange: (fn) => {
      this.pollListeners.add(fn);
      return () => void this.pollListeners.delete(fn);
    },
    send: (id, seed, fields) => this.live?.poll.send(id, seed, fields) ?? false,
  };

  /** C: opens a class; while one is open, shows its link's QR. */
  private openOrShow(): void {
    if (this.role?.role === 'presenter') {
      this.ctx.actions.run('qr', 'key');
      return;
    }
    const relay = relayFrom(this.ctx.params);
    if (!relay)
      return raiseNotice({
        id: 'class-no-relay',
        text: tr(
          '수업 서버 주소가 없습니다. 주소에 ?relay=ws://서버:1234 를 붙여 여세요 (README의 "수업 열기").',
          'No class server address. Open the deck with ?relay=ws://server:1234 (README, “A class on every device”).',
        ),
      });
    this.setRole({ role: 'presenter', cls: openClass(relay) });
  }

  private close(): void {
    if (this.role?.role !== 'presenter') return;
    closeClass();
    this.setRole(null);
  }

  private setRole(role: ClassRole): void {
    const same = role?.role === this.role?.role && JSON.stringify(role) === JSON.stringify(this.role);
    if (same && this.live) return;
    this.unlink();
    this.role = role;
    setBodyData('class', role?.role ?? null);
    setBodyData('classMode', role?.role === 'student' ? (this.following ? 'follow' : 'browse') : null);
    this.ctx.actions.refresh('class');
    this.renderChip();
    this.renderBar();
    if (role) this.connect(role);
  }

  private connect(role: NonNullable<ClassRole>): void {
    const ticket = ++this.linking;
    const off = this.ctx.sync.withSession((session) => {
      void import('./live').then(({ LiveClass }) => {
        if (ticket !== this.linking) return;
        this.live = new LiveClass(role, session, {
          ...this.ctx,
          following: () => this.following,
          onStatus: (s) => this.onStatus(s),
          onCount: (c) => {
            this.count = c;
            this.renderChip();
          },
          onStage: () => this.renderBar(),
          onPoll: () => this.pollListeners.forEach((fn) => fn()),
        });
        this.renderChip();
      });
    });
    this.linkOffs.push(off);
  }

  /** Student: follows the lecture again (`on`), or browses on their own. */
  private follow(on: boolean): void {
    if (this.role?.role !== 'student') return;
    const changed = this.following !== on;
    this.following = on;
    setBodyData('classMode', on ? 'follow' : 'browse');
    if (changed) this.live?.tellFollow();
    if (on) this.live?.applyStage();
    this.renderBar();
  }

  private onStatus(s: LinkStatus): void {
    this.renderChip();
    if (s === 'offline' && !this.warnedOffline) {
      this.warnedOffline = true;
      raiseNotice({
        id: 'class-offline',
        text: tr(
          '수업 서버에 연결할 수 없습니다 — 혼자 보기. 연결되면 저절로 다시 따라갑니다.',
          'Cannot reach the class server — viewing alone. It follows again by itself once connected.',
        ),
      });
    }
    if (s === 'connected') this.warnedOffline = false;
    if (s === 'refused')
      raiseNotice({
        id: 'class-refused',
        text:
          this.role?.role === 'student'
            ? tr(
                '이 수업을 찾을 수 없습니다. 링크를 다시 확인하세요 — 혼자 보기.',
                'This class was not found. Check the link — viewing alone.',
              )
            : tr(
                '수업 서버가 이 수업을 받지 않습니다. 수업을 닫고 다시 여세요.',
                'The class server refuses this class. Close the class and open it again.',
              ),
      });
  }

  private renderChip(): void {
    const role = this.role;
    this.chip.hidden = !role;
    if (!role) return this.chip.replaceChildren();
    const status = this.live?.status ?? 'connecting';
    this.chip.dataset.status = status;
    const state = document.createElement('span');
    state.className = 'class-state';
    state.textContent =
      status === 'connected'
        ? tr('수업 연결됨', 'Class connected')
        : status === 'refused'
          ? tr('수업을 찾을 수 없음', 'Class not found')
          : status === 'offline'
            ? tr('수업 서버 끊김 — 혼자 보기', 'Class server lost — viewing alone')
            : tr('수업 연결 중…', 'Connecting to the class…');
    if (role.role === 'student') return this.chip.replaceChildren(state);
    const count = document.createElement('span');
    count.className = 'class-count';
    count.append(tr('학생 ', 'Students: '));
    const n = document.createElement('b');
    n.dataset.classCount = '';
    n.textContent = String(this.count?.students ?? 0);
    count.append(n, tr('명', ''));
    const following = document.createElement('span');
    following.className = 'class-following class-detail';
    following.dataset.classFollowing = '';
    following.textContent = tr(`따라오는 학생 ${this.count?.following ?? 0}명`, `${this.count?.following ?? 0} following`);
    const a = document.createElement('a');
    a.dataset.classLink = '';
    a.href = studentLink(role.cls);
    a.target = '_blank';
    a.rel = 'noopener';
    a.className = 'class-detail';
    a.textContent = a.href;
    const parts: Node[] = [state, count, following, a];
    if (this.ctx.presenterWindow) {
      const button = (action: string, text: string) => {
        const b = Object.assign(document.createElement('button'), { type: 'button', className: 'btn', textContent: text });
        b.dataset.classAction = action;
        return b;
      };
      // On an exercise slide: the class answers it (the poll's own panel takes over once it runs).
      const exercise = this.ctx.deck.section?.querySelector('[data-exercise]');
      if (exercise && this.live) parts.push(button('poll', tr('답 모으기 (A)', 'Collect answers (A)')));
      parts.push(button('class-close', tr('수업 닫기', 'Close the class')));
    }
    this.chip.replaceChildren(...parts);
  }

  private renderBar(): void {
    const p = this.live?.lecturePosition() ?? null;
    const show = this.role?.role === 'student' && !this.following && !!p;
    this.bar.hidden = !show;
    if (!show || !p) return;
    const n = this.ctx.deck.indexFor(p.id, p.index) + 1;
    this.bar.querySelector('.class-bar-text')!.textContent = tr(`강의는 ${n}번 슬라이드 —`, `The lecture is on slide ${n} —`);
  }

  private unlink(): void {
    this.linking++;
    for (const off of this.linkOffs.splice(0)) off();
    this.live?.destroy();
    this.live = null;
    this.count = null;
  }

  destroy(): void {
    this.unlink();
    for (const off of this.offs) off();
    window.removeEventListener('storage', this.onStorage);
    this.bar.removeEventListener('click', this.onClick);
    this.chip.removeEventListener('click', this.onClick);
    this.pollListeners.clear();
    this.chip.remove();
    this.bar.remove();
    setBodyData('class', null);
    setBodyData('classMode', null);
  }
}

function presentedOrNull(): ClassRole {
  const cls = presentedClass();
  return cls ? { role: 'presenter', cls } : null;
}
