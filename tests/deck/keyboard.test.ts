import { describe, expect, it } from 'vitest';
import { isCharacterKey } from '../../src/deck/keyboard';

const key = (k: string, mods: Partial<{ ctrlKey: boolean; metaKey: boolean; altKey: boolean }> = {}) => ({
  key: k,
  ctrlKey: false,
  metaKey: false,
  altKey: false,
  ...mods,
});

describe('isCharacterKey (WCAG 2.1.4: the keys that can be turned off)', () => {
  it('is true for letters, digits, punctuation and symbols, Hangul and astral characters included', () => {
    for (const k of ['b', 'B', '7', '?', '[', '+', 'ㅂ', '𝑞']) expect(isCharacterKey(key(k)), k).toBe(true);
  });

  it('is false for Space, named keys and any key with Ctrl, ⌘ or Alt', () => {
    for (const k of [' ', 'ArrowRight', 'PageDown', 'Home', 'End', 'Escape', 'Enter', 'F5']) expect(isCharacterKey(key(k)), k).toBe(false);
    expect(isCharacterKey(key('p', { ctrlKey: true }))).toBe(false);
    expect(isCharacterKey(key('z', { metaKey: true }))).toBe(false);
    expect(isCharacterKey(key('b', { altKey: true }))).toBe(false);
  });
});
