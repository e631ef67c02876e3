// The one table of keyboard shortcuts: the keyboard controller dispatches from it and the help
// overlay lists it. Keys are KeyboardEvent.key values; `Ctrl+z` means the key with Ctrl (or ⌘) held.

export type ActionName =
  | 'next'
  | 'prev'
  | 'first'
  | 'last'
  | 'escape'
  | 'overview'
  | 'presenter'
  | 'fullscreen'
  | 'blackout'
  | 'theme'
  | 'help'
  | 'draw'
  | 'undo'
  | 'laser'
  | 'spotlight'
  | 'qr'
  | 'focus';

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
  { keys: ['d', 'D'], label: 'D', action: 'draw', help: '그리기 모드 (펜 · 형광펜 · 지우개, Esc 로 끝내기)' },
  { keys: ['Ctrl+z', 'Ctrl+Z'], label: 'Ctrl+Z', action: 'undo', help: '잉크 되돌리기' },
  { keys: ['l', 'L'], label: 'L', action: 'laser', help: '레이저 포인터 (발표자 창의 현재 슬라이드 위에서도)' },
  { keys: ['x', 'X'], label: 'X', action: 'spotlight', help: '스포트라이트: 누르고 있는 동안 포인터 주변만 밝게' },
  { keys: ['q', 'Q'], label: 'Q', action: 'qr', help: '지금 화면의 QR 코드 (학생 휴대폰으로 열기)' },
  { keys: ['z', 'Z'], label: 'Z', action: 'focus', help: '장면 크게 보기: 장면이 슬라이드 전체를 채움 (Esc 또는 Z 로 돌아오기)' },
  { keys: ['?', 'h', 'H'], label: '? H', action: 'help', help: '단축키 도움말' },
];

/** Extra, non-table input described in the help overlay. */
export const OTHER_INPUT: readonly { label: string; help: string }[] = [
  { label: '숫자 + Enter', help: '해당 번호의 슬라이드로 이동' },
  { label: 'Ctrl+P', help: '인쇄 / PDF (슬라이드당 한 쪽)' },
  { label: '스와이프', help: '터치 화면에서 이전/다음' },
  { label: '스타일러스', help: '모드 전환 없이 바로 그리기 (손가락과 마우스는 장면 조작)' },
];

/** The shortcut bound to `key`, if any. */
export function shortcutFor(key: string): Shortcut | undefined {
  return SHORTCUTS.find((s) => s.keys.includes(key));
}

/** The table's name for a key event: `Ctrl+z` with Ctrl or ⌘ held, else the key itself. */
export function keyName(e: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'metaKey'>): string {
  return e.ctrlKey || e.metaKey ? `Ctrl+${e.key}` : e.key;
}

/** True when a key event belongs to a form control or editable text, not to the deck. */
export function isTypingTarget(target: EventTarget | null): boolean {
  if (!(target instanceof Element)) return false;
  if (target.closest('input, textarea, select, [contenteditable=""], [contenteditable="true"], .lil-gui')) return true;
  return false;
}
