/**
 * A vehicle from the real generator on the preview page: mcl-gen turns an example program into
 * a .glb with red paint, and the page must show it. Skipped when mcl-gen is not built
 * ($MCL_GEN, $MCL_BUILD_DIR/engine, ../build/engine) or the examples are missing.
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

test('a generated example vehicle is shown on the page', { skip, timeout: 60_000 }, async () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'mcl-real-vehicle-'));
  const open = await openPreviewPage();
  try {
    const output = path.join(dir, 'vehicle.glb');
    const generated = spawnSync(generator!, [example, '-o', output, '--seed', '3', '--primary', '#ff0000', '--secondary', '#202020'], {
      encoding: 'utf8',
    });
    assert.ok(
      generated.status === 0,
      `${generator} failed on ${example} (${generated.signal ?? `exit status ${generated.status}`}): ${generated.stderr}`,
    );
    const glb = fs.readFileSync(output);
    const json = JSON.parse(glb.toString('utf8', 20, 20 + glb.readUInt32LE(12))) as { nodes?: Array<{ name?: string; mesh?: number }> };
    const zero = { start: { line: 0, character: 0 }, end: { line: 0, character: 0 } };
    const nodes: PreviewNode[] = (json.nodes ?? [])
      .map((node, index) => ({ node, index }))
      .filter(({ node }) => node.mesh !== undefined)
      .map(({ node, index }) => ({ node: index, name: node.name ?? 'part', rule: 'Example', range: zero, ruleRange: zero }));
    assert.ok(nodes.length > 0, 'the example renders parts');

    await send(open.page, { type: 'attributes', documentUri: 'file:///examples/hatchback.mcl', documentName: 'hatchback.mcl', attributes: [] });
    await send(open.page, { type: 'preview', requestId: 1, result: { glb: glb.toString('base64'), nodes } });
    await waitUntilShown(open.page, 1);
    const share = await redShareInMiddle(open.page, '10-example-hatchback.png');
    assert.ok(share > 0.05, `only ${(share * 100).toFixed(1)}% of the middle shows the red paint`);
    assert.ok(Number(await open.page.locator('#viewport').getAttribute('data-parts')) > 0, 'parts can be picked');
    assert.deepEqual(open.errors, []);
  } finally {
    await open.browser.close();
    fs.rmSync(dir, { recursive: true, force: true });
  }
});
