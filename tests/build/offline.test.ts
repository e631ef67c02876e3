import { describe, expect, it } from 'vitest';
import vm from 'node:vm';
import { precacheList, serviceWorkerSource } from '../../src/build/offline';

describe('offline precache', () => {
  it('precaches scripts, styles, images and woff2 fonts, no woff/ttf, no page (pages are listed apart) and not the version file', () => {
    const files = [
      'assets/a.js',
      'assets/b.css',
      'assets/KaTeX_Main-X.woff2',
      'assets/KaTeX_Main-X.woff',
      'assets/KaTeX_Main-X.ttf',
      'assets/text-deck-400-A.woff2',
      'favicon.svg',
      'index.html',
      'version.json',
    ];
    expect(precacheList(files)).toEqual([
      'assets/KaTeX_Main-X.woff2',
      'assets/a.js',
      'assets/b.css',
      'assets/text-deck-400-A.woff2',
      'favicon.svg',
    ]);
  });

  it('writes a worker that precaches the page and versions its cache', () => {
    const src = serviceWorkerSource(['assets/a.js'], 'v1');
    expect(src).toContain("const CACHE = 'orientation-v1';");
    expect(src).toContain('const PRECACHE = ["./","./favicon.svg","assets/a.js"];');
    expect(src).toContain('const VERSION_FILE = "./version.json";');
    expect(() => new vm.Script(src)).not.toThrow(); // compiles (not run)
  });
});
