// The action table (src/deck/actions.ts): registration, keys, runs, and its signals.
import { describe, expect, it, vi } from 'vitest';
import { Actions, keyName, titleOf, type Action } from '../../src/deck/actions';

const action = (name: string, extra: Partial<Action> = {}): Action => ({ name, label: name, run: () => {}, ...extra });

describe('the action table', () => {
  it('finds an action by name and by key, runs it with where the press came from', () => {
    const actions = new Actions();
    const run = vi.fn();
    actions.add(action('draw', { keys: ['d', 'D'], run }));
    actions.add(action('undo', { keys: ['Ctrl+z'] }));
    expect(actions.forKey('D')?.name).toBe('draw');
    expect(actions.forKey('Ctrl+z')?.name).toBe('undo');
    expect(actions.forKey('z')).toBeUndefined();
    expect(actions.run('draw', 'key')).toBe(true);
    expect(run).toHaveBeenCalledWith('key');
    expect(actions.run('nope')).toBe(false);
  });

  it('lists actions in registration order; a removed one is gone, its key free again', () => {
    const actions = new Actions();
    actions.add(action('prev'));
    const off = actions.add(action('next', { keys: ['n'] }));
    actions.add(action('help'));
    expect(actions.list().map((a) => a.name)).toEqual(['prev', 'next', 'help']);
    off();
    expect(actions.list().map((a) => a.name)).toEqual(['prev', 'help']);
    expect(actions.forKey('n')).toBeUndefined();
    expect(() => actions.add(action('other', { keys: ['n'] }))).not.toThrow();
  });

  it('refuses a name or a key registered twice, saying which', () => {
    const actions = new Actions();
    actions.add(action('laser', { keys: ['l', 'L'] }));
    expect(() => actions.add(action('laser'))).toThrow(/action "laser" is registered twice/);
    expect(() => actions.add(action('lamp', { keys: ['L'] }))).toThrow(/key "L" of action "lamp" already runs "laser"/);
  });

  it('tells run listeners before the action runs, and change listeners of adds, removals and refreshes', () => {
    const actions = new Actions();
    const order: string[] = [];
    actions.onRun((name) => order.push(`before ${name}`));
    const changed: string[] = [];
    const offChange = actions.onChange((name) => changed.push(name));
    const off = actions.add(action('qr', { run: () => order.push('qr ran') }));
    actions.run('qr');
    expect(order).toEqual(['before qr', 'qr ran']);
    actions.refresh('qr');
    off();
    expect(changed).toEqual(['qr', 'qr', 'qr']);
    offChange();
    actions.add(action('theme'));
    expect(changed).toHaveLength(3);
  });

  it('lists the inputs that are not keys, until their removal', () => {
    const actions = new Actions();
    const off = actions.describe({ keyLabel: '스와이프', help: '터치 화면에서 이전/다음' });
    expect(actions.otherInput()).toEqual([{ keyLabel: '스와이프', help: '터치 화면에서 이전/다음' }]);
    off();
    expect(actions.otherInput()).toEqual([]);
  });

  it('names key events as the table writes them, and titles buttons with the first key', () => {
    expect(keyName({ key: 'z', ctrlKey: true, metaKey: false })).toBe('Ctrl+z');
    expect(keyName({ key: 'Z', ctrlKey: false, metaKey: true })).toBe('Ctrl+Z');
    expect(keyName({ key: 'ArrowRight', ctrlKey: false, metaKey: false })).toBe('ArrowRight');
    expect(titleOf(action('next', { label: '다음', keyLabel: '→ ↓ Space PageDown' }))).toBe('다음 (→)');
    expect(titleOf(action('help', { label: '단축키 도움말', keyLabel: '? H' }))).toBe('단축키 도움말 (?)');
    expect(titleOf(action('pause', { label: '일시정지' }))).toBe('일시정지');
  });
});
