// The class's addresses and what a browser keeps of it (src/class/config.ts): a relay address is
// ws:// or wss:// only; the students' link carries the room and relay, never the secret; a page is
// a student only with a well-formed room and a relay; the presenter opening their own link stays
// the presenter; a student's id is made once per room.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { classRole, closeClass, openClass, presentedClass, relayAddress, studentId, studentLink, syncScope } from '../../src/class/config';
import { isId } from '../../src/shared/class-protocol.js';

/** A Storage that keeps strings in a Map, as localStorage does. */
function memoryStorage(): Storage {
  const m = new Map<string, string>();
  return {
    get length() {
      return m.size;
    },
    clear: () => m.clear(),
    getItem: (k) => m.get(k) ?? null,
    key: (i) => [...m.keys()][i] ?? null,
    removeItem: (k) => void m.delete(k),
    setItem: (k, v) => void m.set(k, String(v)),
  };
}

describe('the class config', () => {
  beforeEach(() => vi.stubGlobal('location', new URL('https://uni.example/course/orientation/?x=1#/4')));
  afterEach(() => vi.unstubAllGlobals());

  it('takes ws:// and wss:// relay addresses only', () => {
    expect(relayAddress('ws://127.0.0.1:1234')).toBe('ws://127.0.0.1:1234/');
    expect(relayAddress('wss://class.example.edu/class/')).toBe('wss://class.example.edu/class/');
    for (const bad of ['', null, undefined, 'http://x', 'javascript:alert(1)', 'ws//x', `ws://${'a'.repeat(600)}`])
      expect(relayAddress(bad)).toBeNull();
  });

  it('opens a class with a fresh room and secret, kept for this deck, and the link carries no secret', () => {
    const storage = memoryStorage();
    const cls = openClass('ws://127.0.0.1:1234/', storage);
    expect(isId(cls.room) && isId(cls.secret) && cls.room !== cls.secret).toBe(true);
    expect(presentedClass(storage)).toEqual(cls);
    const link = studentLink(cls, '#/12');
    const u = new URL(link);
    expect(u.origin + u.pathname).toBe('https://uni.example/course/orientation/');
    expect(u.searchParams.get('class')).toBe(cls.room);
    expect(u.searchParams.get('relay')).toBe('ws://127.0.0.1:1234/');
    expect(u.hash).toBe('#/12');
    expect(link).not.toContain(cls.secret);
    expect(classRole(new URLSearchParams(''), storage)).toEqual({ role: 'presenter', cls });
    // The presenter opening their own students' link is still the presenter.
    expect(classRole(u.searchParams, storage)).toEqual({ role: 'presenter', cls });
    closeClass(storage);
    expect(presentedClass(storage)).toBeNull();
    expect(classRole(new URLSearchParams(''), storage)).toBeNull();
  });

  it('makes a student only of a well-formed room with a relay', () => {
    const storage = memoryStorage();
    const room = 'A'.repeat(24);
    expect(classRole(new URLSearchParams(`class=${room}&relay=ws://h:1`), storage)).toEqual({ role: 'student', room, relay: 'ws://h:1/' });
    expect(syncScope(new URLSearchParams(`class=${room}&relay=ws://h:1`))).toBe(`:class:${room}`);
    for (const q of [`class=${room}`, `class=short&relay=ws://h:1`, `class=${room}<script>&relay=ws://h:1`, `class=${room}&relay=http://h`])
      expect(classRole(new URLSearchParams(q), storage)).toBeNull();
    expect(syncScope(new URLSearchParams(''))).toBe('');
  });

  it('keeps a student id per room, and damaged stored classes are none', () => {
    const storage = memoryStorage();
    const a = studentId('R'.repeat(22), storage);
    expect(isId(a)).toBe(true);
    expect(studentId('R'.repeat(22), storage)).toBe(a);
    expect(studentId('S'.repeat(22), storage)).not.toBe(a);
    for (const junk of [
      '{',
      'null',
      '[]',
      '{"room":"x","secret":"y","relay":"ws://h"}',
      JSON.stringify({ room: 'R'.repeat(22), secret: 'S'.repeat(22), relay: 'http://h' }),
    ]) {
      storage.setItem('orientation-class:/course/orientation/', junk);
      expect(presentedClass(storage)).toBeNull();
    }
  });
});
