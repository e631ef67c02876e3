// Where the class relay is, and what this browser keeps of a class: the presenter's room and
// secret (in this browser only, for every window of the deck, kept across a reload), or the
// student's own id for a room. The students' link carries the room and the relay, never the secret.
import { isId, newId } from '../shared/class-protocol.js';

/** A class this browser presents: its room, the presenter's secret, and the relay's address. */
export interface PresentedClass {
  readonly room: string;
  readonly secret: string;
  readonly relay: string;
}

/** What this page is in a class: the presenter's browser, a student's, or neither. */
export type ClassRole =
  | { readonly role: 'presenter'; readonly cls: PresentedClass }
  | { readonly role: 'student'; readonly room: string; readonly relay: string }
  | null;

const storeKey = (): string => `orientation-class:${location.pathname}`;

/** A relay address if `s` is one (ws:// or wss://, at most 512 characters), else null. */
export function relayAddress(s: string | null | undefined): string | null {
  if (!s || s.length > 512) return null;
  try {
    const u = new URL(s);
    return u.protocol === 'ws:' || u.protocol === 'wss:' ? u.href : null;
  } catch {
    return null;
  }
}

/** The relay this page uses: `?relay=ws://…`, else the build's default (VITE_CLASS_RELAY), else none. */
export function relayFrom(params: URLSearchParams): string | null {
  return relayAddress(params.get('relay')) ?? relayAddress(import.meta.env.VITE_CLASS_RELAY as string | undefined);
}

/** The class this browser presents, if one is open. */
export function presentedClass(storage: Storage | null = safeStorage()): PresentedClass | null {
  try {
    const o = JSON.parse(storage?.getItem(storeKey()) ?? 'null') as Partial<PresentedClass> | null;
    const relay = relayAddress(o?.relay);
    return o && isId(o.room) && isId(o.secret) && relay ? { room: o.room, secret: o.secret, relay } : null;
  } catch {
    return null;
  }
}

/** Opens a class on `relay`: a new room and secret, kept for every window of this deck in this browser. */
export function openClass(relay: string, storage: Storage | null = safeStorage()): PresentedClass {
  const cls = { room: newId(), secret: newId(), relay };
  storage?.setItem(storeKey(), JSON.stringify(cls));
  return cls;
}

/** Forgets the class this browser presents. */
export function closeClass(storage: Storage | null = safeStorage()): void {
  storage?.removeItem(storeKey());
}

/** True when a storage event is about the presented class. */
export function isClassStorageEvent(e: StorageEvent): boolean {
  return e.key === null || e.key === storeKey();
}

/** What this page is in a class: `?class=<room>` makes a student (with a relay), a stored class a presenter's window. */
export function classRole(params: URLSearchParams, storage: Storage | null = safeStorage()): ClassRole {
  const room = params.get('class');
  if (room !== null) {
    const relay = relayFrom(params);
    const mine = presentedClass(storage);
    // The presenter opening their own students' link is still the presenter.
    if (mine && mine.room === room) return { role: 'presenter', cls: mine };
    return isId(room) && relay ? { role: 'student', room, relay } : null;
  }
  const cls = presentedClass(storage);
  return cls ? { role: 'presenter', cls } : null;
}

/** The students' link: this deck's address with the room and the relay, on the slide `hash`. */
export function studentLink(cls: PresentedClass, hash = ''): string {
  const u = new URL(location.pathname, location.origin);
  u.searchParams.set('class', cls.room);
  u.searchParams.set('relay', cls.relay);
  return `${u.href}${hash}`;
}

/** This browser's id as a student of `room` (the key of their answers), made once and kept. */
export function studentId(room: string, storage: Storage | null = safeStorage()): string {
  const key = `orientation-student:${room}`;
  const kept = storage?.getItem(key);
  if (isId(kept)) return kept;
  const id = newId();
  try {
    storage?.setItem(key, id);
  } catch {
    /* storage full or off: an id for this visit */
  }
  return id;
}

function safeStorage(): Storage | null {
  try {
    return typeof localStorage === 'object' ? localStorage : null;
  } catch {
    return null;
  }
}

/** The sync scope of this page: a student's class is a lecture of its own (its channel, its stored ink). */
export function syncScope(params: URLSearchParams): string {
  const role = classRole(params);
  return role?.role === 'student' ? `:class:${role.room}` : '';
}
