// The running deck's version (DeckSource.version, put in by the build): windows compare it before
// following each other, and the update check compares it with the server's.
declare const __DECK_VERSION__: string | undefined;

/** This build's version; 'dev' where no build put one in (unit tests). */
export const DECK_VERSION: string = typeof __DECK_VERSION__ === 'string' ? __DECK_VERSION__ : 'dev';
