/**
 * The vehicle as the preview shows it, built from the generated .glb without a renderer: the
 * viewer draws this, and the tests (in Node, without a browser) read its meshes and materials.
 */
import type * as THREE from 'three';
import { GLTFLoader, GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';

/** Parses a .glb into three.js objects: GLTFLoader makes the materials from the file's. */
export function parseVehicle(glb: ArrayBuffer): Promise<GLTF> {
  const loader = new GLTFLoader();
  return new Promise<GLTF>((resolve, reject) => loader.parse(glb, '', resolve, reject));
}

/**
 * Makes the loaded scene the one on screen: LOD 0 alone, every mesh casting and receiving
 * shadows, and a material of its own per mesh (the loader shares them between parts; own copies
 * let one part be highlighted). The materials stay the file's, as GLTFLoader made them.
 */
export function prepareVehicle(root: THREE.Object3D): void {
  removeCoarserLevels(root);
  root.traverse((object) => {
    const mesh = object as THREE.Mesh;
    if (!mesh.isMesh) return;
    mesh.castShadow = true;
    mesh.receiveShadow = true;
    mesh.material = Array.isArray(mesh.material) ? mesh.material.map((m) => m.clone()) : mesh.material.clone();
  });
}

/**
 * Levels of detail written as sibling nodes (`mcl-gen --lod-form nodes`: NAME_LOD0, NAME_LOD1, …)
 * are coarser copies of the vehicle in the same place: the preview shows LOD 0 alone. Only
 * siblings of a NAME_LOD0 count, so a rule that happens to be called X_LOD1 stays. (MSFT_lod
 * levels are in no scene, so the loader never adds them.)
 */
export function removeCoarserLevels(root: THREE.Object3D): void {
  const coarser: THREE.Object3D[] = [];
  root.traverse((object) => {
    const lod0 = /^(.*)_LOD0$/.exec(object.name);
    if (lod0 === null || object.parent === null) return;
    for (const sibling of object.parent.children) {
      const level = /_LOD(\d+)$/.exec(sibling.name);
      if (sibling !== object && level !== null && Number(level[1]) > 0 && sibling.name === `${lod0[1]}_LOD${level[1]}`)
        coarser.push(sibling);
    }
  });
  for (const object of coarser) object.removeFromParent();
}
