// The deck's one action table. Each controller registers the actions it offers — name, keys,
// label, icon, help, run, pressed — and everything that triggers or lists actions reads the table:
// the keyboard controller (keys), the toolbar (icons), the help overlay (keys and help), the
// presenter window's buttons and touch (by name). Adding a tool is one module and one `add` (as
// reveal.js's addKeyBinding, with types). Keys are KeyboardEvent.key values; `Ctrl+z` means the
// key with Ctrl (or ⌘) held.

/** Where a run came from (a controller may treat a press of its button differently from its key). */
export type ActionVia = 'key' | 'button' | 'touch';

export interface Action {
  /** Unique among the registered actions; a toolbar button carries it as `data-action`. */
  readonly name: string;
  /** Keys that run it (KeyboardEvent.key values, `Ctrl+z` with Ctrl or ⌘). */
  readonly keys?: readonly string[];
  /** How the keys are written in the help overlay and tooltips, e.g. '→ ↓ Space PageDown'. */
  readonly keyLabel?: string;
  /** The button's name: what a press does, in a few words ('그리기 모드'). */
  readonly label: string;
  /** The help overlay's line (defaults to the label). */
  readonly help?: string;
  /** A 20×20 line icon (SVG path markup): the action gets a toolbar button. */
  readonly icon?: string;
  /** True for a toggle: the button shows `aria-pressed` from `pressed()`. */
  readonly pressed?: () => boolean;
  /** Also taken from a focused text field (Ctrl+P prints whatever has focus). */
  readonly whileTyping?: boolean;
  readonly run: (via: ActionVia) => void;
}

/** An input that is not one key (a number then Enter, a swipe, a stylus), listed in the help overlay. */
export interface InputHelp {
  readonly keyLabel: string;
  readonly help: string;
}

/** The table's name for a key event: `Ctrl+z` with Ctrl or ⌘ held, else the key itself. */
export function keyName(e: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'metaKey'>): string {
  return e.ctrlKey || e.metaKey ? `Ctrl+${e.key}` : e.key;
}

/** The key hint of a button's tooltip: the first part of the key label ('다음 (→)'). */
export function titleOf(a: Action): string {
  const key = a.keyLabel?.split(' ')[0];
  return key ? `${a.label} (${key})` : a.label;
}

type Listener = (name: string) => void;

export class Actions {
  private readonly table = new Map<string, Action>();
  private readonly inputs = new Set<InputHelp>();
  private readonly changed = new Set<Listener>();
  private readonly runs = new Set<Listener>();

  /** Registers `action`; returns the function that removes it. A name or key taken twice is a mistake. */
  add(action: Action): () => void {
    if (this.table.has(action.name)) throw new Error(`action "${action.name}" is registered twice`);
    for (const k of action.keys ?? []) {
      const other = this.forKey(k);
      if (other) throw new Error(`key "${k}" of action "${action.name}" already runs "${other.name}"`);
    }
    this.table.set(action.name, action);
    this.emit(this.changed, action.name);
    return () => {
      if (this.table.get(action.name) !== action) return;
      this.table.delete(action.name);
      this.emit(this.changed, action.name);
    };
  }

  /** Lists an input that is not a key of the table in the help overlay; returns its removal. */
  describe(input: InputHelp): () => void {
    this.inputs.add(input);
    return () => this.inputs.delete(input);
  }

  /** Every registered action, in registration order. */
  list(): Action[] {
    return [...this.table.values()];
  }

  /** The inputs described besides the table's keys. */
  otherInput(): InputHelp[] {
    return [...this.inputs];
  }

  get(name: string): Action | undefined {
    return this.table.get(name);
  }

  /** The action bound to `key` (a `keyName`), if any. */
  forKey(key: string): Action | undefined {
    for (const a of this.table.values()) if (a.keys?.includes(key)) return a;
    return undefined;
  }

  /** Runs action `name` if it is registered (its run listeners first); false if it is not. */
  run(name: string, via: ActionVia = 'button'): boolean {
    const a = this.table.get(name);
    if (!a) return false;
    this.emit(this.runs, name);
    a.run(via);
    return true;
  }

  /** Calls `fn(name)` before any action runs (the black screen lifts for anything but B); returns the unsubscribe. */
  onRun(fn: Listener): () => void {
    this.runs.add(fn);
    return () => this.runs.delete(fn);
  }

  /** Calls `fn(name)` when an action is added or removed, or its `pressed` state changed; returns the unsubscribe. */
  onChange(fn: Listener): () => void {
    this.changed.add(fn);
    return () => this.changed.delete(fn);
  }

  /** Says that action `name`'s `pressed()` may have changed (its button follows). */
  refresh(name: string): void {
    this.emit(this.changed, name);
  }

  private emit(set: ReadonlySet<Listener>, name: string): void {
    for (const fn of [...set]) fn(name);
  }
}
