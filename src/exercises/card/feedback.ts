// The verdicts: a field's mark and words, its group's line, and what the live region says. All of
// it comes from one classification of the group's answer (classify.ts), so the marks and the
// line never disagree.
import { classify, plainText, type GroupCheck } from '../classify';
import type { FieldCheck } from '../check';
import { h } from './dom';
import type { FieldView, GroupView } from './fields';
import { renderRich } from './math';
import { lang } from '../../i18n/lang';
import { tr } from '../../i18n/text';

const FIELD_TEXT: Record<FieldCheck['status'], string> = {
  empty: '',
  invalid: tr('식 오류', 'Invalid'),
  correct: tr('정답', 'Correct'),
  close: tr('거의 맞음', 'Almost'),
  wrong: tr('틀림', 'Wrong'),
};

const FIELD_MARK: Record<FieldCheck['status'], string> = {
  empty: '',
  invalid: '⚠',
  correct: '✓',
  close: '≈',
  wrong: '✗',
};

/** Fills `el` with `text`: plain, or with its `$…$` parts typeset. */
export function setRich(el: HTMLElement, text: string): void {
  el.replaceChildren();
  if (text.includes('$')) renderRich(el, text);
  else el.textContent = text;
}

/**
 * English words are longer than a field four to a row is wide ("expression" would break inside):
 * there a parse error's words go to the group's line, full width, and the field keeps its mark.
 */
const errorsInGroupLine = (single: boolean): boolean => !single && lang() === 'en';

/** `detailed`: show the full message (a lone field: the group's line), not just the verdict word; `brief`: a parse error's words are on the group's line. */
function paintField(f: FieldView, fc: FieldCheck, detailed: boolean, brief: boolean): void {
  f.input.dataset.status = fc.status;
  if (fc.status === 'empty') f.input.removeAttribute('aria-invalid');
  else f.input.setAttribute('aria-invalid', fc.status === 'correct' ? 'false' : 'true');
  f.feedback.dataset.status = fc.status;
  f.feedback.replaceChildren();
  if (fc.status === 'empty') return;
  const mark = h('span', 'ex-mark', FIELD_MARK[fc.status]);
  mark.setAttribute('aria-hidden', 'true');
  const text =
    (fc.status === 'invalid' && !brief) || (detailed && fc.status !== 'correct' && fc.status !== 'invalid')
      ? fc.message
      : FIELD_TEXT[fc.status];
  // A correct field shows only its check mark; the word stays for screen readers.
  const words = h('span', fc.status === 'correct' ? 'ex-sr' : 'ex-feedback-text');
  // A parse error may quote what the student typed: always plain text.
  if (fc.status === 'invalid') words.textContent = text;
  else setRich(words, text);
  f.feedback.append(mark, document.createTextNode(' '), words);
}

/** The group line: a parse error is shown next to its field, and so is everything a lone field is told. */
function groupLine(res: GroupCheck, single: boolean): string {
  if (res.status === 'invalid') return '';
  if (single && (res.status === 'wrong' || (res.status === 'correct' && !res.negated))) return '';
  return res.status === 'correct' ? `✓ ${res.message}` : res.message;
}

/**
 * Judges the group of the field just edited and paints every field of it; returns what to
 * announce for that field (null when there is nothing to say).
 */
export function judgeGroup(view: GroupView, fieldIndex: number): string | null {
  const res = classify(
    view.group,
    view.fields.map((f) => f.input.value),
  );
  view.last = res;
  const single = view.fields.length === 1;
  const brief = errorsInGroupLine(single);
  res.fields.forEach((fc, i) => paintField(view.fields[i], fc, single, brief));
  const bad = res.status === 'invalid' && brief ? res.fields.findIndex((f) => f.status === 'invalid') : -1;
  // A parse error may quote what the student typed: plain text, like the field's own.
  if (bad >= 0) view.message.textContent = `⚠ ${view.group.labels[bad]}: ${res.fields[bad].message}`;
  else setRich(view.message, groupLine(res, single));
  view.message.dataset.status = res.status;
  view.message.dataset.kind = res.kind;

  const fc = res.fields[fieldIndex];
  if (fc.status === 'empty') return null;
  const legend = plainText(view.group.legend);
  const label = view.group.labels.length === 1 ? legend : `${legend} ${view.group.labels[fieldIndex]}`;
  const fieldMsg = fc.status === 'invalid' ? fc.message : FIELD_TEXT[fc.status];
  const groupMsg = res.status === 'correct' || res.status === 'wrong' ? ` ${plainText(res.message)}` : '';
  return `${label}: ${fieldMsg}.${groupMsg}`;
}
