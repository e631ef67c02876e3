// The class poll: every student's answer to one part of an exercise, binned by what the
// classifier says it is, for the presenter's histogram. Pure: no DOM.
//
//   binOf(problem, part, fields) → the bin of one answer, or null (not counted)
//   tally(id, part, answers)     → { total, bins } for the whole class
//
// The bins, from classify()'s kind (classify.ts):
//   right                                   → 'right'
//   negated, where the part is a rotation   → 'negated', counted as right ("정답 (−q, 같은 회전)")
//   negated, where q itself is asked        → 'negated' too, but as a mistake: right false and its
//     own label ("−q (부호 모두 반대)"). All −q answers to such a part are one slip (every sign
//     flipped), not "one sign" wrong, so they keep their own bar; whether a part is a rotation is
//     fixed per part (the same for every seed), so one tally never mixes the two. pollBins(group)
//     gives the part's bins with that label and flag.
//   conjugate, negated-conjugate            → 'conjugate'
//   scalar-last, negated-scalar-last        → 'scalar-last'
//   degrees-radians                         → 'degrees-radians'
//   other-order                             → 'other-order'
//   half-angle (θ where θ/2 belongs)        → 'half-angle' (the axis-angle cards' commonest slip)
//   sign-error                              → 'sign-error'
//   rounding                                → 'rounding' (a mistake, but its label says close)
//   invalid (typed, does not parse), and every other kind (unnormalized-axis,
//   not-unit, unreduced, wrapped, squared-norm, not-normalized, cross-order, printed-formula,
//   unknown)                                → 'other'
//
// Not counted (null, left out of the total): nothing typed, and any answer with a blank field
// (incomplete: the student has not finished the part; this includes a blank field beside an
// invalid one). An answer that cannot be a card's is not counted either: a part out of range, a
// seed that is not an integer in [0, 2³² − 1] (the seeds a card makes; makeProblem would wrap a
// larger one onto another problem), fields that are not an array of strings, or one with another
// number of fields than the part has. Absurd strings in the right number of fields (10 KB,
// `<script>`) are a student's typing: they do not parse, so they count as 'other' (the expression
// reader refuses anything over MAX_INPUT_LENGTH characters before parsing it). Nothing here throws
// on any input.
import type { AnswerGroup } from './check';
import { isExerciseId, type ExerciseId } from './catalog';
import { classify, type AnswerKind } from './classify';
import { makeProblem, type Problem } from './problems';
import { tr } from '../i18n/text';

export type PollBinId =
  | 'right'
  | 'negated'
  | 'conjugate'
  | 'scalar-last'
  | 'degrees-radians'
  | 'other-order'
  | 'half-angle'
  | 'sign-error'
  | 'rounding'
  | 'other';

export interface PollBinDef {
  readonly id: PollBinId;
  /** Short: at most 14 characters in Korean, 18 in English (a histogram bar's label). */
  readonly label: string;
  /** The bin counts as a right answer. */
  readonly right: boolean;
}

/** The bins in display order (right first, other last), as for a rotation part (−q right). */
export const POLL_BINS: readonly PollBinDef[] = [
  { id: 'right', label: tr('정답', 'Correct'), right: true },
  { id: 'negated', label: tr('정답 (−q, 같은 회전)', 'Correct (as −q)'), right: true },
  { id: 'conjugate', label: tr('켤레·역 (반대 회전)', 'Conjugate/inverse'), right: false },
  // "(x, y, z, w) 순서" is 15 characters: the tuple without its spaces keeps the label at 12.
  { id: 'scalar-last', label: tr('(x,y,z,w) 순서', '(x,y,z,w) order'), right: false },
  { id: 'degrees-radians', label: tr('도·라디안 혼동', 'Degrees/radians'), right: false },
  { id: 'other-order', label: tr('곱의 순서 반대', 'Order reversed'), right: false },
  { id: 'half-angle', label: tr('반각 대신 전체 각', 'θ instead of θ/2'), right: false },
  { id: 'sign-error', label: tr('부호 하나', 'One sign wrong'), right: false },
  { id: 'rounding', label: tr('반올림 (거의 맞음)', 'Rounding (almost)'), right: false },
  { id: 'other', label: tr('기타', 'Other'), right: false },
];

/** The 'negated' bin of a part where q itself is asked (not a rotation): −q is a mistake there. */
export const NEGATED_MISTAKE: PollBinDef = { id: 'negated', label: tr('−q (부호 모두 반대)', '−q (signs flipped)'), right: false };

/** The bins of one part in display order: POLL_BINS, with −q a mistake where the part is not a rotation. */
export function pollBins(group: AnswerGroup): readonly PollBinDef[] {
  return group.signFree === true ? POLL_BINS : POLL_BINS.map((b) => (b.id === 'negated' ? NEGATED_MISTAKE : b));
}

const BIN_OF_KIND: Partial<Record<AnswerKind, PollBinId>> = {
  right: 'right',
  negated: 'negated',
  conjugate: 'conjugate',
  'negated-conjugate': 'conjugate',
  'scalar-last': 'scalar-last',
  'negated-scalar-last': 'scalar-last',
  'degrees-radians': 'degrees-radians',
  'other-order': 'other-order',
  'half-angle': 'half-angle',
  'sign-error': 'sign-error',
  rounding: 'rounding',
};

/** A seed a card makes: an integer in [0, 2³² − 1]. */
const isSeed = (x: unknown): x is number => typeof x === 'number' && Number.isInteger(x) && x >= 0 && x <= 0xffffffff;

/** The part's group, or null when `part` does not name one. */
function groupOf(problem: Problem, part: number): AnswerGroup | null {
  if (!Number.isInteger(part) || part < 0 || part >= problem.groups.length) return null;
  return problem.groups[part];
}

/** The bin of `fields` as the answer to `group`; null when not counted. */
function binOfGroup(group: AnswerGroup, fields: unknown): PollBinId | null {
  if (!Array.isArray(fields) || fields.length !== group.expected.length) return null;
  if (!fields.every((s): s is string => typeof s === 'string')) return null;
  if (fields.some((s) => s.trim() === '')) return null;
  const { kind } = classify(group, fields);
  if (kind === 'empty' || kind === 'incomplete') return null; // a sparse array's holes: blank fields
  return BIN_OF_KIND[kind] ?? 'other';
}

/**
 * The bin of one student's answer to part `part` of `problem` (one string per field, as typed);
 * null when it is not counted: nothing or not everything typed, or not an answer a card can send
 * (see the head of this file). Never throws.
 */
export function binOf(problem: Problem, part: number, fields: readonly string[]): PollBinId | null {
  const group = groupOf(problem, part);
  return group ? binOfGroup(group, fields) : null;
}

export interface PollTally {
  /** The answers counted (the nulls of binOf left out). */
  readonly total: number;
  /** In display order; 'right' always, the others only when some answer is in them. */
  readonly bins: { readonly id: PollBinId; readonly label: string; readonly right: boolean; readonly count: number }[];
}

const isRecord = (x: unknown): x is Record<string, unknown> => typeof x === 'object' && x !== null;

/**
 * Tallies the class's answers to part `part` of exercise `id`: each `{ seed, fields }` (fields:
 * one array of strings per part) is classified against makeProblem(id, seed), built once per
 * seed. Bins with no answer are dropped, except 'right'. Labels and `right` follow the part (see
 * pollBins). Never throws on malformed answers: they are not counted.
 */
export function tally(
  id: ExerciseId,
  part: number,
  answers: Iterable<{ readonly seed: number; readonly fields: readonly (readonly string[])[] }>,
): PollTally {
  const counts = new Map<PollBinId, number>();
  const problems = new Map<number, Problem>();
  let total = 0;
  let defs: readonly PollBinDef[] = POLL_BINS;
  const known = typeof id === 'string' && isExerciseId(id);
  if (known && answers != null && typeof (answers as Partial<Iterable<unknown>>)[Symbol.iterator] === 'function') {
    let first = true;
    for (const a of answers as Iterable<unknown>) {
      if (!isRecord(a) || !isSeed(a.seed) || !Array.isArray(a.fields)) continue;
      let problem = problems.get(a.seed);
      if (!problem) {
        problem = makeProblem(id, a.seed);
        problems.set(a.seed, problem);
      }
      const group = groupOf(problem, part);
      if (!group) continue;
      if (first) {
        defs = pollBins(group);
        first = false;
      }
      const bin = binOfGroup(group, (a.fields as unknown[])[part]);
      if (bin === null) continue;
      total++;
      counts.set(bin, (counts.get(bin) ?? 0) + 1);
    }
  }
  const bins = defs
    .map((d) => ({ id: d.id, label: d.label, right: d.right, count: counts.get(d.id) ?? 0 }))
    .filter((b) => b.id === 'right' || b.count > 0);
  return { total, bins };
}
