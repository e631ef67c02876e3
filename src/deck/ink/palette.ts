// Ink palette: shown in draw mode along the bottom-left edge. Tools (pen, highlighter, eraser),
// the theme's colours, three widths, undo, clear-slide, export and import, and "done".
import { INK_COLORS, type InkColor, type InkTool } from './model';
import type { InkTools, ToolName } from './tools';
import { tr } from '../../i18n/text';

export interface PaletteActions {
  undo(): void;
  clear(): void;
  exportFile(): void;
  importFile(text: string): void;
  done(): void;
}

const TOOLS: readonly { tool: ToolName; label: string; icon: string }[] = [
  { tool: 'pen', label: tr('펜', 'Pen'), icon: '<path d="M4 16l1-4 8.5-8.5a2.1 2.1 0 0 1 3 3L8 15z"/>' },
  { tool: 'highlighter', label: tr('형광펜', 'Highlighter'), icon: '<path d="M6 14l-2 3h5l1-1M6 14l7-10 4 3-7 10-4-3z"/>' },
  {
    tool: 'eraser',
    label: tr('지우개 (획 단위)', 'Eraser (whole strokes)'),
    icon: '<path d="M8 17h9M3.5 12.5l7-7 5 5-6.5 6.5H8z"/><path d="M7 9l5 5"/>',
  },
];

const COLOR_NAMES: Record<InkColor, string> = {
  fg: tr('글자색', 'Text colour'),
  accent: tr('파랑', 'Blue'),
  bad: tr('빨강', 'Red'),
  ok: tr('초록', 'Green'),
  highlight: tr('노랑', 'Yellow'),
};
const SIZE_NAMES = [tr('가늘게', 'Thin'), tr('보통', 'Medium'), tr('굵게', 'Thick')] as const;

const ACTIONS: readonly { act: keyof PaletteActions | 'import'; label: string; icon: string }[] = [
  { act: 'undo', label: tr('되돌리기 (Ctrl+Z)', 'Undo (Ctrl+Z)'), icon: '<path d="M7 5L3 9l4 4"/><path d="M3 9h9a5 5 0 0 1 0 10H9"/>' },
  {
    act: 'clear',
    label: tr('이 슬라이드의 잉크 모두 지우기', 'Clear this slide’s ink'),
    icon: '<path d="M4 6h12M8 6V4h4v2M6 6l1 11h6l1-11"/>',
  },
  { act: 'exportFile', label: tr('내보내기 (JSON 파일)', 'Export (JSON file)'), icon: '<path d="M10 3v10M6 9l4 4 4-4M4 16h12"/>' },
  { act: 'import', label: tr('가져오기 (JSON 파일)', 'Import (JSON file)'), icon: '<path d="M10 13V3M6 7l4-4 4 4M4 16h12"/>' },
  { act: 'done', label: tr('그리기 끝내기 (Esc)', 'Stop drawing (Esc)'), icon: '<path d="M4 10l4 4 8-8"/>' },
];

const icon = (body: string): string =>
  `<svg viewBox="0 0 20 20" width="20" height="20" fill="none" stroke="currentColor" stroke-width="1.8" stroke-linecap="round" stroke-linejoin="round" aria-hidden="true">${body}</svg>`;

function button(label: string, html: string, data: Record<string, string>): HTMLButtonElement {
  const b = Object.assign(document.createElement('button'), { type: 'button', title: label, innerHTML: html });
  b.setAttribute('aria-label', label);
  Object.assign(b.dataset, data);
  return b;
}

export class InkPalette {
  private readonly root: HTMLElement;
  private readonly status: HTMLElement;
  private readonly file: HTMLInputElement;
  private statusTimer = 0;
  private readonly onClick = (e: MouseEvent) => this.click(e);
  private readonly onFile = () => void this.readFile();

  constructor(
    private readonly tools: InkTools,
    private readonly actions: PaletteActions,
  ) {
    this.root = document.createElement('div');
    this.root.className = 'ink-palette';
    this.root.setAttribute('role', 'toolbar');
    this.root.setAttribute('aria-label', tr('잉크 도구', 'Ink tools'));
    this.root.hidden = true;
    const group = (label: string, items: HTMLElement[]) => {
      const g = Object.assign(document.createElement('div'), { className: 'ink-group' });
      g.setAttribute('role', 'group');
      g.setAttribute('aria-label', label);
      g.append(...items);
      return g;
    };
    this.root.append(
      group(
        tr('도구', 'Tool'),
        TOOLS.map((t) => button(t.label, icon(t.icon), { tool: t.tool })),
      ),
      group(
        tr('색', 'Colour'),
        INK_COLORS.map((c) => button(COLOR_NAMES[c], '<span class="ink-swatch" aria-hidden="true"></span>', { color: c })),
      ),
      group(
        tr('굵기', 'Width'),
        SIZE_NAMES.map((n, i) =>
          button(n, `<span class="ink-width" style="--w:${2 + i * 3}px" aria-hidden="true"></span>`, { size: String(i) }),
        ),
      ),
      group(
        tr('편집', 'Edit'),
        ACTIONS.map((a) => button(a.label, icon(a.icon), { act: a.act })),
      ),
    );
    this.file = Object.assign(document.createElement('input'), { type: 'file', accept: '.json,application/json', hidden: true });
    this.file.setAttribute('aria-hidden', 'true');
    this.file.tabIndex = -1;
    this.status = Object.assign(document.createElement('p'), { className: 'ink-status' });
    this.status.setAttribute('role', 'status');
    this.root.append(this.file, this.status);
    this.root.addEventListener('click', this.onClick);
    this.file.addEventListener('change', this.onFile);
    document.body.append(this.root);
    this.sync();
  }

  show(on: boolean): void {
    this.root.hidden = !on;
  }

  /** Shows a short message (export, import, storage) to the eye and to screen readers. */
  say(text: string): void {
    this.status.textContent = text;
    window.clearTimeout(this.statusTimer);
    this.statusTimer = window.setTimeout(() => (this.status.textContent = ''), 8000);
  }

  private click(e: MouseEvent): void {
    const b = (e.target as Element).closest<HTMLButtonElement>('button');
    if (!b) return;
    const { tool, color, size, act } = b.dataset;
    const t = this.tools;
    if (tool) t.tool = tool as ToolName;
    if (color && t.tool !== 'eraser') t.color[t.tool] = color as InkColor;
    if (size) t.size[t.tool] = Number(size) as 0 | 1 | 2;
    if (act === 'import') this.file.click();
    else if (act === 'undo' || act === 'clear' || act === 'exportFile' || act === 'done') this.actions[act]();
    this.sync();
  }

  private async readFile(): Promise<void> {
    const f = this.file.files?.[0];
    this.file.value = '';
    if (!f) return;
    if (f.size > 20 * 1024 * 1024) return this.say(tr('파일이 너무 큽니다 (20 MB 이하).', 'The file is too large (20 MB at most).'));
    this.actions.importFile(await f.text());
  }

  /** Marks the chosen tool, colour and width. */
  private sync(): void {
    const t = this.tools;
    const eraser = t.tool === 'eraser';
    this.root
      .querySelectorAll<HTMLButtonElement>('button[data-tool]')
      .forEach((b) => b.setAttribute('aria-pressed', String(b.dataset.tool === t.tool)));
    this.root.querySelectorAll<HTMLButtonElement>('button[data-color]').forEach((b) => {
      b.setAttribute('aria-pressed', String(!eraser && b.dataset.color === t.color[t.tool as InkTool]));
      b.disabled = eraser;
    });
    this.root
      .querySelectorAll<HTMLButtonElement>('button[data-size]')
      .forEach((b) => b.setAttribute('aria-pressed', String(Number(b.dataset.size) === t.size[t.tool])));
  }

  destroy(): void {
    window.clearTimeout(this.statusTimer);
    this.root.removeEventListener('click', this.onClick);
    this.file.removeEventListener('change', this.onFile);
    this.root.remove();
  }
}
