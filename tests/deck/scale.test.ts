import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { FRAMES, frameFor } from '../../src/deck/scale';

describe('frameFor: the slide frame for a window', () => {
  it('16:9 for wide windows and 16:10 laptops, 4:3 for windows narrower than 3:2', () => {
    expect(frameFor(1280, 720, false)).toBe('wide');
    expect(frameFor(1920, 1080, false)).toBe('wide');
    expect(frameFor(1280, 800, false)).toBe('wide');
    expect(frameFor(1440, 960, false)).toBe('wide'); // exactly 3:2
    expect(frameFor(1024, 768, false)).toBe('tall');
    expect(frameFor(1400, 1050, false)).toBe('tall');
    expect(frameFor(768, 1024, false)).toBe('tall'); // a tablet held upright
  });

  it('print and the phone reading layout are never 4:3; a window of no height is wide', () => {
    expect(frameFor(1024, 768, true)).toBe('wide');
    expect(frameFor(1024, 0, false)).toBe('wide');
  });

  it('the frames are the sizes the stylesheet gives them', () => {
    const css = readFileSync('src/styles/base.css', 'utf8');
    const px = (block: string, name: string) => Number(new RegExp(`${block}[^}]*--${name}: (\\d+)px`).exec(css)?.[1]);
    expect(px(':root \\{', 'slide-width')).toBe(FRAMES.wide.width);
    expect(px(':root \\{', 'slide-height')).toBe(FRAMES.wide.height);
    expect(px("\\[data-frame='tall'\\] \\{", 'slide-width')).toBe(FRAMES.tall.width);
    expect(px("\\[data-frame='tall'\\] \\{", 'slide-height')).toBe(FRAMES.tall.height);
  });
});
