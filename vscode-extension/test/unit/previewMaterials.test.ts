/**
 * The vehicle's materials reach the preview: a real mcl-lsp answers `mcl/preview` for the
 * hatchback example, and the preview's own scene building (src/webview/vehicleScene.ts, what the
 * viewer draws) must give three.js materials that look like the file's classes — car paint with
 * a clearcoat over the primary colour, see-through glass, mirroring chrome, matt rubber, glowing
 * lights — and a finish or wear control must change them. Skipped without a built mcl-lsp
 * ($MCL_LSP, $MCL_BUILD_DIR/lsp, ../build/lsp) or the examples.
 */
import { test, after } from 'node:test';
import * as assert from 'node:assert/strict';
import * as fs from 'fs';
import * as path from 'path';
import type * as THREE from 'three';
import { findBuiltTool } from '../support/serverBinary';
import { RunningServer } from '../support/languageServer';
import { PreviewParams, PreviewRequestMethod, PreviewResult } from '../../src/protocol';
import { parseVehicle, prepareVehicle } from '../../src/webview/vehicleScene';

const serverPath = findBuiltTool('MCL_LSP', 'lsp', 'mcl-lsp');
const examples = path.resolve(__dirname, '../../../..', 'examples');
const hatchback = path.join(examples, 'hatchback', 'hatchback.mcl');
const skip = serverPath === undefined ? 'no built mcl-lsp (set MCL_LSP or build into ../build)'
  : !fs.existsSync(hatchback) ? 'examples/hatchback is missing' : false;

/** The example with one more control, `shine`, that steers the paint's finish (roughness 1 - shine, clearcoat shine). */
function hatchbackWithShine(): string {
  const text = fs.readFileSync(hatchback, 'utf8');
  const start = 'Hatchback -> container(';
  assert.ok(text.includes(start), `${hatchback} no longer starts with "${start}"`);
  return text.replace(start, 'Hatchback -> finish(1 - shine, 0, shine), container(') + '\nattr float shine (0, 1, 1);\n';
}

type Physical = THREE.MeshPhysicalMaterial;

interface ShownVehicle {
  /** Every material on screen by its glTF name (paint, glass, chrome, rubber, light, light.2, …). */
  materials: Map<string, Physical>;
  /** The linear vertex colours drawn with the paint material. */
  paintColours: Array<[number, number, number]>;
}

let server: RunningServer | undefined;
let uri = '';

after(async () => {
  await server?.stop();
});

async function preview(values: PreviewParams['values']): Promise<ShownVehicle> {
  const params: PreviewParams = { textDocument: { uri }, values, seed: 1, primaryColor: '#ff0000', secondaryColor: '#202020' };
  const result = await server!.connection.sendRequest<PreviewResult>(PreviewRequestMethod, params);
  assert.equal(result.error, undefined, `mcl/preview failed: ${JSON.stringify(result.error)}`);
  const bytes = Buffer.from(result.glb!, 'base64');
  const gltf = await parseVehicle(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength));
  prepareVehicle(gltf.scene);
  const materials = new Map<string, Physical>();
  const paintColours: ShownVehicle['paintColours'] = [];
  gltf.scene.traverse((object) => {
    const mesh = object as THREE.Mesh;
    if (!mesh.isMesh) return;
    for (const material of (Array.isArray(mesh.material) ? mesh.material : [mesh.material]) as Physical[]) {
      materials.set(material.name, material);
      if (!material.name.startsWith('paint')) continue;
      const colours = mesh.geometry.getAttribute('color');
      const index = mesh.geometry.getIndex();
      assert.ok(colours !== undefined && index !== null, `${mesh.name}: the paint has vertex colours`);
      for (let i = 0; i < index.count; i += 7) {
        const v = index.getX(i);
        paintColours.push([colours.getX(v), colours.getY(v), colours.getZ(v)]);
      }
    }
  });
  return { materials, paintColours };
}

function material(vehicle: ShownVehicle, name: string): Physical {
  const found = vehicle.materials.get(name);
  assert.ok(found !== undefined, `no material "${name}" on screen; there are ${[...vehicle.materials.keys()].join(', ')}`);
  return found;
}

const luminance = (c: THREE.Color) => 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;

test('the preview draws the example vehicle with its materials, and finish and wear controls change them', { skip, timeout: 60_000 }, async () => {
  server = await RunningServer.start(serverPath!);
  // The example's include and model paths are relative: the server's workspace gets a copy.
  for (const folder of ['hatchback', 'common', 'parts'])
    fs.cpSync(path.join(examples, folder), path.join(server.workDir, folder), { recursive: true });
  uri = await server.open(path.join('hatchback', 'shiny-hatchback.mcl'), hatchbackWithShine());

  const shiny = await preview({ shine: 1 });
  const paint = material(shiny, 'paint.custom');
  assert.equal(paint.type, 'MeshPhysicalMaterial', 'the paint is a physical material (KHR_materials_clearcoat)');
  assert.ok(paint.clearcoat > 0.99, `the paint's clearcoat is ${paint.clearcoat}`);
  assert.ok(paint.roughness < 0.01, `shine 1 gives a roughness of 0, not ${paint.roughness}`);
  assert.ok(paint.vertexColors, 'the paint multiplies the vertex colours in');
  assert.equal(paint.color.getHex(), 0xffffff, 'the paint factor is white, so the vertex colours are the colour');
  const red = shiny.paintColours.filter(([r, g, b]) => r > 0.95 && g < 0.05 && b < 0.05).length;
  assert.ok(red > shiny.paintColours.length / 4, `${red} of ${shiny.paintColours.length} paint vertices carry the primary colour`);

  const glass = material(shiny, 'glass');
  assert.ok(glass.transparent, 'glass blends');
  assert.ok(glass.opacity < 0.31, `glass is see-through (opacity ${glass.opacity})`);
  assert.equal(glass.side, 2 /* THREE.DoubleSide */, 'glass is double-sided');
  assert.equal(glass.depthWrite, false, 'glass does not hide what is behind it');

  const chrome = material(shiny, 'chrome');
  assert.ok(chrome.metalness > 0.95, `chrome's metalness is ${chrome.metalness}`);
  assert.ok(chrome.roughness < 0.15, `chrome's roughness is ${chrome.roughness}`);

  const rubber = material(shiny, 'rubber');
  assert.ok(rubber.roughness >= 0.85 && luminance(rubber.color) < 0.1, `rubber is matt and dark (${rubber.roughness}, ${rubber.color.getHexString()})`);

  const lights = [...shiny.materials.values()].filter((m) => m.name.startsWith('light'));
  assert.ok(lights.length > 0, 'the lamps have light materials');
  for (const light of lights) assert.ok(luminance(light.emissive) > 0.1, `${light.name} glows (emissive #${light.emissive.getHexString()})`);

  // A control of the panel that the finish reads: the same vehicle, matt and without lacquer.
  const dull = await preview({ shine: 0.25 });
  const dullPaint = material(dull, 'paint.custom');
  assert.ok(Math.abs(dullPaint.roughness - 0.75) < 0.01, `shine 0.25 gives a roughness of 0.75, not ${dullPaint.roughness}`);
  assert.ok(Math.abs((dullPaint.clearcoat ?? 0) - 0.25) < 0.01, `shine 0.25 gives a clearcoat of 0.25, not ${dullPaint.clearcoat}`);

  // The built-in wear control: the paint roughens and loses its clearcoat, its colour fades, chrome dulls.
  const worn = await preview({ shine: 1, wear: 1 });
  const wornPaint = material(worn, 'paint.custom');
  assert.ok(wornPaint.roughness > 0.3, `worn paint is rough (${wornPaint.roughness})`);
  assert.ok(wornPaint.clearcoat < 0.5, `worn paint keeps ${wornPaint.clearcoat} of its clearcoat`);
  assert.ok(material(worn, 'chrome').roughness > chrome.roughness, 'worn chrome is rougher');
  const wornRed = worn.paintColours.filter(([r, g, b]) => r > 0.95 && g < 0.05 && b < 0.05).length;
  assert.ok(wornRed < red / 10, `the worn paint fades: ${wornRed} vertices are still the new red`);
  assert.ok(material(worn, 'glass').opacity < 0.31, 'worn glass stays see-through');
});
