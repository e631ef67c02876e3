// Scene modules by id: every `src/scenes/<id>/index.ts` becomes its own lazily loaded chunk.
// (The cast is checked where it matters: each index.ts declares `export const mount: MountScene`,
// which the lint requires and the compiler then checks.)
import type { SceneId } from './catalog';
import type { SceneModule } from './types';

const folders = import.meta.glob<SceneModule>('./*/index.ts');

/** Loads scene `id`'s module, or null if there is none. */
export function loadScene(id: SceneId): Promise<SceneModule> | null {
  const load = folders[`./${id}/index.ts`];
  return load ? load() : null;
}
