// Exercise cards: the lecture's "다음을 계산하시오" problems, checked as the student types.
// Everything runs in the page; progress stays in localStorage; nothing is sent anywhere.
// The DOM is built with createElement/textContent only; KaTeX (our own TeX strings, never the
// student's input) loads on demand so it stays out of the first-load bundle.
import './exercise.css';
import { isExerciseId, type ExerciseId } from './catalog';
import { checkGroup, type AnswerGroup, type FieldCheck, type GroupCheck } from './check';
import { makeProblem, type Problem } from './problems';
import { defaultStorage, loadProgress, progressOf, record, type ExerciseProgress, type StorageLike } from './progress';
import { freshSeed } from './rng';
import { loadKatex, typeset } from './katex';

export { evaluate } from './expr';
export { retryTypeset } from './katex';
export { checkGroup, checkField } from './check';
export { makeProblem, generate } from './problems';
export type { Problem } from './problems';

/** Delay between the last keystroke and the check. */
export const CHECK_DELAY_MS = 300;

let uid = 0;

function h<K extends keyof HTMLElementTagNameMap>(tag: K, cls?: string, text?: string): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  if (cls) el.className = cls;
  if (text !== undefined) el.textContent = text;
  return el;
}

/** Splits "text $tex$ text" into plain and math parts. */
function splitMath(s: string): { math: boolean; text: string }[] {
  const parts: { math: boolean; text: string }[] = [];
  const re = /\$([^$]+)\$/g;
  let last = 0;
  for (let m = re.exec(s); m; m = re.exec(s)) {
    if (m.index > last) parts.push({ math: false, text: s.slice(last, m.index) });
    parts.push({ math: true, text: m[1] });
    last = m.index + m[0].length;
  }
  if (last < s.length) parts.push({ math: false, text: s.slice(last) });
  return parts;
}

/** Fills `el` with text and math spans; the math spans show their TeX until KaTeX renders them. */
function fillRich(el: HTMLElement, s: string): HTMLElement[] {
  const math: HTMLElement[] = [];
  for (const part of splitMath(s)) {
    if (!part.math) {
      el.append(document.createTextNode(part.text));
      continue;
    }
    const span = h('span', 'ex-math', part.text);
    span.dataset.tex = part.text;
    el.append(span);
    math.push(span);
  }
  return math;
}

interface FieldView {
  readonly input: HTMLInputElement;
  readonly feedback: HTMLElement;
}

interface GroupView {
  readonly group: AnswerGroup;
  readonly fields: FieldView[];
  readonly message: HTMLElement;
  last: GroupCheck | null;
}

const FIELD_TEXT: Record<FieldCheck['status'], string> = {
  empty: '',
  invalid: '식 오류',
  correct: '정답',
  close: '거의 맞음',
  wrong: '틀림',
};

const FIELD_MARK: Record<FieldCheck['status'], string> = {
  empty: '',
  invalid: '⚠',
  correct: '✓',
  close: '≈',
  wrong: '✗',
};

/**
 * Renders the exercise card for `el` (`<div class="exercise" data-exercise="<id>">`) into it.
 * `dispose()` removes the card, its listeners and timers.
 */
export function mountExercise(el: HTMLElement): { dispose(): void } {
  const id = el.dataset.exercise ?? '';
  const abort = new AbortController();
  const { signal } = abort;
  const timers = new Set<number>();
  /** The debounced check waiting for each input. */
  const pending = new Map<HTMLInputElement, number>();
  function cancelPending(input: HTMLInputElement): void {
    const t = pending.get(input);
    if (t === undefined) return;
    window.clearTimeout(t);
    timers.delete(t);
    pending.delete(input);
  }
  let disposed = false;
  const storage: StorageLike | null = defaultStorage();
  const n = ++uid;
  const pid = (s: string) => `ex-${n}-${s}`;

  const card = h('section', 'ex-card');
  card.setAttribute('aria-labelledby', pid('title'));
  el.append(card);

  if (!isExerciseId(id)) {
    const title = h('p', 'ex-title', '연습 문제를 찾을 수 없습니다');
    title.id = pid('title');
    card.append(title);
    return { dispose: () => card.remove() };
  }
  const exerciseId: ExerciseId = id;

  let progress: ExerciseProgress = progressOf(loadProgress(storage), exerciseId);
  let problem: Problem = makeProblem(exerciseId, 0);
  let views: GroupView[] = [];
  let solvedShown = false;

  // Static frame: header, body (rebuilt per problem), live region, actions, solution.
  const head = h('div', 'ex-head');
  const title = h('h3', 'ex-title');
  title.id = pid('title');
  const progressEl = h('p', 'ex-progress');
  head.append(title, progressEl);
  const body = h('div', 'ex-body');
  const status = h('p', 'ex-status');
  status.id = pid('status');
  const live = h('div', 'ex-sr');
  live.setAttribute('aria-live', 'polite');
  live.setAttribute('aria-atomic', 'true');
  const actions = h('div', 'ex-actions');
  const solutionBtn = h('button', 'ex-btn', '풀이 보기');
  solutionBtn.type = 'button';
  solutionBtn.setAttribute('aria-expanded', 'false');
  solutionBtn.setAttribute('aria-controls', pid('solution'));
  const newBtn = h('button', 'ex-btn', '새 문제');
  newBtn.type = 'button';
  const slideBtn = h('button', 'ex-btn ex-btn-quiet', '슬라이드 문제로');
  slideBtn.type = 'button';
  actions.append(solutionBtn, newBtn, slideBtn);
  const solution = h('div', 'ex-solution');
  solution.id = pid('solution');
  solution.hidden = true;
  card.append(head, body, status, actions, solution, live);

  function announce(text: string): void {
    // Clear first so the same message is announced again.
    live.textContent = '';
    const t = window.setTimeout(() => {
      timers.delete(t);
      if (!disposed) live.textContent = text;
    }, 30);
    timers.add(t);
  }

  function showProgress(): void {
    progressEl.textContent = `푼 문제 ${progress.solved.length} / 시도 ${progress.attempted.length}`;
  }

  function renderRich(target: HTMLElement, s: string): void {
    const math = fillRich(target, s);
    if (math.length) void typeset(math);
  }

  function buildBody(): void {
    body.replaceChildren();
    views = [];
    solvedShown = false;
    title.textContent = `연습: ${problem.title}`;
    slideBtn.hidden = problem.seed === 0;

    const prompt = h('p', 'ex-prompt');
    renderRich(prompt, problem.prompt);
    body.append(prompt);
    if (problem.note) body.append(h('p', 'ex-note', problem.note));
    const hint = h('p', 'ex-hint', '식으로 입력해도 됩니다: 0.866, √3/2, sqrt(3)/2, 1/3, cos(30) (각도는 도), pi/3');
    hint.id = pid('hint');
    body.append(hint);

    const groups = h('div', 'ex-groups');
    problem.groups.forEach((g, gi) => groups.append(buildGroup(g, gi)));
    body.append(groups);
    status.textContent = '';
  }

  function buildGroup(g: AnswerGroup, gi: number): HTMLElement {
    const single = g.labels.length === 1;
    const wrap = h('fieldset', single ? 'ex-group ex-group-single' : 'ex-group');
    wrap.dataset.group = g.id;
    const msg = h('p', 'ex-group-msg');
    msg.id = pid(`g${gi}-msg`);
    const view: GroupView = { group: g, fields: [], message: msg, last: null };
    wrap.append(h('legend', 'ex-legend', g.legend));
    const fields = h('div', single ? 'ex-fields ex-fields-1' : `ex-fields ex-fields-${g.labels.length}`);
    g.labels.forEach((lab, fi) => {
      const field = h('div', 'ex-field');
      const inputId = pid(`g${gi}-f${fi}`);
      // A lone field is named by the legend; its label repeats it for screen readers only.
      const label = h('label', single ? 'ex-sr' : 'ex-label', single ? g.legend : lab);
      label.htmlFor = inputId;
      const row = h('div', 'ex-input-row');
      const input = h('input', 'ex-input');
      input.id = inputId;
      input.type = 'text';
      input.autocomplete = 'off';
      input.spellcheck = false;
      input.setAttribute('autocapitalize', 'off');
      input.setAttribute('autocorrect', 'off');
      input.setAttribute('enterkeyhint', 'done');
      input.maxLength = 200;
      input.dataset.field = `${g.id}.${fi}`;
      const fb = h('span', 'ex-feedback');
      fb.id = `${inputId}-fb`;
      input.setAttribute('aria-describedby', `${fb.id} ${msg.id}`);
      row.append(input);
      if (g.kind === 'angle') row.append(h('span', 'ex-unit', '°'));
      field.append(label, row, fb);
      fields.append(field);
      view.fields.push({ input, feedback: fb });

      input.addEventListener(
        'input',
        () => {
          cancelPending(input);
          const t = window.setTimeout(() => {
            timers.delete(t);
            pending.delete(input);
            check(view, fi, true);
          }, CHECK_DELAY_MS);
          pending.set(input, t);
          timers.add(t);
        },
        { signal },
      );
      input.addEventListener(
        'keydown',
        (e) => {
          if (e.key === 'Enter' && !e.isComposing) check(view, fi, true);
        },
        { signal },
      );
      input.addEventListener('change', () => check(view, fi, false), { signal });
    });
    wrap.append(fields, msg);
    views.push(view);
    return wrap;
  }

  /** Checks the group of the field just edited, updates its feedback and announces it. */
  function check(view: GroupView, fieldIndex: number, speak: boolean): void {
    if (disposed) return;
    cancelPending(view.fields[fieldIndex].input);
    const inputs = view.fields.map((f) => f.input.value);
    const res = checkGroup(view.group, inputs);
    view.last = res;
    const single = view.fields.length === 1;
    res.fields.forEach((fc, i) => paintField(view.fields[i], fc, single));
    // A parse error is shown next to its field, and a lone field's plain verdict too: the group
    // line says only what the fields do not.
    const repeats =
      res.status === 'invalid' || (single && res.message === res.fields[0].message) || (single && res.status === 'correct' && !res.negated);
    view.message.textContent = repeats ? '' : res.status === 'correct' ? `✓ ${res.message}` : res.message;
    view.message.dataset.status = res.status;

    const fc = res.fields[fieldIndex];
    if (speak && fc.status !== 'empty') {
      const label = view.group.labels.length === 1 ? view.group.legend : `${view.group.legend} ${view.group.labels[fieldIndex]}`;
      const fieldMsg = fc.status === 'invalid' ? fc.message : FIELD_TEXT[fc.status];
      const groupMsg = res.status === 'correct' || res.status === 'wrong' ? ` ${res.message}` : '';
      announce(`${label}: ${fieldMsg}.${groupMsg}`);
    }
    updateProgress();
  }

  /** `detailed`: show the full message (a lone field), not just the verdict word. */
  function paintField(f: FieldView, fc: FieldCheck, detailed: boolean): void {
    f.input.dataset.status = fc.status;
    if (fc.status === 'empty') f.input.removeAttribute('aria-invalid');
    else f.input.setAttribute('aria-invalid', fc.status === 'correct' ? 'false' : 'true');
    f.feedback.dataset.status = fc.status;
    f.feedback.replaceChildren();
    if (fc.status === 'empty') return;
    const mark = h('span', 'ex-mark', FIELD_MARK[fc.status]);
    mark.setAttribute('aria-hidden', 'true');
    const text = fc.status === 'invalid' || (detailed && fc.status !== 'correct') ? fc.message : FIELD_TEXT[fc.status];
    // A correct field shows only its check mark; the word stays for screen readers.
    const words = h('span', fc.status === 'correct' ? 'ex-sr' : 'ex-feedback-text', text);
    f.feedback.append(mark, document.createTextNode(' '), words);
  }

  function updateProgress(): void {
    const attempted = views.some((v) => v.last && v.last.fields.some((f) => f.status !== 'empty' && f.status !== 'invalid'));
    const solved = views.length > 0 && views.every((v) => v.last?.status === 'correct');
    if (attempted) {
      const next = record(storage, exerciseId, problem.seed, solved);
      progress = {
        attempted: union(progress.attempted, next.attempted),
        solved: union(progress.solved, next.solved),
      };
      showProgress();
    }
    const done = views.filter((v) => v.last?.status === 'correct').length;
    if (solved) {
      status.textContent = '모두 정답입니다! 풀이 보기로 풀이를 비교하거나, 새 문제로 다시 연습해 보세요.';
      status.dataset.status = 'correct';
      if (!solvedShown) {
        solvedShown = true;
        announce('모두 정답입니다!');
      }
    } else {
      status.textContent = attempted ? `정답 ${done} / ${views.length}` : '';
      status.dataset.status = '';
    }
  }

  let solutionRendered = false;
  async function showSolution(): Promise<void> {
    if (solutionRendered) return;
    solutionRendered = true;
    const forProblem = problem;
    solution.replaceChildren(h('p', 'ex-loading', '풀이를 불러오는 중…'));
    await loadKatex();
    if (disposed || forProblem !== problem) return;
    const math: HTMLElement[] = [];
    const heading = h('p', 'ex-solution-title', '풀이');
    const list = h('ol', 'ex-steps');
    for (const step of problem.steps) {
      const li = h('li', 'ex-step');
      const text = h('p', 'ex-step-text', step.text);
      li.append(text);
      if (step.tex) {
        const m = h('div', 'ex-step-math', step.tex);
        // Inline mode with \displaystyle: display-sized, but KaTeX may break the line after
        // "=" or "≈" on a narrow screen instead of overflowing.
        m.dataset.tex = `\\displaystyle ${step.tex}`;
        math.push(m);
        li.append(m);
      }
      list.append(li);
    }
    solution.replaceChildren(heading, list);
    void typeset(math).then(markScrollable); // at once: KaTeX was awaited above
    markScrollable();
    revealBelow(solution);
  }

  /** A formula wider than the card scrolls sideways; such a region must be reachable by keyboard. */
  function markScrollable(): void {
    if (disposed || solution.hidden) return;
    solution.querySelectorAll<HTMLElement>('.ex-step-math').forEach((m) => {
      if (m.scrollWidth > m.clientWidth + 1) {
        m.tabIndex = 0;
        m.setAttribute('role', 'group');
        m.setAttribute('aria-label', '풀이 식 (좌우로 스크롤)');
      } else {
        m.removeAttribute('tabindex');
        m.removeAttribute('role');
        m.removeAttribute('aria-label');
      }
    });
  }
  let resizeTimer = 0;
  window.addEventListener(
    'resize',
    () => {
      window.clearTimeout(resizeTimer);
      timers.delete(resizeTimer);
      resizeTimer = window.setTimeout(() => {
        timers.delete(resizeTimer);
        markScrollable();
      }, 150);
      timers.add(resizeTimer);
    },
    { signal },
  );

  function setSolution(open: boolean): void {
    solution.hidden = !open;
    solutionBtn.setAttribute('aria-expanded', String(open));
    solutionBtn.textContent = open ? '풀이 숨기기' : '풀이 보기';
    if (open) {
      if (solutionRendered) markScrollable();
      void showSolution();
    }
  }

  function setProblem(seed: number): void {
    for (const input of Array.from(pending.keys())) cancelPending(input);
    problem = makeProblem(exerciseId, seed);
    solutionRendered = false;
    solution.replaceChildren();
    setSolution(false);
    buildBody();
  }

  solutionBtn.addEventListener('click', () => setSolution(solution.hidden), { signal });
  newBtn.addEventListener(
    'click',
    () => {
      setProblem(freshSeed(problem.seed));
      announce('새 문제를 만들었습니다. 답을 다시 입력하세요.');
    },
    { signal },
  );
  slideBtn.addEventListener(
    'click',
    () => {
      setProblem(0);
      announce('슬라이드의 원래 문제로 돌아왔습니다');
      newBtn.focus();
    },
    { signal },
  );

  showProgress();
  buildBody();

  return {
    dispose(): void {
      if (disposed) return;
      disposed = true;
      abort.abort();
      for (const t of timers) window.clearTimeout(t);
      timers.clear();
      card.remove();
    },
  };
}

/** Scrolls the nearest scrolling ancestor (the slide's text column, or the page) so `el`'s top shows. */
function revealBelow(el: HTMLElement): void {
  for (let p = el.parentElement; p; p = p.parentElement) {
    const oy = getComputedStyle(p).overflowY;
    if ((oy === 'auto' || oy === 'scroll') && p.scrollHeight > p.clientHeight) {
      const top = el.getBoundingClientRect().top - p.getBoundingClientRect().top;
      if (top > p.clientHeight - 60) p.scrollTop += top - 16;
      return;
    }
  }
  const top = el.getBoundingClientRect().top;
  if (top > window.innerHeight - 60) window.scrollBy({ top: top - 80 });
}

function union(a: readonly number[], b: readonly number[]): number[] {
  return Array.from(new Set([...a, ...b]));
}
