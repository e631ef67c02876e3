// The one table of keyboard shortcuts: the keyboard controller dispatches from it and the help
// overlay lists it. Keys are KeyboardEvent.key values.

export type ActionName =
  'next' | 'prev' | 'first' | 'last' | 'escape' | 'overview' | 'presenter' | 'fullscreen' | 'blackout' | 'theme' | 'help';

export interface Shortcut {
  readonly keys: readonly string[];
  /** How the keys are shown in the help overlay. */
  readonly label: string;
  readonly action: ActionName;
  readonly help: string;
}

export const SHORTCUTS: readonly Shortcut[] = [
  { keys: ['ArrowRight', 'ArrowDown', ' ', 'PageDown', 'n'], label: '→ ↓ Space PageDown', action: 'next', help: '다음 (단계 → 슬라이드)' },
  { keys: ['ArrowLeft', 'ArrowUp', 'PageUp', 'p'], label: '← ↑ PageUp', action: 'prev', help: '이전' },
  { keys: ['Home'], label: 'Home', action: 'first', help: '처음 슬라이드' },
  { keys: ['End'], label: 'End', action: 'last', help: '마지막 슬라이드' },
  { keys: ['o', 'O'], label: 'O', action: 'overview', help: '전체 보기 (슬라이드 목록)' },
  { keys: ['Escape'], label: 'Esc', action: 'escape', help: '전체 보기 / 열린 창 닫기' },
  { keys: ['s', 'S'], label: 'S', action: 'presenter', help: '발표자 창 열기' },
  { keys: ['f', 'F'], label: 'F', action: 'fullscreen', help: '전체 화면' },
  { keys: ['b', 'B', '.'], label: 'B', action: 'blackout', help: '화면 가리기 (검은 화면)' },
  { keys: ['t', 'T'], label: 'T', action: 'theme', help: '밝은/어두운 테마 전환' },
  { keys: ['?', 'h', 'H'], label: '? H', action: 'help', help: '단축키 도움말' },
];

/** Extra, non-table input described in the help overlay. */
export const OTHER_INPUT: readonly { label: string; help: string }[] = [
  { label: '숫자 + Enter', help: '해당 번호의 슬라이드로 이동' },
  { label: 'Ctrl+P', help: '인쇄 / PDF (슬라이드당 한 쪽)' },
  { label: '스와이프', help: '터치 화면에서 이전/다음' },
];

/** The shortcut bound to `key`, if any. */
export function shortcutFor(key: string): Shortcut | undefined {
  return SHORTCUTS.find((s) => s.keys.includes(key));
}

/** True when a key event belongs to a form control or editable text, not to the deck. */
export function isTypingTarget(target: EventTarget | null): boolean {
  if (!(target instanceof Element)) return false;
  if (target.closest('input, textarea, select, [contenteditable=""], [contenteditable="true"], .lil-gui')) return true;
  return false;
}
