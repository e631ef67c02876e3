// The content source of the built deck: slide content the page does not carry comes from the
// build's chapter chunks (src/build/content.ts), each imported once. A failed import (offline, a
// blip) is not remembered, so the next request tries again.
import { parts as koreanParts } from 'virtual:orientation-content';
import type { ContentSource } from './deck';

/** The chunks of an index: slides [from, to) and the import of their content. */
type Parts = readonly { from: number; to: number; load(): Promise<{ default: readonly string[] }> }[];

export function chunkContent(parts: Parts = koreanParts): ContentSource {
  const loaded = new Map<number, Promise<readonly string[]>>();
  return async (index) => {
    const at = parts.findIndex((p) => index >= p.from && index < p.to);
    if (at < 0) throw new Error(`no content chunk holds slide ${index + 1}`);
    let chunk = loaded.get(at);
    if (!chunk) {
      chunk = parts[at].load().then((m) => m.default);
      loaded.set(at, chunk);
      chunk.catch(() => loaded.delete(at));
    }
    return (await chunk)[index - parts[at].from];
  };
}
