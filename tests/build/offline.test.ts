import { describe, expect, it } from 'vitest';
import vm from 'node:vm';
import { fontFilesFor, precacheList, serviceWorkerSource } from '../../src/build/offline';

const css = [
  '@font-face{font-family:Noto Sans KR;src:url(./noto-sans-kr-1-400-normal-A.woff2)format("woff2"),url(./noto-sans-kr-1-400-normal-A.woff)format("woff");unicode-range:U+AC00-AC10,U+B000}',
  '@font-face{font-family:Noto Sans KR;src:url(./noto-sans-kr-2-400-normal-B.woff2)format("woff2");unicode-range:U+D000-D7A3}',
  '@font-face{font-family:Noto Sans KR;src:url(./noto-sans-kr-3-400-normal-C.woff2)format("woff2");unicode-range:U+0041}',
].join('');

describe('offline precache', () => {
  it('picks exactly the font subsets whose unicode-range holds a character of the deck', () => {
    expect([...fontFilesFor(css, '가')].sort()).toEqual(['noto-sans-kr-1-400-normal-A.woff2']); // U+AC00
    expect([...fontFilesFor(css, '\uB000 A')].sort()).toEqual(['noto-sans-kr-1-400-normal-A.woff2', 'noto-sans-kr-3-400-normal-C.woff2']);
    expect([...fontFilesFor(css, '힣')]).toEqual(['noto-sans-kr-2-400-normal-B.woff2']); // U+D7A3, the range's end
    expect(fontFilesFor(css, 'xyz').size).toBe(0);
  });

  it('precaches scripts, styles and woff2 fonts, but only the needed Korean subsets and no woff/ttf', () => {
    const files = [
      'assets/a.js',
      'assets/b.css',
      'assets/KaTeX_Main-X.woff2',
      'assets/KaTeX_Main-X.woff',
      'assets/KaTeX_Main-X.ttf',
      'assets/noto-sans-kr-1-400-normal-A.woff2',
      'assets/noto-sans-kr-2-400-normal-B.woff2',
      'index.html',
    ];
    expect(precacheList(files, new Set(['assets/noto-sans-kr-1-400-normal-A.woff2']))).toEqual([
      'assets/KaTeX_Main-X.woff2',
      'assets/a.js',
      'assets/b.css',
      'assets/noto-sans-kr-1-400-normal-A.woff2',
    ]);
  });

  it('writes a worker that precaches the page and versions its cache', () => {
    const src = serviceWorkerSource(['assets/a.js'], 'v1');
    expect(src).toContain("const CACHE = 'orientation-v1';");
    expect(src).toContain('const PRECACHE = ["./","./favicon.svg","assets/a.js"];');
    expect(() => new vm.Script(src)).not.toThrow(); // compiles (not run)
  });
});
