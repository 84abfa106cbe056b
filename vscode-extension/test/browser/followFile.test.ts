/**
 * The preview page when it follows another file (the host sends attributes for a new document):
 * the controls start at the new file's defaults, and the part picked in the old file is
 * forgotten. An edit of the same file still keeps the values the user set.
 */
import { test, before, after } from 'node:test';
import * as assert from 'node:assert/strict';
import * as path from 'path';
import type { Page } from 'playwright-core';
import type { AttributeInfo, PreviewNode } from '../../src/protocol';
import type { HostToPage, PageToHost } from '../../src/webview/messages';
import { buildBoxesGlb, testVehicle } from '../support/glb';
import { OpenPage, artifacts, nextOutgoing, openPreviewPage, outboxLength, send, waitUntilShown } from '../support/previewPage';

const wheelSize = (fallback: number): AttributeInfo => ({
  name: 'wheel_size', type: 'float', min: 0.3, max: 0.8, default: fallback, origin: 'declared', group: 'Attributes',
});
const doors = (fallback: number): AttributeInfo => ({
  name: 'doors', type: 'int', min: 2, max: 5, default: fallback, origin: 'declared', group: 'Attributes',
});
const range = (line: number) => ({ start: { line, character: 0 }, end: { line, character: 10 } });

let open: OpenPage;
let page: Page;

function nodesFor(count: number, rule: string): PreviewNode[] {
  return Array.from({ length: count }, (_, i) => ({ node: i, name: i === 0 ? 'Body' : 'Wheel', rule, range: range(3 + i), ruleRange: range(3 + i) }));
}

/** Sends the attributes of a file and returns the generate request the page answers with. */
async function showFile(name: string, attributes: AttributeInfo[]): Promise<Extract<PageToHost, { type: 'generate' }>> {
  const seen = await outboxLength(page);
  const message: HostToPage = { type: 'attributes', documentUri: `file:///cars/${name}`, documentName: name, attributes };
  await send(page, message);
  return nextOutgoing(page, 'generate', seen);
}

async function answer(request: Extract<PageToHost, { type: 'generate' }>, rule: string): Promise<void> {
  const boxes = testVehicle(request.params.values);
  await send(page, { type: 'preview', requestId: request.requestId, result: { glb: buildBoxesGlb(boxes).toString('base64'), nodes: nodesFor(boxes.length, rule) } });
  await waitUntilShown(page, request.requestId);
}

/** Moves the slider of `name` to `value`; returns the generate request that follows. */
async function slide(name: string, value: number): Promise<Extract<PageToHost, { type: 'generate' }>> {
  const seen = await outboxLength(page);
  await page.locator(`[data-attribute="${name}"] input[type=range]`).evaluate((slider, v) => {
    const input = slider as HTMLInputElement;
    input.value = String(v);
    input.dispatchEvent(new Event('input', { bubbles: true }));
  }, value);
  return nextOutgoing(page, 'generate', seen);
}

const sliderValue = (name: string) => page.locator(`[data-attribute="${name}"] input[type=range]`).inputValue().then(Number);

before(async () => {
  open = await openPreviewPage();
  page = open.page;
  await nextOutgoing(page, 'ready', 0);
  await send(page, { type: 'options', options: { showContainers: false, wireframe: false, autoGenerate: true } });
});

after(async () => {
  await open?.browser.close();
});

test('following another file: its defaults, not the values of the same names; no picked-part label of the old file', async (t) => {
  const carAttributes = [wheelSize(0.5), doors(4)];
  await answer(await showFile('car.mcl', carAttributes), 'Car');
  await answer(await slide('wheel_size', 0.75), 'Car');
  await page.getByRole('button', { name: 'Fit to view' }).click();
  const box = (await page.locator('#viewport').boundingBox())!;
  const seen = await outboxLength(page);
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await nextOutgoing(page, 'reveal', seen);
  const selection = page.locator('#selection');
  assert.match((await selection.textContent()) ?? '', /rendered by rule Car/);
  await page.screenshot({ path: path.join(artifacts, '30-car-picked.png') });

  await t.test('a file with the very same attributes starts at its defaults', async () => {
    const request = await showFile('truck.mcl', [wheelSize(0.5), doors(4)]);
    assert.deepEqual(request.params.values, { wheel_size: 0.5, doors: 4 }, 'wheel_size 0.75 of car.mcl must not carry over');
    assert.equal(await sliderValue('wheel_size'), 0.5, 'the slider shows the default');
    assert.equal(await page.locator('#document-name').textContent(), 'truck.mcl');
    await answer(request, 'Truck');
  });

  await t.test('the label of the part picked in the last file is gone', async () => {
    assert.equal(await selection.isHidden(), true, `still showing "${await selection.textContent()}"`);
    await page.screenshot({ path: path.join(artifacts, '31-truck-followed.png') });
  });

  await t.test('a file whose attributes of the same names have other defaults gets those', async () => {
    await answer(await slide('wheel_size', 0.7), 'Truck');
    const request = await showFile('van.mcl', [wheelSize(0.6), doors(3)]);
    assert.deepEqual(request.params.values, { wheel_size: 0.6, doors: 3 });
    assert.equal(await sliderValue('doors'), 3);
    await answer(request, 'Van');
  });

  await t.test('an edit of the same file still keeps the values the user set', async () => {
    await answer(await slide('wheel_size', 0.4), 'Van');
    const request = await showFile('van.mcl', [wheelSize(0.6), doors(3), { name: 'spoiler', type: 'bool', default: true, origin: 'declared', group: 'Attributes' }]);
    assert.deepEqual(request.params.values, { wheel_size: 0.4, doors: 3, spoiler: true });
    await answer(request, 'Van');
  });

  await t.test('going back to the first file starts at its defaults again', async () => {
    const request = await showFile('car.mcl', carAttributes);
    assert.deepEqual(request.params.values, { wheel_size: 0.5, doors: 4 });
    await answer(request, 'Car');
  });

  assert.deepEqual(open.errors, []);
});
