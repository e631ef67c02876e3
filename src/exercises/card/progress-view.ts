// The card's progress line ("푼 문제 / 시도", kept in localStorage per exercise) and its status
// line ("정답 n / m", "모두 정답입니다!").
import type { ExerciseId } from '../catalog';
import { defaultStorage, loadProgress, progressOf, record, type ExerciseProgress, type StorageLike } from '../progress';
import type { CardContext } from './context';
import { h } from './dom';
import type { GroupView } from './fields';
import { tr } from '../../i18n/text';

function union(a: readonly number[], b: readonly number[]): number[] {
  return Array.from(new Set([...a, ...b]));
}

export class ProgressView {
  readonly counts = h('p', 'ex-progress');
  readonly status = h('p', 'ex-status');
  private readonly storage: StorageLike | null = defaultStorage();
  private progress: ExerciseProgress;
  private solvedShown = false;

  constructor(
    private readonly ctx: CardContext,
    private readonly id: ExerciseId,
  ) {
    this.status.id = ctx.id('status');
    this.progress = progressOf(loadProgress(this.storage), id);
    this.showCounts();
  }

  /** A new problem: nothing answered yet. */
  reset(): void {
    this.solvedShown = false;
    this.status.textContent = '';
  }

  /** Records an attempt of problem `seed` and shows where the student stands; `quiet`: answers restored after a reload, nothing to announce. */
  update(views: readonly GroupView[], seed: number, quiet = false): void {
    const attempted = views.some((v) => v.last && v.last.fields.some((f) => f.status !== 'empty' && f.status !== 'invalid'));
    const solved = views.length > 0 && views.every((v) => v.last?.status === 'correct');
    if (attempted) {
      const next = record(this.storage, this.id, seed, solved, this.ctx.notify);
      this.progress = {
        attempted: union(this.progress.attempted, next.attempted),
        solved: union(this.progress.solved, next.solved),
      };
      this.showCounts();
    }
    const done = views.filter((v) => v.last?.status === 'correct').length;
    if (solved) {
      this.status.textContent = tr(
        '모두 정답입니다! 풀이 보기로 풀이를 비교하거나, 새 문제로 다시 연습해 보세요.',
        'All correct! Compare your work with the solution (Show solution), or practice again with New problem.',
      );
      this.status.dataset.status = 'correct';
      if (!this.solvedShown) {
        this.solvedShown = true;
        if (!quiet) this.ctx.announce(tr('모두 정답입니다!', 'All correct!'));
      }
    } else {
      this.status.textContent = attempted ? tr(`정답 ${done} / ${views.length}`, `Correct: ${done} / ${views.length}`) : '';
      this.status.dataset.status = '';
    }
  }

  private showCounts(): void {
    const solved = this.progress.solved.length,
      tried = this.progress.attempted.length;
    this.counts.textContent = tr(`푼 문제 ${solved} / 시도 ${tried}`, `Solved ${solved} / tried ${tried}`);
  }
}
