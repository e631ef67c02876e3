// The shell's modes (src/deck/shell.ts) are the one list of page states: the stylesheets name no
// other `mode-*` class, every mode is read by a stylesheet or a test as its table says, and no
// other module writes classes or data attributes on <body>.
import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { MODES, modeClass, type Mode } from '../../src/deck/shell';

const files = (dir: string, ext: RegExp): { file: string; text: string }[] =>
  fs
    .readdirSync(dir, { recursive: true, encoding: 'utf8' })
    .filter((f) => ext.test(f))
    .map((f) => ({ file: path.join(dir, f), text: fs.readFileSync(path.join(dir, f), 'utf8') }));

const css = [...files('src', /\.css$/), { file: 'index.html', text: fs.readFileSync('index.html', 'utf8') }];
const code = files('src', /\.ts$/);
const tests = files('tests', /\.(ts|mjs)$/).filter((f) => !f.file.endsWith('shell.test.ts'));
const modes = Object.keys(MODES) as Mode[];

describe('the shell modes', () => {
  it('the stylesheets name only declared modes', () => {
    const named = new Set(css.flatMap((f) => [...f.text.matchAll(/\.mode-([a-z-]+)/g)].map((m) => m[1])));
    expect([...named].filter((m) => !(m in MODES))).toEqual([]);
  });

  it('every mode is read where its table says: by a stylesheet, or by the browser tests', () => {
    for (const mode of modes) {
      const readers = MODES[mode] === 'read by CSS' ? css : tests;
      const used = readers.filter((f) => new RegExp(`[.'"\`]${modeClass(mode)}\\b`).test(f.text)).map((f) => f.file);
      expect(used, `${modeClass(mode)} (${MODES[mode]})`).not.toEqual([]);
    }
  });

  it('only the shell module writes <body>’s classes and data attributes', () => {
    const writes =
      /document\.body\.(classList\.(add|remove|toggle)|dataset\.\w+\s*=|toggleAttribute|setAttribute|removeAttribute)|delete document\.body\.dataset/;
    const writers = code.filter((f) => writes.test(f.text)).map((f) => f.file);
    expect(writers).toEqual([path.join('src', 'deck', 'shell.ts')]);
  });
});
