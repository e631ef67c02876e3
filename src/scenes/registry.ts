// Scene modules by id: every `src/scenes/<id>.ts` becomes its own lazily loaded chunk.
import type { SceneId } from './catalog';
import type { SceneModule } from './types';

const modules = import.meta.glob<SceneModule>([
  './*.ts',
  '!./catalog.ts',
  '!./registry.ts',
  '!./runtime.ts',
  '!./types.ts',
  '!./url-state.ts',
]);

/** Loads scene `id`'s module, or null if there is none. */
export function loadScene(id: SceneId): Promise<SceneModule> | null {
  const load = modules[`./${id}.ts`];
  return load ? load() : null;
}
