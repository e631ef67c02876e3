// The rotation converter links to scenes of the deck ("이 회전을 장면에서 보기"), in the deck and on
// converter.html: this Vite plugin writes the deck's first slide of each scene into both pages'
// `data-scene-slides`, so the link names the same slide from either (the deck's later chapters load
// lazily: their scenes are not in the page before that).
import type { Plugin } from 'vite';
import type { Slide } from './slides.ts';
import type { DeckSource } from './deck.ts';

/** Scene id → the 1-based number of the first slide that shows it. */
export function firstSlides(slides: readonly Slide[]): Record<string, number> {
  const out: Record<string, number> = {};
  slides.forEach((s, i) => {
    if (s.scene && !(s.scene.id in out)) out[s.scene.id] = i + 1;
  });
  return out;
}

/** Fills `data-scene-slides=""` in every page that has it (the deck and converter.html). */
export function sceneSlidesPlugin(deck: DeckSource): Plugin {
  return {
    name: 'orientation-scene-slides',
    transformIndexHtml: {
      order: 'pre',
      handler(html) {
        if (!html.includes('data-scene-slides=""')) return html;
        const table = JSON.stringify(firstSlides(deck.slides()));
        return html.replace('data-scene-slides=""', `data-scene-slides="${table.replace(/"/g, '&quot;')}"`);
      },
    },
  };
}
