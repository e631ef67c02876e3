// The room's QR code for any address (src/deck/hall/qr-view.ts, issue 22): the encoder's real limit
// at level M, measured at and around it; an address over it gets the slide's address alone when its
// scene state is what makes it long, else no code; nothing throws.
import { describe, expect, it } from 'vitest';
import { encode } from 'uqr';
import jsQR from 'jsqr';
import { QR_MAX_BYTES, qrContent, qrPath, withoutSceneState } from '../../src/deck/hall/qr-view';

const BASE = 'https://example.org/course/orientation/';
/** An address of exactly `n` bytes, its scene state (`#/40?value=…`) making up the length. */
const addressOf = (n: number): string => {
  const head = `${BASE}#/40?form=quat-wxyz&value=`;
  return head + 'x'.repeat(n - head.length);
};
const encodes = (text: string): boolean => {
  try {
    encode(text, { ecc: 'M', border: 4 });
    return true;
  } catch {
    return false;
  }
};

/** The text a camera reads from `qrPath`'s drawing (each module 4 px, black on white). */
function decode(path: { d: string; size: number }): string | null {
  const s = 4;
  const w = path.size * s;
  const px = new Uint8ClampedArray(w * w * 4).fill(255);
  for (const m of path.d.matchAll(/M(\d+) (\d+)/g)) {
    const [x, y] = [Number(m[1]), Number(m[2])];
    for (let dy = 0; dy < s; dy++)
      for (let dx = 0; dx < s; dx++) {
        const i = ((y * s + dy) * w + x * s + dx) * 4;
        px[i] = px[i + 1] = px[i + 2] = 0;
      }
  }
  return jsQR(px, w, w)?.data ?? null;
}

describe('the QR code of an address', () => {
  it('holds at most 2,331 bytes at level M (version 40, byte mode): the limit is the encoder’s own', () => {
    expect(QR_MAX_BYTES).toBe(2331);
    for (let n = QR_MAX_BYTES - 3; n <= QR_MAX_BYTES + 3; n++) {
      const text = addressOf(n);
      expect(text.length).toBe(n);
      expect(encodes(text), `${n} bytes`).toBe(n <= QR_MAX_BYTES);
      expect(qrPath(text) !== null, `${n} bytes`).toBe(n <= QR_MAX_BYTES);
    }
    // Bytes, not characters: 777 three-byte characters fit, 778 do not.
    expect(encodes('가'.repeat(777))).toBe(true);
    expect(qrPath('가'.repeat(777))).not.toBeNull();
    expect(encodes('가'.repeat(778))).toBe(false);
    expect(qrPath('가'.repeat(778))).toBeNull();
  });

  it('the drawing of the longest address decodes to it', () => {
    const text = addressOf(QR_MAX_BYTES);
    const path = qrPath(text)!;
    expect(path.size).toBe(177 + 8); // version 40 and the 4-module quiet zone
    expect(decode(path)).toBe(text);
  });

  it('a short address is encoded whole', () => {
    const href = `${BASE}#/31?t=0.25&mode=nlerp`;
    const c = qrContent(href);
    expect(c).toMatchObject({ state: 'full', text: href });
    expect(c.state !== 'none' && decode(c)).toBe(href);
  });

  it('at the limit the whole address; one byte over, the slide’s address alone', () => {
    expect(qrContent(addressOf(QR_MAX_BYTES))).toMatchObject({ state: 'full', text: addressOf(QR_MAX_BYTES) });
    const c = qrContent(addressOf(QR_MAX_BYTES + 1));
    expect(c).toMatchObject({ state: 'short', text: `${BASE}#/40` });
    expect(c.state !== 'none' && decode(c)).toBe(`${BASE}#/40`);
    // The rotation converter's longest field, typed in full-width commas: 600 characters, 5 kB in the URL.
    const typed = `1${'，'.repeat(594)}0，0，0`;
    expect(typed).toHaveLength(600);
    const href = `${BASE}?nosw#/40?form=quat-wxyz&value=${encodeURIComponent(typed)}&unit=rad`;
    expect(href.length).toBeGreaterThan(5000);
    expect(qrContent(href)).toMatchObject({ state: 'short', text: `${BASE}?nosw#/40` });
  });

  it('no code when even the slide’s address is too long, or there is no scene state to leave out; never throws', () => {
    const longPage = `${BASE}?${'a'.repeat(QR_MAX_BYTES)}`;
    expect(qrContent(`${longPage}#/3?t=0.5`)).toEqual({ state: 'none', bytes: `${longPage}#/3?t=0.5`.length });
    expect(qrContent(`${longPage}#/3`)).toEqual({ state: 'none', bytes: `${longPage}#/3`.length });
    expect(qrContent(longPage)).toEqual({ state: 'none', bytes: longPage.length });
    expect(qrContent(`${BASE}#/${'9'.repeat(3000)}`).state).toBe('none');
    for (const odd of ['', '#', '#/', '#/?', `${BASE}#/12?`, 'x'.repeat(100_000), `${BASE}#/1?a=\ud800`])
      expect(() => qrContent(odd)).not.toThrow();
  });

  it('leaves out only the scene state after #/N', () => {
    expect(withoutSceneState(`${BASE}?nosw#/12?t=1&a=2`)).toBe(`${BASE}?nosw#/12`);
    expect(withoutSceneState(`${BASE}#/12`)).toBeNull();
    expect(withoutSceneState(`${BASE}?print`)).toBeNull();
  });
});
