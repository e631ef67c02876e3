// Types of chromium.mjs (plain ESM, shared with the measurement scripts).
/** Where Debian's full Chromium is (CHROMIUM_PATH overrides): the benchmark's and Lighthouse's browser. */
export declare const CHROMIUM_PATH: string;
/** Where Debian's headless shell is (HEADLESS_SHELL_PATH overrides): the browser tests' browser. */
export declare const HEADLESS_SHELL_PATH: string;
/** The flags every launch uses. */
export declare const CHROMIUM_FLAGS: readonly string[];
