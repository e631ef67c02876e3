import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';
import { slidesPlugin } from './src/build/slides.ts';
import { offlinePlugin } from './src/build/offline.ts';
import { fontSubsetsPlugin } from './src/build/fonts.ts';

// `base: './'` makes dist/ work from any sub-path of a plain static server.
export default defineConfig({
  base: './',
  plugins: [
    slidesPlugin(fileURLToPath(new URL('./slides', import.meta.url))),
    fontSubsetsPlugin(fileURLToPath(new URL('.', import.meta.url))),
    offlinePlugin(),
  ],
  build: {
    target: 'es2022',
    chunkSizeWarningLimit: 800,
  },
});
