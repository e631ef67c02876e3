// Exercise cards: the lecture's "다음을 계산하시오" problems, checked as the student types.
// Everything runs in the page; progress stays in localStorage; nothing is sent anywhere, but the
// answer a student in a class chooses to send to the class poll (its button shows only then).
// The card is put together here from its parts in card/: the answer fields, their feedback, the
// progress line and the worked solution, all sharing one CardContext that dispose() tears down.
import './exercise.css';
import { isExerciseId, type ExerciseId } from './catalog';
import { makeProblem, type Problem } from './problems';
import { freshSeed } from './rng';
import { CardContext } from './card/context';
import { button, h } from './card/dom';
import { judgeGroup } from './card/feedback';
import { buildGroup, PendingChecks, type GroupView } from './card/fields';
import { renderRich } from './card/math';
import { ProgressView } from './card/progress-view';
import { loadDraft, saveDraft, type Draft } from './drafts';
import { defaultStorage, type Notify, type StorageLike } from './progress';
import { SolutionPanel } from './card/solution';
import type { AnswerSink } from '../class/poll';
import { tr } from '../i18n/text';

export { evaluate } from './expr';
export { retryTypeset } from './card/math';
export { classify, plainText, KIND_LABELS, type AnswerKind, type GroupCheck } from './classify';
export { makeProblem, generate } from './problems';
export type { Problem } from './problems';
export { CHECK_DELAY_MS } from './card/fields';

const HINT = (): string =>
  tr(
    '식으로 입력해도 됩니다: 0.866, √3/2, sqrt(3)/2, 1/3, cos(30) (각도는 도), pi/3',
    'Expressions are fine too: 0.866, √3/2, sqrt(3)/2, 1/3, cos(30) (angles in degrees), pi/3',
  );

/** One mounted card: the problem shown, its answer groups, and the parts that change with it. */
class Card {
  readonly el = h('section', 'ex-card');
  private readonly title = h('h3', 'ex-title');
  private readonly body = h('div', 'ex-body');
  private readonly pending: PendingChecks;
  private readonly progress: ProgressView;
  private readonly solution: SolutionPanel;
  private readonly newBtn = button('ex-btn', tr('새 문제', 'New problem'));
  private readonly slideBtn = button('ex-btn ex-btn-quiet', tr('슬라이드 문제로', "Back to the slide's problem"));
  /** In a class poll: sends this card's answer to the class (the presenter's histogram). */
  private readonly classBtn = button('ex-btn ex-btn-class', tr('수업에 답 보내기', 'Send answer to class'));
  private readonly classNote = h('p', 'ex-class-note');
  private readonly storage: StorageLike | null = defaultStorage();
  private problem: Problem;
  private views: GroupView[] = [];

  constructor(
    private readonly ctx: CardContext,
    private readonly id: ExerciseId,
    private readonly answers: AnswerSink | null,
  ) {
    // A reload shows what was on screen: the variant and the answers typed (drafts.ts).
    const draft = loadDraft(this.storage, id);
    this.problem = makeProblem(id, draft?.seed ?? 0);
    this.pending = new PendingChecks(ctx);
    this.progress = new ProgressView(ctx, id);
    this.solution = new SolutionPanel(ctx, () => this.problem);
    this.el.setAttribute('aria-labelledby', ctx.id('title'));
    this.title.id = ctx.id('title');
    const head = h('div', 'ex-head');
    head.append(this.title, this.progress.counts);
    const actions = h('div', 'ex-actions');
    actions.append(this.classBtn, this.solution.button, this.newBtn, this.slideBtn);
    this.classBtn.dataset.classAnswer = '';
    this.el.append(head, this.body, this.progress.status, actions, this.classNote, this.solution.panel, ctx.live);
    this.showClass();
    this.listen();
    this.buildBody();
    if (draft) this.restore(draft);
  }

  private listen(): void {
    const { signal } = this.ctx;
    this.newBtn.addEventListener(
      'click',
      () => {
        this.setProblem(freshSeed(this.problem.seed));
        this.ctx.announce(tr('새 문제를 만들었습니다. 답을 다시 입력하세요.', 'A new problem. Enter your answers again.'));
      },
      { signal },
    );
    this.slideBtn.addEventListener(
      'click',
      () => {
        this.setProblem(0);
        this.ctx.announce(tr('슬라이드의 원래 문제로 돌아왔습니다', "Back to the slide's own problem"));
        this.newBtn.focus();
      },
      { signal },
    );
    this.classBtn.addEventListener('click', () => this.sendToClass(), { signal });
    if (this.answers) {
      const off = this.answers.onChange(() => this.showClass());
      signal.addEventListener('abort', off);
    }
    // A reload right after a keystroke (before its check ran) keeps it too.
    window.addEventListener('pagehide', () => this.keepDraft(), { signal });
  }

  /** The class button shows while the class answers this exercise. */
  private showClass(): void {
    const open = this.answers?.isOpen(this.id) ?? false;
    this.classBtn.hidden = !open;
    this.classNote.hidden = !open;
    if (!open) this.classNote.textContent = '';
    else if (!this.classNote.textContent)
      this.classNote.textContent = tr(
        '수업에서 이 문제의 답을 모으고 있습니다. 답을 쓰고 "수업에 답 보내기"를 누르세요.',
        'The class is collecting answers to this problem. Write your answer and press "Send answer to class".',
      );
  }

  private sendToClass(): void {
    const fields = this.views.map((v) => v.fields.map((f) => f.input.value));
    const sent = this.answers?.send(this.id, this.problem.seed, fields) ?? false;
    this.classNote.textContent = sent
      ? tr(
          '보냈습니다. 답을 고치면 다시 보내세요 (마지막 답만 셉니다).',
          'Sent. If you change your answer, send it again (only the last one counts).',
        )
      : tr('답 모으기가 끝났습니다.', 'Answer collection has ended.');
    this.ctx.announce(this.classNote.textContent);
  }

  private setProblem(seed: number): void {
    this.pending.cancelAll();
    this.problem = makeProblem(this.id, seed);
    this.solution.reset();
    this.buildBody();
    this.keepDraft();
  }

  /** Types the stored answers back into their fields and judges them, without announcing. */
  private restore(draft: Draft): void {
    let any = false;
    for (const view of this.views) {
      const typed = draft.answers[view.group.id];
      if (!typed || typed.length !== view.fields.length) continue;
      view.fields.forEach((f, i) => (f.input.value = typed[i]));
      if (typed.some((s) => s !== '')) {
        judgeGroup(view, 0);
        any = true;
      }
    }
    if (any) this.progress.update(this.views, this.problem.seed, true);
  }

  private keepDraft(): void {
    if (this.ctx.isDisposed) return;
    const answers: Record<string, string[]> = {};
    for (const v of this.views) answers[v.group.id] = v.fields.map((f) => f.input.value);
    saveDraft(this.storage, this.id, { seed: this.problem.seed, answers }, this.ctx.notify);
  }

  private buildBody(): void {
    const p = this.problem;
    this.body.replaceChildren();
    this.progress.reset();
    this.title.textContent = `${p.extra ? tr('추가 연습', 'Extra exercise') : tr('연습', 'Exercise')}: ${p.title}`;
    this.slideBtn.hidden = p.seed === 0;
    const prompt = h('p', 'ex-prompt');
    renderRich(prompt, p.prompt);
    this.body.append(prompt);
    if (p.note) this.body.append(h('p', 'ex-note', p.note));
    const hint = h('p', 'ex-hint', HINT());
    hint.id = this.ctx.id('hint');
    this.body.append(hint);
    const groups = h('div', 'ex-groups');
    this.views = p.groups.map((g, gi) => {
      const { el, view } = buildGroup(this.ctx, this.pending, g, gi, (v, fi, speak) => this.check(v, fi, speak));
      groups.append(el);
      return view;
    });
    this.body.append(groups);
  }

  /** Checks the group of the field just edited, updates its feedback and announces it. */
  private check(view: GroupView, fieldIndex: number, speak: boolean): void {
    if (this.ctx.isDisposed) return;
    this.pending.cancel(view.fields[fieldIndex].input);
    const said = judgeGroup(view, fieldIndex);
    if (speak && said) this.ctx.announce(said);
    this.progress.update(this.views, this.problem.seed);
    this.keepDraft();
  }
}

/**
 * Renders the exercise card for `el` (`<div class="exercise" data-exercise="<id>">`) into it.
 * `notify` shows a message outside the card (the deck's notices); `answers`, in a class, sends the
 * card's answer to the class poll. `dispose()` removes the card,
 * its listeners and timers.
 */
export function mountExercise(el: HTMLElement, notify: Notify, answers: () => AnswerSink | null = () => null): { dispose(): void } {
  const id = el.dataset.exercise ?? '';
  const ctx = new CardContext(notify);
  if (!isExerciseId(id)) {
    const card = h('section', 'ex-card');
    card.setAttribute('aria-labelledby', ctx.id('title'));
    const title = h('p', 'ex-title', tr('연습 문제를 찾을 수 없습니다', 'Exercise not found'));
    title.id = ctx.id('title');
    card.append(title);
    el.append(card);
    return { dispose: () => card.remove() };
  }
  const card = new Card(ctx, id, answers());
  el.append(card.el);
  return {
    dispose(): void {
      ctx.dispose();
      card.el.remove();
    },
  };
}
