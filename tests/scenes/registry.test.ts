import { describe, expect, it } from 'vitest';
import fs from 'node:fs';
import path from 'node:path';
import { SCENES } from '../../src/scenes/catalog';

const dir = path.resolve('src/scenes');
// Every folder but the kit is a scene.
const NOT_SCENES = ['kit'];
const folders = fs.readdirSync(dir, { withFileTypes: true }).filter((e) => e.isDirectory() && !NOT_SCENES.includes(e.name));

describe('scene folders', () => {
  it('every scene folder is a catalog id with an index.ts declaring its mount as a MountScene', () => {
    expect(folders.length).toBeGreaterThan(0);
    for (const f of folders) {
      expect(Object.keys(SCENES), `folder ${f.name}`).toContain(f.name);
      const index = fs.readFileSync(path.join(dir, f.name, 'index.ts'), 'utf8');
      expect(index, `${f.name}/index.ts`).toMatch(/export const mount: MountScene = defineScene\('([a-z0-9-]+)'/);
      expect(index.match(/defineScene\('([a-z0-9-]+)'/)?.[1], `${f.name}/index.ts names its own id`).toBe(f.name);
    }
  });

  it('src/scenes holds scene folders, the kit and the scene runtime only (no scene outside its folder)', () => {
    const files = fs.readdirSync(dir, { withFileTypes: true }).filter((e) => e.isFile() && e.name.endsWith('.ts'));
    expect(files.map((f) => f.name).sort()).toEqual(['catalog.ts', 'registry.ts', 'runtime.ts', 'types.ts', 'url-state.ts']);
  });

  it('every catalog id has its scene module', () => {
    for (const id of Object.keys(SCENES)) {
      expect(fs.existsSync(path.join(dir, id, 'index.ts')), id).toBe(true);
    }
  });
});
