import { describe, expect, it } from 'vitest';
import fs from 'node:fs';
import path from 'node:path';
import { SCENES } from '../../src/scenes/catalog';

const dir = path.resolve('src/scenes');
const folders = fs.readdirSync(dir, { withFileTypes: true }).filter((e) => e.isDirectory() && e.name !== 'kit');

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
});
