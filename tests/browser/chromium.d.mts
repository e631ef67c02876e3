// Types of chromium.mjs (plain ESM, shared with the measurement scripts).
/** Where Debian's Chromium is (CHROMIUM_PATH overrides). */
export declare const CHROMIUM_PATH: string;
/** The flags every launch uses. */
export declare const CHROMIUM_FLAGS: readonly string[];
