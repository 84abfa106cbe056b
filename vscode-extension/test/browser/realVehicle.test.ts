/**
 * A vehicle from the real generator on the preview page: mcl-gen turns an example program into
 * a .glb with red paint, and the page must show it. Skipped when mcl-gen is not built
 * ($MCL_GEN, $MCL_BUILD_DIR/engine, ../build/engine) or the examples are missing. A vehicle with
 * levels of detail (both forms of mcl-gen --lod) shows LOD 0 alone.
 */
import { test } from 'node:test';
import * as assert from 'node:assert/strict';
import { spawnSync } from 'child_process';
import * as fs from 'fs';
import * as os from 'os';
import * as path from 'path';
import type { PreviewNode } from '../../src/protocol';
import { findBuiltTool } from '../support/serverBinary';
import { extensionRoot, openPreviewPage, redShareInMiddle, send, waitUntilShown } from '../support/previewPage';

const generator = findBuiltTool('MCL_GEN', 'engine', 'mcl-gen');
const example = path.join(extensionRoot, '..', 'examples', 'hatchback', 'hatchback.mcl');
const skip = generator === undefined ? 'mcl-gen is not built' : !fs.existsSync(example) ? 'examples/hatchback is missing' : false;

interface GeneratedVehicle {
  glb: Buffer;
  nodes: PreviewNode[];  // every glTF node that holds a mesh
  json: { nodes?: Array<{ name?: string; mesh?: number }> };
}

function generate(dir: string, args: string[]): GeneratedVehicle {
  const output = path.join(dir, 'vehicle.glb');
  const generated = spawnSync(generator!, [example, '-o', output, ...args], { encoding: 'utf8' });
  assert.ok(
    generated.status === 0,
    `${generator} failed on ${example} (${generated.signal ?? `exit status ${generated.status}`}): ${generated.stderr}`,
  );
  const glb = fs.readFileSync(output);
  const json = JSON.parse(glb.toString('utf8', 20, 20 + glb.readUInt32LE(12))) as GeneratedVehicle['json'];
  const zero = { start: { line: 0, character: 0 }, end: { line: 0, character: 0 } };
  const nodes: PreviewNode[] = (json.nodes ?? [])
    .map((node, index) => ({ node, index }))
    .filter(({ node }) => node.mesh !== undefined)
    .map(({ node, index }) => ({ node: index, name: node.name ?? 'part', rule: 'Example', range: zero, ruleRange: zero }));
  assert.ok(nodes.length > 0, 'the example renders parts');
  return { glb, nodes, json };
}

async function show(page: Parameters<typeof send>[0], vehicle: GeneratedVehicle, requestId: number): Promise<void> {
  await send(page, { type: 'attributes', documentUri: 'file:///examples/hatchback.mcl', documentName: 'hatchback.mcl', attributes: [] });
  await send(page, { type: 'preview', requestId, result: { glb: vehicle.glb.toString('base64'), nodes: vehicle.nodes } });
  await waitUntilShown(page, requestId);
}

test('a generated example vehicle is shown on the page', { skip, timeout: 60_000 }, async () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'mcl-real-vehicle-'));
  const open = await openPreviewPage();
  try {
    await show(open.page, generate(dir, ['--seed', '3', '--primary', '#ff0000', '--secondary', '#202020']), 1);
    const share = await redShareInMiddle(open.page, '10-example-hatchback.png');
    assert.ok(share > 0.05, `only ${(share * 100).toFixed(1)}% of the middle shows the red paint`);
    assert.ok(Number(await open.page.locator('#viewport').getAttribute('data-parts')) > 0, 'parts can be picked');
    assert.deepEqual(open.errors, []);
  } finally {
    await open.browser.close();
    fs.rmSync(dir, { recursive: true, force: true });
  }
});

test('a vehicle with levels of detail shows LOD 0 only, in either form', { skip, timeout: 60_000 }, async () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'mcl-real-vehicle-lod-'));
  const open = await openPreviewPage();
  try {
    const shownParts = async () => Number(await open.page.locator('#viewport').getAttribute('data-parts'));
    const plain = generate(dir, ['--seed', '3']);
    await show(open.page, plain, 1);
    const lod0Parts = await shownParts();
    let requestId = 1;
    for (const form of ['msft', 'nodes']) {
      const vehicle = generate(dir, ['--seed', '3', '--lod', '3', '--lod-form', form]);
      // Every level's parts are offered for picking; only those on screen count.
      assert.equal(vehicle.nodes.length, 3 * plain.nodes.length, `${form}: the file holds three levels`);
      await show(open.page, vehicle, ++requestId);
      const parts = await shownParts();
      assert.equal(parts, lod0Parts, `${form}: the page shows LOD 0's ${lod0Parts} parts, not ${parts}`);
    }
    assert.deepEqual(open.errors, []);
  } finally {
    await open.browser.close();
    fs.rmSync(dir, { recursive: true, force: true });
  }
});
