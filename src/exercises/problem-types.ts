// The exercises' shared types: a problem, the numbers it was built from, its worked solution.
import type { Quat, Vec3 } from '../math';
import type { AnswerGroup } from './check';
import type { ExerciseId } from './catalog';

/**
 * One step of a worked solution: a sentence in the window's language (`$…$` marks inline TeX) and a display formula
 * (KaTeX source). A heading names the steps after it (which rotation they build) and has no number.
 */
export interface Step {
  readonly text: string;
  readonly tex?: string;
  readonly heading?: boolean;
}

/** The numbers a problem was built from (tests recompute the answers from these independently). */
export type ProblemData =
  | { readonly id: 'quat-basics'; readonly q: Quat }
  | { readonly id: 'quat-rotate-vector'; readonly axis: Vec3; readonly angleDeg: number; readonly p: Vec3 }
  | { readonly id: 'quat-from-axis-angle'; readonly items: readonly Turn[] }
  | { readonly id: 'quat-compose'; readonly first: Turn; readonly second: Turn }
  | { readonly id: 'angle-lerp'; readonly thetaDeg: number; readonly phiDeg: number; readonly t: number }
  | { readonly id: 'quat-two-vectors'; readonly v1: Vec3; readonly v2: Vec3 };

/** A rotation given as an axis and an angle in degrees; `name` is the axis's name if it has one. */
export interface Turn {
  readonly axis: Vec3;
  readonly angleDeg: number;
  readonly name?: 'x' | 'y' | 'z';
}

export interface Problem {
  readonly id: ExerciseId;
  /** 0 = the slide's own numbers; any other value reproduces a "새 문제" variant. */
  readonly seed: number;
  /** The numbers are not the lecture's own (a "새 문제" variant, or an exercise the deck added): "추가 연습". */
  readonly extra: boolean;
  /** Short heading of the card, in the window's language (as every text here: `tr`). */
  readonly title: string;
  /** The prompt; `$…$` marks inline KaTeX (shared by both languages). */
  readonly prompt: string;
  /** Extra note shown under the prompt (e.g. why −q is accepted). */
  readonly note?: string;
  readonly groups: readonly AnswerGroup[];
  readonly steps: readonly Step[];
  readonly data: ProblemData;
}

/** What a builder returns; the generator adds the id, seed, data and `extra`. */
export type Built = Omit<Problem, 'id' | 'seed' | 'data' | 'extra'>;
