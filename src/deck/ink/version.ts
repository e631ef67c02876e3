// Where ink is kept: one localStorage key per slide under the deck's version, so a new deploy
// whose slides differ starts clean instead of putting old ink on the wrong slides. Small on
// purpose: the always-loaded controller uses it to decide whether to load the board at start.

export const INK_PREFIX = 'orientation:ink:';

/** The storage key of `slide`'s ink (1-based) in deck version `deck`. */
export function inkKey(deck: string, slide: number): string {
  return `${INK_PREFIX}${deck}:${slide}`;
}

/** localStorage, or null where it is blocked (some private modes): ink then lives for the page only. */
export function inkStorage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

/** True when deck version `deck` has stored ink. */
export function hasStoredInk(deck: string): boolean {
  const s = inkStorage();
  for (let i = 0; s && i < s.length; i++) if (s.key(i)?.startsWith(`${INK_PREFIX}${deck}:`)) return true;
  return false;
}

/** A short stable name of the deck's version: its slide titles and step counts (FNV-1a). */
export function deckVersion(slides: readonly { title: string; steps: number }[]): string {
  let h = 0x811c9dc5;
  const text = `${slides.length}\n${slides.map((s) => `${s.title}|${s.steps}`).join('\n')}`;
  for (let i = 0; i < text.length; i++) h = Math.imul(h ^ text.charCodeAt(i), 0x01000193);
  return (h >>> 0).toString(36);
}
