// The verdicts: a field's mark and words, its group's line, and what the live region says.
import { checkGroup, type FieldCheck, type GroupCheck } from '../check';
import { h } from './dom';
import type { FieldView, GroupView } from './fields';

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

/** The group line: a parse error is shown next to its field, and a lone field's plain verdict too. */
function groupLine(res: GroupCheck, single: boolean): string {
  const repeats =
    res.status === 'invalid' || (single && res.message === res.fields[0].message) || (single && res.status === 'correct' && !res.negated);
  if (repeats) return '';
  return res.status === 'correct' ? `✓ ${res.message}` : res.message;
}

/**
 * Judges the group of the field just edited and paints every field of it; returns what to
 * announce for that field (null when there is nothing to say).
 */
export function judgeGroup(view: GroupView, fieldIndex: number): string | null {
  const res = checkGroup(
    view.group,
    view.fields.map((f) => f.input.value),
  );
  view.last = res;
  const single = view.fields.length === 1;
  res.fields.forEach((fc, i) => paintField(view.fields[i], fc, single));
  view.message.textContent = groupLine(res, single);
  view.message.dataset.status = res.status;

  const fc = res.fields[fieldIndex];
  if (fc.status === 'empty') return null;
  const label = view.group.labels.length === 1 ? view.group.legend : `${view.group.legend} ${view.group.labels[fieldIndex]}`;
  const fieldMsg = fc.status === 'invalid' ? fc.message : FIELD_TEXT[fc.status];
  const groupMsg = res.status === 'correct' || res.status === 'wrong' ? ` ${res.message}` : '';
  return `${label}: ${fieldMsg}.${groupMsg}`;
}
