import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';
import { slidesPlugin } from './src/build/slides.ts';
import { offlinePlugin } from './src/build/offline.ts';
import { sceneSlidesPlugin } from './src/build/scene-slides.ts';
import { deckFontsPlugin } from './src/build/fonts.ts';
import { DeckSource } from './src/build/deck.ts';
import { versionPlugin } from './src/build/version.ts';

// The slides and the deck's text, read and parsed once for every plugin.
const deck = new DeckSource(fileURLToPath(new URL('.', import.meta.url)));

// `base: './'` makes dist/ work from any sub-path of a plain static server. Two pages: the deck
// (index.html) and the standalone rotation converter (converter.html).
export default defineConfig({
  base: './',
  // Read by src/deck/deck-version.ts.
  define: { __DECK_VERSION__: JSON.stringify(deck.version()) },
  plugins: [slidesPlugin(deck, { english: 'check' }), sceneSlidesPlugin(deck), deckFontsPlugin(deck), versionPlugin(deck), offlinePlugin()],
  build: {
    target: 'es2022',
    chunkSizeWarningLimit: 800,
    rolldownOptions: {
      input: {
        index: fileURLToPath(new URL('./index.html', import.meta.url)),
        converter: fileURLToPath(new URL('./converter.html', import.meta.url)),
      },
    },
  },
});
