// The converter's fields: one editable text field per form (DOM contract: `[data-form]`,
// `select[data-euler-order]`, `select[data-euler-kind]`, `[data-angle-unit]`), the matrix layout
// toggle, the paste box, the messages under each field, the copy buttons and the links (to every
// form, to converter.html, to quaternion-box). It knows no math: it reports what was typed
// (PanelHandlers) and shows a ConverterModel. Which rows a slide shows is marked by class
// (`cv-aside`: not on the slide, `cv-tool`: only on converter.html) and laid out by converter.css.
import './converter.css';
import { euler, forms } from '../../math';
import type { RotationForm } from '../../math/forms';
import type { ConverterModel, ConverterState, FieldMessage } from './logic';
import { FORM_NAMES, unitLabel } from './messages';
import { el, option } from './dom';
import { setProse } from '../kit/tex';
import { tr } from '../../i18n/text';

type Setting = 'order' | 'kind' | 'unit' | 'layout';

export interface PanelHandlers {
  /** Text typed into a form's field: `live` while typing (refusals stay quiet), else Enter or leaving the field. */
  commit(form: RotationForm, text: string, live: boolean): void;
  setting(key: Setting, value: string): void;
  /** The paste box's text, read as `as` or as the form its count of numbers suggests. */
  paste(text: string, as?: RotationForm): void;
  /** "모든 표현 보기" pressed: true when the scene was shown with every form (the deck's focus view), else the link opens converter.html. */
  showAll(): boolean;
}

/** Where the rows lead: converter.html with this rotation, and the quaternion-box slide (null: no such slide). */
export interface PanelLinks {
  readonly page: string;
  readonly scene: string | null;
}

export type SlideFocus = 'all' | 'matrix' | 'euler';

export interface Rows {
  /** The slide's forms first (then the paste box), then the others. */
  readonly first: readonly RotationForm[];
  readonly rest: readonly RotationForm[];
  /** The forms a slide's panel shows (the focus view and converter.html show every one). */
  readonly onSlide: ReadonlySet<RotationForm>;
}

/** The rows a slide asks for: `euler` its Euler angles and the quaternion, `matrix` the quaternion and the matrices, `all` every form. */
export function rowOrder(focus: SlideFocus): Rows {
  const first: RotationForm[] = focus === 'matrix' ? ['quat-wxyz', 'mat3', 'mat4'] : focus === 'euler' ? ['euler', 'quat-wxyz'] : [];
  return { first, rest: forms.FORMS.filter((f) => !first.includes(f)), onSlide: new Set(first.length ? first : forms.FORMS) };
}

/** Forms whose numbers include angles (the unit select applies to them). */
const ANGLE_FORMS: readonly RotationForm[] = ['euler', 'axis-angle', 'rotvec'];

let count = 0;

export class ConverterPanel {
  readonly root: HTMLElement;
  private readonly fields = new Map<RotationForm, HTMLInputElement | HTMLTextAreaElement>();
  private readonly notes = new Map<RotationForm, HTMLElement>();
  private readonly labels = new Map<RotationForm, HTMLLabelElement>();
  private readonly rows = new Map<RotationForm, HTMLElement>();
  /** What render() last wrote into each field: leaving a field unchanged reads nothing. */
  private readonly written = new Map<RotationForm, string>();
  private readonly selects: Record<Setting, HTMLSelectElement | HTMLInputElement>;
  private readonly pasteField: HTMLInputElement;
  private readonly pasteNote: HTMLElement;
  private readonly codes: HTMLElement;
  private readonly link: HTMLAnchorElement;
  private readonly pageLinks: HTMLAnchorElement[];
  private readonly id = `cv${++count}`;

  constructor(
    parent: HTMLElement,
    private readonly handlers: PanelHandlers,
    rows: Rows,
  ) {
    this.root = el('div', { className: 'converter' });
    const unit = el('select', { className: 'cv-select' }, [
      option('deg', tr('도 (°)', 'Degrees (°)')),
      option('rad', tr('라디안 (rad)', 'Radians (rad)')),
    ]);
    unit.dataset.angleUnit = '';
    const order = el(
      'select',
      { className: 'cv-select' },
      euler.ORDERS.map((o) => option(o, o)),
    );
    order.dataset.eulerOrder = '';
    order.setAttribute('aria-label', tr('Euler 순서', 'Euler order'));
    const kind = el('select', { className: 'cv-select' }, [
      option('euler', tr('Euler (움직이는 축)', 'Euler (moving axes)')),
      option('fixed', tr('Fixed (고정 축)', 'Fixed (fixed axes)')),
    ]);
    kind.dataset.eulerKind = '';
    kind.setAttribute('aria-label', tr('Euler 종류', 'Euler kind'));
    const layout = el('input', { type: 'checkbox' });
    layout.dataset.matrixLayout = '';
    this.selects = { order, kind, unit, layout };
    const settings = this.labelled(tr('각도 단위', 'Angle unit'), unit, 'cv-settings');
    settings.classList.toggle('cv-aside', !ANGLE_FORMS.some((f) => rows.onSlide.has(f)));
    this.root.append(settings);
    for (const f of rows.first) this.root.append(this.row(f, rows.onSlide));
    this.pasteField = el('input', {
      className: 'cv-field',
      type: 'text',
      spellcheck: false,
      autocomplete: 'off',
      placeholder: tr('숫자 3, 4, 9, 16개 또는 코드 한 줄', '3, 4, 9 or 16 numbers, or a line of code'),
    });
    this.pasteField.dataset.paste = '';
    this.pasteNote = el('div', { className: 'cv-notes', id: `${this.id}-paste-note` });
    this.pasteNote.setAttribute('aria-live', 'polite');
    this.pasteField.setAttribute('aria-describedby', this.pasteNote.id);
    const pasteRow = this.fieldRow(
      label(tr('붙여넣기 (개수로 판단)', 'Paste (read by the count)')),
      this.pasteField,
      this.pasteNote,
      'cv-paste',
    );
    pasteRow.classList.add('cv-tool');
    this.root.append(pasteRow);
    for (const f of rows.rest) this.root.append(this.row(f, rows.onSlide));
    this.codes = el('div', { className: 'cv-code-list' });
    const details = el('details', { className: 'cv-codes cv-tool' }, [
      el('summary', { textContent: tr('코드로 복사 (cyclone, three.js, glm, SciPy)', 'Copy as code (cyclone, three.js, glm, SciPy)') }),
      this.codes,
    ]);
    this.link = el('a', {
      className: 'cv-link',
      textContent: tr('이 회전을 장면에서 보기 (quaternion-box)', 'Show this rotation in the scene (quaternion-box)'),
    });
    this.link.dataset.openScene = '';
    // On a slide: the way to the forms it leaves out; focused: to the page's paste box and code lines.
    const all = el('a', {
      className: 'cv-all',
      textContent: tr('모든 표현 보기 ▸', 'Show every form ▸'),
      target: '_blank',
      rel: 'noopener',
    });
    all.dataset.showAll = '';
    const page = el('a', {
      className: 'cv-page',
      textContent: tr('변환기 페이지 (붙여넣기, 코드 복사) ↗', 'Converter page (paste, copy as code) ↗'),
      target: '_blank',
      rel: 'noopener',
    });
    this.pageLinks = [all, page];
    this.root.append(details, el('div', { className: 'cv-links' }, [all, page, this.link]));
    parent.append(this.root);
    this.root.addEventListener('keydown', this.onKey);
    this.root.addEventListener('input', this.onInput);
    this.root.addEventListener('focusout', this.onLeave);
    this.root.addEventListener('change', this.onChange);
    this.root.addEventListener('click', this.onClick);
  }

  /** A labelled control in a row of its own. */
  private labelled(text: string, control: HTMLElement, cls: string): HTMLElement {
    control.id = `${this.id}-${cls}`;
    return el('div', { className: `cv-row ${cls}` }, [
      el('label', { className: 'cv-label', htmlFor: control.id, textContent: text }),
      control,
    ]);
  }

  /** A row: its head (label and extras), `body` (the field, or a line holding it), its messages. */
  private fieldRow(
    label: HTMLLabelElement,
    body: HTMLElement,
    note: HTMLElement,
    cls: string,
    extra: HTMLElement[] = [],
    field = body,
  ): HTMLElement {
    field.id = `${this.id}-${cls}`;
    label.htmlFor = field.id;
    const head = el('div', { className: 'cv-head' }, [label, ...extra]);
    return el('div', { className: `cv-row ${cls}` }, [head, body, note]);
  }

  /** One form's row: label (with the layout toggle), its field (with the Euler selects after it), its messages. */
  private row(form: RotationForm, onSlide: ReadonlySet<RotationForm>): HTMLElement {
    const multi = form === 'mat3' || form === 'mat4';
    const field = multi
      ? el('textarea', { className: 'cv-field', rows: form === 'mat3' ? 3 : 4, spellcheck: false, wrap: 'off' })
      : el('input', { className: 'cv-field', type: 'text', spellcheck: false, autocomplete: 'off' });
    field.dataset.form = form;
    const note = el('div', { className: 'cv-notes', id: `${this.id}-${form}-note` });
    note.setAttribute('aria-live', 'polite');
    field.setAttribute('aria-describedby', note.id);
    this.fields.set(form, field);
    this.notes.set(form, note);
    const extra: HTMLElement[] = [];
    if (form === 'mat3') {
      const toggle = el('label', { className: 'cv-toggle' }, [
        this.selects.layout,
        document.createTextNode(tr(' 열 우선으로 읽기 (OpenGL, fillGLArray)', ' Read column-major (OpenGL, fillGLArray)')),
      ]);
      extra.push(toggle);
    }
    const name = label(FORM_NAMES[form]);
    this.labels.set(form, name);
    // The Euler selects follow its field on one line while they fit (the field as wide as its text), else under it.
    const line = form === 'euler' ? el('div', { className: 'cv-line' }, [field, this.selects.order, this.selects.kind]) : field;
    const row = this.fieldRow(name, line, note, `cv-${form}`, extra, field);
    row.classList.toggle('cv-aside', !onSlide.has(form));
    this.rows.set(form, row);
    return row;
  }

  private readonly onKey = (e: KeyboardEvent) => {
    const t = e.target as HTMLElement;
    if (e.key !== 'Enter' || e.shiftKey || e.isComposing) return;
    if (t.dataset.form !== undefined) {
      e.preventDefault();
      this.handlers.commit(t.dataset.form as RotationForm, (t as HTMLInputElement).value, false);
    } else if (t === this.pasteField) {
      e.preventDefault();
      this.handlers.paste(this.pasteField.value);
    }
  };

  private readonly onInput = (e: Event) => {
    const t = e.target as HTMLInputElement;
    if (t.dataset.form !== undefined) {
      sizeToText(t);
      this.handlers.commit(t.dataset.form as RotationForm, t.value, true);
    } else if (t === this.pasteField && (e as InputEvent).inputType === 'insertFromPaste') this.handlers.paste(t.value);
  };

  private readonly onLeave = (e: FocusEvent) => {
    const t = e.target as HTMLInputElement;
    const form = t.dataset.form as RotationForm | undefined;
    if (form && t.value !== this.written.get(form)) this.handlers.commit(form, t.value, false);
  };

  private readonly onChange = (e: Event) => {
    const t = e.target as HTMLElement;
    for (const [key, control] of Object.entries(this.selects) as [Setting, HTMLSelectElement | HTMLInputElement][]) {
      if (control !== t) continue;
      const value = key === 'layout' ? ((control as HTMLInputElement).checked ? 'column' : 'row') : control.value;
      this.handlers.setting(key, value);
    }
  };

  private readonly onClick = (e: MouseEvent) => {
    const all = (e.target as HTMLElement).closest<HTMLAnchorElement>('a[data-show-all]');
    // A plain click shows every form in place; a modified one (new tab) and a deck without the focus view open the page.
    if (all && !(e.ctrlKey || e.metaKey || e.shiftKey || e.button !== 0) && this.handlers.showAll()) e.preventDefault();
    const b = (e.target as HTMLElement).closest<HTMLButtonElement>('button');
    if (!b) return;
    if (b.dataset.fix !== undefined && b.dataset.fixForm) this.handlers.commit(b.dataset.fixForm as RotationForm, b.dataset.fix, false);
    else if (b.dataset.pasteAs) this.handlers.paste(this.pasteField.value, b.dataset.pasteAs as RotationForm);
    else if (b.dataset.copy !== undefined) void this.copy(b);
  };

  private async copy(b: HTMLButtonElement): Promise<void> {
    const code = b.parentElement?.querySelector('code');
    const status = b.parentElement?.querySelector<HTMLElement>('.cv-copied');
    if (!code || !status) return;
    try {
      await navigator.clipboard.writeText(code.textContent ?? '');
      status.textContent = tr('복사했습니다', 'Copied');
    } catch {
      getSelection()?.selectAllChildren(code);
      status.textContent = tr(
        '복사하지 못했습니다: 선택된 코드를 Ctrl+C 로 복사하세요',
        'Could not copy: the code is selected; press Ctrl+C to copy it',
      );
    }
  }

  /** Shows `model` (and the state's settings) in every field that is not being typed into. */
  render(model: ConverterModel, state: ConverterState, links: PanelLinks): void {
    const focused = document.activeElement;
    for (const [form, field] of this.fields) {
      const name = `${FORM_NAMES[form]}${unitLabel(form, state.unit === 'deg')}`;
      const lab = this.labels.get(form);
      if (lab && lab.textContent !== name) lab.textContent = name;
      const text = model.texts[form];
      this.written.set(form, text);
      if (!(field === focused && form === state.form) && field.value !== text) field.value = text;
      sizeToText(field);
      // The field read (the others are written): what is said about it stays in view where room is short.
      this.rows.get(form)?.classList.toggle('cv-source', form === state.form);
      this.showMessages(form, model.messages[form]);
    }
    this.selects.order.value = state.order;
    this.selects.kind.value = state.kind;
    this.selects.unit.value = state.unit;
    (this.selects.layout as HTMLInputElement).checked = state.layout === 'column';
    this.renderCode(model);
    if (links.scene) this.link.href = links.scene;
    if (this.link.textContent !== model.boxLabel) this.link.textContent = model.boxLabel;
    this.link.hidden = links.scene === null;
    for (const a of this.pageLinks) a.href = links.page;
  }

  /** The messages under `form`'s field (a refused input's, or the model's). */
  showMessages(form: RotationForm, messages: readonly FieldMessage[]): void {
    const note = this.notes.get(form);
    const field = this.fields.get(form);
    if (!note || !field) return;
    note.replaceChildren(...messages.map((m) => messageLine(m, form)));
    field.setAttribute('aria-invalid', String(messages.some((m) => m.level === 'error')));
  }

  /** What the paste box read and the other readings of the same numbers (buttons). */
  showPaste(messages: readonly FieldMessage[], alternatives: readonly RotationForm[]): void {
    const buttons = alternatives.map((f) => {
      const b = el('button', {
        type: 'button',
        className: 'cv-button',
        textContent: tr(`${FORM_NAMES[f]} 로 읽기`, `Read as ${FORM_NAMES[f]}`),
      });
      b.dataset.pasteAs = f;
      return b;
    });
    this.pasteNote.replaceChildren(...messages.map((m) => messageLine(m, null)), ...buttons);
  }

  private renderCode(model: ConverterModel): void {
    if (this.codes.childElementCount !== model.code.length) {
      this.codes.replaceChildren(
        ...model.code.map(() => {
          const b = el('button', { type: 'button', className: 'cv-button', textContent: tr('복사', 'Copy') });
          b.dataset.copy = '';
          return el('div', { className: 'cv-code' }, [
            b,
            el('span', { className: 'cv-lib' }),
            el('code'),
            el('span', { className: 'cv-copied' }),
            el('p', { className: 'cv-code-note' }),
          ]);
        }),
      );
    }
    model.code.forEach((s, i) => {
      const row = this.codes.children[i] as HTMLElement;
      row.dataset.code = s.id;
      const [, lib, code, , note] = Array.from(row.children) as HTMLElement[];
      lib.textContent = s.label;
      if (code.textContent !== s.code) {
        code.textContent = s.code;
        (row.querySelector('.cv-copied') as HTMLElement).textContent = '';
      }
      note.textContent = s.note;
    });
  }

  destroy(): void {
    this.root.removeEventListener('keydown', this.onKey);
    this.root.removeEventListener('input', this.onInput);
    this.root.removeEventListener('focusout', this.onLeave);
    this.root.removeEventListener('change', this.onChange);
    this.root.removeEventListener('click', this.onClick);
    this.root.remove();
  }
}

/** A field's text length, for the CSS that sizes the Euler field to its text (`--cv-chars`). */
function sizeToText(field: HTMLInputElement | HTMLTextAreaElement): void {
  const n = String(field.value.length + 1);
  if (field.style.getPropertyValue('--cv-chars') !== n) field.style.setProperty('--cv-chars', n);
}

const label = (text: string): HTMLLabelElement => el('label', { className: 'cv-label', textContent: text });

/** One message line, with its fix button (which writes the corrected numbers into `form`'s field). */
function messageLine(m: FieldMessage, form: RotationForm | null): HTMLElement {
  const p = el('p', { className: `cv-msg cv-${m.level}` });
  setProse(p, m.text);
  if (m.fix && form) {
    const b = el('button', { type: 'button', className: 'cv-button', textContent: m.fix.label });
    b.dataset.fix = m.fix.text;
    b.dataset.fixForm = form;
    p.append(' ', b);
  }
  return p;
}
