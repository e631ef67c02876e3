// The deck's version file: `version.json` at the build's root, {"version", "slides"} — the version
// the build put into the page as DECK_VERSION (DeckSource.version, src/deck/deck-version.ts) and
// the slides' ids in order. An open page reads it from the network (never from a cache:
// src/deck/offline.ts; the service worker lets it through), offers "새 버전이 있습니다" when the
// version differs from its own, and reloads onto its slide's number in the new version.
import type { Plugin } from 'vite';
import type { DeckSource } from './deck.ts';

/** The file's name, at the build's root. */
export const VERSION_FILE = 'version.json';

/** What the file holds. */
export interface VersionFile {
  readonly version: string;
  /** Every slide's id, in the deck's order (slide n is `slides[n - 1]`). */
  readonly slides: readonly string[];
}

/** The file's text for this deck. */
export function versionFileSource(deck: DeckSource): string {
  const file: VersionFile = { version: deck.version(), slides: deck.slides().map((s) => s.id) };
  return `${JSON.stringify(file)}\n`;
}

/** Vite plugin: writes the version file into the build. */
export function versionPlugin(deck: DeckSource): Plugin {
  return {
    name: 'orientation-version',
    apply: 'build',
    generateBundle() {
      this.emitFile({ type: 'asset', fileName: VERSION_FILE, source: versionFileSource(deck) });
    },
  };
}
