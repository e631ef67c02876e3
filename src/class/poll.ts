// The class poll ("답 모으기", A): on a slide with an exercise card, the presenter asks the class
// for its answers. Each student's card gets a "수업에 답 보내기" button; the relay keeps one answer
// per student (changeable) in the room's answers document, which only the presenter's windows
// read. They bin the answers with the exercise's own checker (src/exercises/poll.ts: right, −q,
// the conjugate, (x, y, z, w) order, degrees for radians, the other order, a sign…) into a
// histogram: in the presenter window at once, on the projector and the students' screens once
// the presenter reveals it (R). The histogram's text is set as text; the tally on the stage is
// parsed before use (src/shared/stage.ts).
import type * as Y from 'yjs';
import type { Deck } from '../deck/deck';
import type { Actions } from '../deck/actions';
import { ANSWERS_MAP, encodeStudentMessage, newId, type StoredAnswer } from '../shared/class-protocol.js';
import { parsePoll, STAGE, type PollResult, type PollState } from '../shared/stage';
import { isExerciseId, type ExerciseId } from '../exercises/catalog';
import { tally } from '../exercises/poll';
import { makeProblem } from '../exercises/problems';
import { plainText } from '../exercises/classify';
import type { ClassLink } from './relay';
import { tr } from '../i18n/text';

/** What an exercise card needs to answer the class poll. */
export interface AnswerSink {
  /** Whether the class is answering exercise `id` now. */
  isOpen(id: string): boolean;
  /** Calls `fn` when a poll opens or closes; returns the unsubscribe. */
  onChange(fn: () => void): () => void;
  /** Sends the card's answer: its seed, and its fields as typed, per part. */
  send(id: string, seed: number, fields: string[][]): boolean;
}

export interface PollOptions {
  readonly deck: Deck;
  readonly actions: Actions;
  readonly link: ClassLink;
  /** The stage map this window reads the poll from (a student's: the lecture's copy). */
  readonly stage: Y.Map<unknown>;
  readonly student: boolean;
  readonly presenterWindow: boolean;
  /** Called when a poll opens, closes or changes (a student's cards show or hide their button). */
  readonly onChange: () => void;
}

export class PollController {
  private readonly view: HTMLElement;
  private readonly offs: (() => void)[] = [];
  private last = '';
  private readonly onStage = (e: Y.YMapEvent<unknown>) => {
    if (e.keysChanged.has(STAGE.poll)) this.update();
  };
  private readonly onAnswers = () => this.update();
  private readonly onClick = (e: MouseEvent) => {
    const part = (e.target as Element).closest<HTMLElement>('[data-poll-part]')?.dataset.pollPart;
    if (part !== undefined) this.setPart(Number(part));
    const act = (e.target as Element).closest<HTMLElement>('[data-poll-action]')?.dataset.pollAction;
    if (act) this.o.actions.run(act, 'button');
  };

  constructor(private readonly o: PollOptions) {
    this.view = document.createElement('section');
    this.view.className = 'class-poll';
    this.view.dataset.poll = '';
    this.view.setAttribute('aria-label', tr('수업 답 모으기', 'Class answers'));
    this.view.hidden = true;
    this.view.addEventListener('click', this.onClick);
    document.body.append(this.view);
    o.stage.observe(this.onStage);
    this.offs.push(() => o.stage.unobserve(this.onStage));
    const answers = o.link.answers?.getMap(ANSWERS_MAP);
    if (answers) {
      answers.observe(this.onAnswers);
      this.offs.push(() => answers.unobserve(this.onAnswers));
    }
    this.offs.push(o.deck.onChange(() => this.update()));
    if (!o.student)
      this.offs.push(
        o.actions.add({
          name: 'poll',
          keys: ['a', 'A'],
          keyLabel: 'A',
          label: tr('답 모으기', 'Collect answers'),
          help: tr(
            '답 모으기: 연습 문제 슬라이드에서 학생들의 답을 모아 셉니다 (다시 누르면 끝냄)',
            'Collect answers: count the students’ answers on an exercise slide (press again to end)',
          ),
          pressed: () => this.poll() !== null,
          run: () => this.toggle(),
        }),
        o.actions.add({
          name: 'poll-reveal',
          keys: ['r', 'R'],
          keyLabel: 'R',
          label: tr('결과 보이기', 'Show results'),
          help: tr(
            '답 모으기 결과를 화면과 학생들에게 보이기 / 숨기기',
            'Show or hide the answers on the screen and the students’ devices',
          ),
          pressed: () => this.poll()?.shown === true,
          run: () => this.reveal(),
        }),
      );
    this.update();
  }

  /** Whether the class is answering exercise `id` now. */
  isOpen(id: string): boolean {
    return this.poll()?.exercise === id;
  }

  /** Student: sends the card's answer to the open poll (the relay keeps the latest per student). */
  send(id: string, seed: number, fields: string[][]): boolean {
    const p = this.poll();
    if (!p || p.exercise !== id) return false;
    this.o.link.send(encodeStudentMessage({ t: 'answer', poll: p.id, seed, fields }));
    return true;
  }

  /** The poll on the stage, if any. */
  private poll(): PollState | null {
    return parsePoll(this.o.stage.get(STAGE.poll));
  }

  /** The exercise on the current slide, if it has one. */
  private exerciseHere(): ExerciseId | null {
    const id = this.o.deck.section?.querySelector<HTMLElement>('[data-exercise]')?.dataset.exercise ?? '';
    return isExerciseId(id) ? id : null;
  }

  private toggle(): void {
    const p = this.poll();
    const here = this.exerciseHere();
    const slide = this.o.deck.ids[this.o.deck.state.index] ?? '';
    if (p && (p.slide === slide || !here)) this.o.stage.delete(STAGE.poll);
    else if (here) this.o.stage.set(STAGE.poll, { id: newId(), exercise: here, slide, part: 0, shown: false } satisfies PollState);
    this.o.actions.refresh('poll');
  }

  private reveal(): void {
    const p = this.poll();
    if (!p) return;
    this.o.stage.set(STAGE.poll, { ...p, shown: !p.shown, ...(this.result(p) ? { result: this.result(p)! } : {}) });
    this.o.actions.refresh('poll-reveal');
  }

  private setPart(part: number): void {
    const p = this.poll();
    if (!p || !Number.isInteger(part) || part === p.part) return;
    const { result: _old, ...rest } = p;
    void _old;
    this.o.stage.set(STAGE.poll, { ...rest, part });
  }

  /** The tally of the answers to `p` (presenter's windows: they hold the answers), or null. */
  private result(p: PollState): PollResult | null {
    const map = this.o.link.answers?.getMap(ANSWERS_MAP);
    if (!map || !isExerciseId(p.exercise)) return null;
    const mine: { seed: number; fields: string[][] }[] = [];
    for (const v of map.values()) {
      const a = v as Partial<StoredAnswer>;
      if (a && a.poll === p.id && Number.isSafeInteger(a.seed) && Array.isArray(a.fields)) mine.push({ seed: a.seed!, fields: a.fields });
    }
    return tally(p.exercise, p.part, mine);
  }

  private update(): void {
    const p = this.poll();
    this.o.onChange();
    this.o.actions.refresh('poll');
    this.o.actions.refresh('poll-reveal');
    const here = p !== null && this.o.deck.ids[this.o.deck.state.index] === p.slide;
    const result = p && !this.o.student ? this.result(p) : (p?.result ?? null);
    // The presenter's windows keep the shown tally on the stage up to date, for the students.
    if (p?.shown && result && !this.o.student && JSON.stringify(result) !== JSON.stringify(p.result ?? null))
      this.o.stage.set(STAGE.poll, { ...p, result });
    const visible = here && p !== null && (this.o.presenterWindow || p.shown) && result !== null;
    this.view.hidden = !visible;
    if (!visible || !p || !result) return;
    const key = JSON.stringify([p, result, this.o.presenterWindow]);
    if (key === this.last) return;
    this.last = key;
    this.render(p, result);
  }

  private render(p: PollState, r: PollResult): void {
    const title = document.createElement('h2');
    title.className = 'class-poll-title';
    title.textContent = tr(`답 모으기 — 응답 ${r.total}명`, `Answers — ${r.total} responses`);
    const parts: Node[] = [title];
    if (this.o.presenterWindow) {
      const hint = document.createElement('p');
      hint.className = 'class-poll-hint';
      hint.textContent = p.shown
        ? tr('화면과 학생들에게 보이는 중', 'Shown on the screen and to the students')
        : tr('화면과 학생들에게는 아직 숨김 (R로 보이기)', 'Not shown on the screen or to the students yet (R to show)');
      parts.push(hint);
    }
    if (this.o.presenterWindow && isExerciseId(p.exercise)) {
      const groups = makeProblem(p.exercise, 0).groups;
      if (groups.length > 1) {
        const nav = document.createElement('div');
        nav.className = 'class-poll-parts';
        groups.forEach((g, i) => {
          const b = document.createElement('button');
          b.type = 'button';
          b.className = 'btn';
          b.dataset.pollPart = String(i);
          b.setAttribute('aria-pressed', String(i === p.part));
          b.textContent = plainText(g.legend);
          nav.append(b);
        });
        parts.push(nav);
      }
    }
    const list = document.createElement('ol');
    list.className = 'class-poll-bins';
    const max = Math.max(1, ...r.bins.map((b) => b.count));
    for (const b of r.bins) {
      const li = document.createElement('li');
      li.dataset.pollBin = b.id;
      li.dataset.count = String(b.count);
      li.classList.toggle('is-right', b.right);
      const label = document.createElement('span');
      label.className = 'class-poll-label';
      label.textContent = b.label;
      const bar = document.createElement('span');
      bar.className = 'class-poll-bar';
      bar.style.setProperty('--share', String(b.count / max));
      const n = document.createElement('span');
      n.className = 'class-poll-count';
      n.textContent = String(b.count);
      li.append(label, bar, n);
      list.append(li);
    }
    parts.push(list);
    if (this.o.presenterWindow) {
      const actions = document.createElement('div');
      actions.className = 'class-poll-actions';
      const reveal = document.createElement('button');
      reveal.type = 'button';
      reveal.className = 'btn';
      reveal.dataset.pollAction = 'poll-reveal';
      reveal.textContent = p.shown ? tr('결과 숨기기 (R)', 'Hide results (R)') : tr('결과 보이기 (R)', 'Show results (R)');
      const end = document.createElement('button');
      end.type = 'button';
      end.className = 'btn';
      end.dataset.pollAction = 'poll';
      end.textContent = tr('답 모으기 끝내기 (A)', 'Stop collecting (A)');
      actions.append(reveal, end);
      parts.push(actions);
    }
    this.view.replaceChildren(...parts);
  }

  destroy(): void {
    for (const off of this.offs) off();
    this.view.removeEventListener('click', this.onClick);
    this.view.remove();
  }
}
