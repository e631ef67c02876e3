// Freeing what a scene created: geometries, materials and their textures under a root, each once
// (a geometry shared by several meshes is freed once, after the last of them).
import type { Material, Object3D, Texture } from 'three';

type Disposable = { dispose(): void };

/** Disposes every geometry, material and texture under `root` (each once) and detaches it from its parent. */
export function disposeObject(root: Object3D): void {
  const seen = new Set<Disposable>();
  const addMaterial = (m: Material) => {
    for (const value of Object.values(m)) {
      if (value && typeof value === 'object' && (value as Texture).isTexture) seen.add(value as Texture);
    }
    seen.add(m);
  };
  root.traverse((o) => {
    const mesh = o as Object3D & { geometry?: Disposable; material?: Material | Material[] };
    if (mesh.geometry) seen.add(mesh.geometry);
    if (Array.isArray(mesh.material)) mesh.material.forEach(addMaterial);
    else if (mesh.material) addMaterial(mesh.material);
  });
  for (const d of seen) d.dispose();
  root.removeFromParent();
}
