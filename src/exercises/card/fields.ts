// One answer group of the card: a fieldset with one text input per component, checked as the
// student types (debounced), on Enter and on change.
import type { AnswerGroup } from '../check';
import { plainText, type GroupCheck } from '../classify';
import type { CardContext } from './context';
import { h } from './dom';
import { renderRich } from './math';

/** Delay between the last keystroke and the check. */
export const CHECK_DELAY_MS = 300;

export interface FieldView {
  readonly input: HTMLInputElement;
  readonly feedback: HTMLElement;
}

export interface GroupView {
  readonly group: AnswerGroup;
  readonly fields: FieldView[];
  readonly message: HTMLElement;
  last: GroupCheck | null;
}

/** Checks field `fieldIndex` of `view`; `speak`: announce the verdict. */
export type CheckFn = (view: GroupView, fieldIndex: number, speak: boolean) => void;

/** The debounced checks waiting, one per input. */
export class PendingChecks {
  private readonly pending = new Map<HTMLInputElement, number>();

  constructor(private readonly ctx: CardContext) {}

  schedule(input: HTMLInputElement, run: () => void): void {
    this.cancel(input);
    const t = this.ctx.later(() => {
      this.pending.delete(input);
      run();
    }, CHECK_DELAY_MS);
    this.pending.set(input, t);
  }

  cancel(input: HTMLInputElement): void {
    const t = this.pending.get(input);
    if (t === undefined) return;
    this.ctx.cancel(t);
    this.pending.delete(input);
  }

  cancelAll(): void {
    for (const input of Array.from(this.pending.keys())) this.cancel(input);
  }
}

function makeInput(id: string, field: string): HTMLInputElement {
  const input = h('input', 'ex-input');
  input.id = id;
  input.type = 'text';
  input.autocomplete = 'off';
  input.spellcheck = false;
  input.setAttribute('autocapitalize', 'off');
  input.setAttribute('autocorrect', 'off');
  input.setAttribute('enterkeyhint', 'done');
  // No maxLength: a long paste reaches the parser whole, which says how long it may be.
  input.dataset.field = field;
  return input;
}

function listen(ctx: CardContext, pending: PendingChecks, input: HTMLInputElement, run: (speak: boolean) => void): void {
  const { signal } = ctx;
  input.addEventListener('input', () => pending.schedule(input, () => run(true)), { signal });
  input.addEventListener(
    'keydown',
    (e) => {
      if (e.key === 'Enter' && !e.isComposing) run(true);
    },
    { signal },
  );
  input.addEventListener('change', () => run(false), { signal });
}

/** Builds group number `gi`; its fields call `check` when they are to be judged. */
export function buildGroup(
  ctx: CardContext,
  pending: PendingChecks,
  g: AnswerGroup,
  gi: number,
  check: CheckFn,
): { el: HTMLElement; view: GroupView } {
  const single = g.labels.length === 1;
  const wrap = h('fieldset', single ? 'ex-group ex-group-single' : 'ex-group');
  wrap.dataset.group = g.id;
  const msg = h('p', 'ex-group-msg');
  msg.id = ctx.id(`g${gi}-msg`);
  const view: GroupView = { group: g, fields: [], message: msg, last: null };
  const legend = h('legend', 'ex-legend');
  renderRich(legend, g.legend);
  wrap.append(legend);
  const fields = h('div', single ? 'ex-fields ex-fields-1' : `ex-fields ex-fields-${g.labels.length}`);
  g.labels.forEach((lab, fi) => {
    const field = h('div', 'ex-field');
    const inputId = ctx.id(`g${gi}-f${fi}`);
    // A lone field is named by the legend; its label repeats it for screen readers only.
    const label = h('label', single ? 'ex-sr' : 'ex-label', single ? plainText(g.legend) : lab);
    label.htmlFor = inputId;
    const row = h('div', 'ex-input-row');
    const input = makeInput(inputId, `${g.id}.${fi}`);
    const fb = h('span', 'ex-feedback');
    fb.id = `${inputId}-fb`;
    input.setAttribute('aria-describedby', `${fb.id} ${msg.id}`);
    row.append(input);
    if (g.kind === 'angle') row.append(h('span', 'ex-unit', '°'));
    field.append(label, row, fb);
    fields.append(field);
    view.fields.push({ input, feedback: fb });
    listen(ctx, pending, input, (speak) => check(view, fi, speak));
  });
  wrap.append(fields, msg);
  return { el: wrap, view };
}
