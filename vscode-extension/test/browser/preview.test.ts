/**
 * The preview page in headless Chromium, outside VS Code: the test plays the host through the
 * page's message shim, answers its `generate` requests with generated .glb files, and checks
 * what is on screen. Screenshots go to test-artifacts/.
 */
import { test, before, after } from 'node:test';
import * as assert from 'node:assert/strict';
import * as path from 'path';
import type { Page } from 'playwright-core';
import type { AttributeInfo, PreviewNode } from '../../src/protocol';
import type { HostToPage, PageToHost } from '../../src/webview/messages';
import { buildBoxesGlb, testVehicle } from '../support/glb';
import {
  OpenPage,
  artifacts,
  nextOutgoing as nextPageMessage,
  openPreviewPage,
  outboxLength as pageOutboxLength,
  redShareInMiddle as pageRedShare,
  send as sendToPage,
  waitUntilShown,
} from '../support/previewPage';

const attributes: AttributeInfo[] = [
  { name: 'wheel_size', type: 'float', min: 0.3, max: 0.8, default: 0.5, origin: 'declared', group: 'Attributes', doc: 'Wheel diameter.' },
  { name: 'doors', type: 'int', min: 2, max: 5, default: 4, origin: 'declared', group: 'Attributes' },
  { name: 'spoiler', type: 'bool', default: false, origin: 'declared', group: 'Attributes' },
  { name: 'body_style', type: 'enum', values: ['sedan', 'coupe', 'wagon'], default: 'coupe', origin: 'declared', group: 'Attributes' },
  { name: 'tuning', type: 'float', default: 1.5, origin: 'declared', group: 'Attributes' },
  { name: 'width', type: 'float', min: 1.2, max: 2.5, default: 1.8, origin: 'builtin', group: 'Dimensions' },
  { name: 'height', type: 'float', min: 1.0, max: 2.0, default: 1.5, origin: 'builtin', group: 'Dimensions' },
  { name: 'length', type: 'float', min: 3.0, max: 5.5, default: 4.2, origin: 'builtin', group: 'Dimensions' },
  { name: 'bulge', type: 'float', min: 0, max: 1, default: 0, origin: 'shapeKey', group: 'Shape keys' },
];

const range = (line: number, from: number, to: number) => ({ start: { line, character: from }, end: { line, character: to } });

function nodesFor(count: number): PreviewNode[] {
  return Array.from({ length: count }, (_, i) => ({
    node: i,
    name: i === 0 ? 'Body' : 'Wheel',
    rule: i === 0 ? 'Car' : 'Wheels',
    range: i === 0 ? range(7, 7, 19) : range(9, 9, 22),
    ruleRange: i === 0 ? range(7, 0, 30) : range(9, 0, 40),
  }));
}

let open: OpenPage;
let page: Page;

const send = (message: HostToPage) => sendToPage(page, message);
const outboxLength = () => pageOutboxLength(page);
const nextOutgoing = <T extends PageToHost['type']>(type: T, seen: number) => nextPageMessage(page, type, seen);
const redShareInMiddle = (screenshotName: string) => pageRedShare(page, screenshotName);

/** Answers a generate request with the toy car built from its values, and waits until it is shown. */
async function answer(request: Extract<PageToHost, { type: 'generate' }>): Promise<void> {
  const boxes = testVehicle(request.params.values);
  const glb = buildBoxesGlb(boxes).toString('base64');
  await send({ type: 'preview', requestId: request.requestId, result: { glb, nodes: nodesFor(boxes.length) } });
  await waitUntilShown(page, request.requestId);
}

before(async () => {
  open = await openPreviewPage();
  page = open.page;
});

after(async () => {
  await open?.browser.close();
});

test('the preview page builds controls, renders the vehicle and asks again when a control changes', async (t) => {
  await nextOutgoing('ready', 0);
  await send({ type: 'options', options: { showContainers: false, wireframe: false, autoGenerate: true } });
  const seen = await outboxLength();
  await send({ type: 'attributes', documentUri: 'file:///cars/car.mcl', documentName: 'car.mcl', attributes });

  const first = await nextOutgoing('generate', seen);
  assert.deepEqual(first.params.values, {
    wheel_size: 0.5, doors: 4, spoiler: false, body_style: 'coupe', tuning: 1.5, width: 1.8, height: 1.5, length: 4.2, bulge: 0,
  });

  await t.test('controls follow the attribute kinds', async () => {
    assert.equal(await page.locator('[data-attribute="wheel_size"] input[type=range]').count(), 1);
    assert.equal(await page.locator('[data-attribute="doors"] input[type=range]').getAttribute('step'), '1');
    assert.equal(await page.locator('[data-attribute="spoiler"] input[type=checkbox]').count(), 1);
    const choices = page.locator('[data-attribute="body_style"] select option');
    assert.deepEqual(await choices.allTextContents(), ['sedan', 'coupe', 'wagon']);
    assert.equal(await page.locator('[data-attribute="body_style"] select').inputValue(), 'coupe');
    assert.equal(await page.locator('[data-attribute="tuning"] input[type=range]').count(), 0);
    assert.equal(await page.locator('[data-attribute="tuning"] input[type=number]').count(), 1);
    assert.equal(await page.locator('details[data-group="Dimensions"] [data-attribute="length"]').count(), 1);
    assert.equal(await page.locator('details[data-group="Shape keys"]').evaluate((d) => (d as HTMLDetailsElement).open), false);
    assert.equal(await page.locator('details[data-group="Attributes"]').evaluate((d) => (d as HTMLDetailsElement).open), true);
  });

  await answer(first);
  await t.test('the canvas shows the vehicle', async () => {
    const share = await redShareInMiddle('01-vehicle.png');
    assert.ok(share > 0.05, `only ${(share * 100).toFixed(1)}% of the middle is the vehicle's red`);
  });

  await t.test('moving a slider requests a preview with the new value', async () => {
    const before = await outboxLength();
    await page.locator('[data-attribute="wheel_size"] input[type=range]').evaluate((slider) => {
      const input = slider as HTMLInputElement;
      input.value = '0.75';
      input.dispatchEvent(new Event('input', { bubbles: true }));
    });
    const request = await nextOutgoing('generate', before);
    assert.equal(request.params.values.wheel_size, 0.75);
    assert.equal(request.params.values.doors, 4, 'other values stay');
    assert.equal(await page.locator('[data-attribute="wheel_size"] input[type=number]').inputValue(), '0.75');
    await answer(request);
    await page.screenshot({ path: path.join(artifacts, '02-big-wheels.png') });
  });

  await t.test('choosing an enum value in the drop-down requests a preview with its name', async () => {
    const before = await outboxLength();
    await page.locator('[data-attribute="body_style"] select').selectOption('wagon');
    const request = await nextOutgoing('generate', before);
    assert.equal(request.params.values.body_style, 'wagon');
    assert.equal(request.params.values.wheel_size, 0.75, 'other values stay');
    await answer(request);
  });

  await t.test('Randomize draws every attribute in its range and a new seed', async () => {
    const before = await outboxLength();
    const outbox = await page.evaluate(() => (window as unknown as { mclPreviewOutbox: PageToHost[] }).mclPreviewOutbox);
    const previous = outbox.filter((m): m is Extract<PageToHost, { type: 'generate' }> => m.type === 'generate').pop()!;
    await page.getByRole('button', { name: 'Randomize' }).click();
    const request = await nextOutgoing('generate', before);
    const values = request.params.values;
    for (const attribute of attributes) {
      const value = values[attribute.name];
      if (attribute.type === 'bool') {
        assert.equal(typeof value, 'boolean', attribute.name);
        continue;
      }
      if (attribute.type === 'enum') {
        assert.ok(attribute.values!.includes(String(value)), `${attribute.name} = ${value} is none of its values`);
        assert.equal(await page.locator('[data-attribute="body_style"] select').inputValue(), value, 'the drop-down shows it');
        continue;
      }
      assert.equal(typeof value, 'number', attribute.name);
      if (attribute.type === 'int') assert.ok(Number.isInteger(value), `${attribute.name} = ${value} is not whole`);
      if (attribute.min !== undefined && attribute.max !== undefined) {
        assert.ok((value as number) >= attribute.min && (value as number) <= attribute.max, `${attribute.name} = ${value} outside its range`);
      }
    }
    assert.equal(values.tuning, 1.5, 'an unbounded number keeps its value');
    const changed = attributes.filter((a) => a.type === 'float' && a.min !== undefined && values[a.name] !== previous.params.values[a.name]);
    assert.ok(changed.length >= 4, `Randomize changed only ${changed.map((a) => a.name).join(', ')}`);
    assert.notEqual(request.params.seed, previous.params.seed);
    assert.equal(
      Number(await page.locator('[data-attribute="width"] input[type=range]').inputValue()),
      values.width,
      'the slider shows the drawn value',
    );
    await answer(request);
    const share = await redShareInMiddle('03-randomized.png');
    assert.ok(share > 0.03, `after Randomize only ${(share * 100).toFixed(1)}% of the middle is the vehicle`);
  });

  await t.test('an error keeps the last vehicle under a banner naming the error and its line', async () => {
    const before = await outboxLength();
    await page.getByRole('button', { name: 'Generate' }).click();
    const request = await nextOutgoing('generate', before);
    await send({
      type: 'preview',
      requestId: request.requestId,
      result: { nodes: [], error: { message: "MCL002 unknown rule 'Wheelz'", range: range(11, 4, 10) } },
    });
    const banner = page.locator('#banner');
    await banner.waitFor({ state: 'visible' });
    const text = await banner.textContent();
    assert.match(text ?? '', /MCL002 unknown rule 'Wheelz' \(line 12\)/);
    const share = await redShareInMiddle('04-error-banner.png');
    assert.ok(share > 0.03, 'the last good vehicle stays on screen');
    const beforeClick = await outboxLength();
    await banner.click();
    const reveal = await nextOutgoing('reveal', beforeClick);
    assert.deepEqual(reveal.range, range(11, 4, 10), 'a click on the banner shows the error in the editor');

    // An error in an included file names that file.
    const second = await outboxLength();
    await page.getByRole('button', { name: 'Generate' }).click();
    const request2 = await nextOutgoing('generate', second);
    await send({
      type: 'preview',
      requestId: request2.requestId,
      result: { nodes: [], error: { message: 'MCL003 unknown model', range: range(2, 0, 4), uri: 'file:///cars/common/wheels.mcl' } },
    });
    await page.waitForFunction(() => /wheels\.mcl line 3/.test(document.getElementById('banner')!.textContent ?? ''));
    await answer(await (async () => {
      const again = await outboxLength();
      await page.getByRole('button', { name: 'Generate' }).click();
      return nextOutgoing('generate', again);
    })());
    assert.equal(await banner.isHidden(), true, 'the banner goes when the file is good again');
  });

  await t.test('an answer older than the one on screen is dropped', async () => {
    const shown = Number(await page.evaluate(() => document.body.dataset.previewRequest));
    await send({ type: 'preview', requestId: shown - 1, result: { nodes: [], error: { message: 'stale', range: range(0, 0, 1) } } });
    await page.waitForTimeout(100);
    assert.equal(await page.locator('#banner').isHidden(), true);
  });

  await t.test('a .glb the page cannot read is an error in the banner, not a broken page', async () => {
    const before = await outboxLength();
    await page.getByRole('button', { name: 'Generate' }).click();
    const request = await nextOutgoing('generate', before);
    await send({ type: 'preview', requestId: request.requestId, result: { glb: Buffer.from('not a glb').toString('base64'), nodes: [] } });
    await page.waitForFunction(() => /could not be displayed/.test(document.getElementById('banner')!.textContent ?? ''));
    assert.ok((await redShareInMiddle('05-unreadable-glb.png')) > 0.03, 'the last vehicle stays');
    await answer(await (async () => {
      const again = await outboxLength();
      await page.getByRole('button', { name: 'Generate' }).click();
      return nextOutgoing('generate', again);
    })());
  });

  await t.test('clicking a part reveals the call that rendered it', async () => {
    await page.getByRole('button', { name: 'Fit to view' }).click();
    const before = await outboxLength();
    const box = (await page.locator('#viewport').boundingBox())!;
    await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    const reveal = await nextOutgoing('reveal', before);
    assert.deepEqual(reveal.range, range(7, 7, 19));
    assert.match((await page.locator('#selection').textContent()) ?? '', /Body — rendered by rule Car \(line 8\)/);
  });

  await t.test('clicking empty space clears the selection', async () => {
    const box = (await page.locator('#viewport').boundingBox())!;
    await page.mouse.click(box.x + 10, box.y + 10);
    await page.locator('#selection').waitFor({ state: 'hidden' });
  });

  await t.test('container boxes and wireframe toggle; Export asks the host', async () => {
    await page.locator('#show-containers').check();
    await page.locator('#wireframe').check();
    await page.screenshot({ path: path.join(artifacts, '05-containers-wireframe.png') });
    const wireShare = await redShareInMiddle('05-wireframe-canvas.png');
    await page.locator('#wireframe').uncheck();
    const solidShare = await redShareInMiddle('06-containers.png');
    assert.ok(wireShare < solidShare, `wireframe (${wireShare}) should cover less than solid (${solidShare})`);
    const viewport = page.locator('#viewport');
    assert.equal(await viewport.getAttribute('data-parts'), '5', 'every mesh maps to its node entry');
    assert.equal(await viewport.getAttribute('data-container-boxes'), '5', 'without a container tree: one box per part');

    // With the container tree from the server, its boxes are drawn instead.
    const again = await outboxLength();
    await page.getByRole('button', { name: 'Generate' }).click();
    const request = await nextOutgoing('generate', again);
    const boxes = testVehicle(request.params.values);
    await send({
      type: 'preview',
      requestId: request.requestId,
      result: {
        glb: buildBoxesGlb(boxes).toString('base64'),
        nodes: nodesFor(boxes.length),
        containers: [
          { min: [-1, 0, -2.1], max: [1, 1.5, 2.1], rule: 'Car', depth: 0 },
          { min: [-1, 0, -2.1], max: [1, 0.5, -1], rule: 'Wheels', depth: 1 },
          { min: [-1, 0, 1], max: [1, 0.5, 2.1], rule: 'Wheels', depth: 1 },
        ],
      },
    });
    await waitUntilShown(page, request.requestId);
    assert.equal(await viewport.getAttribute('data-container-boxes'), '3');
    await page.screenshot({ path: path.join(artifacts, '07-container-tree.png') });
    await page.locator('#show-containers').uncheck();
    assert.equal(await viewport.getAttribute('data-container-boxes'), '0');

    const before = await outboxLength();
    await page.getByRole('button', { name: 'Export glTF…' }).click();
    await nextOutgoing('exportGltf', before);
  });

  await t.test('the background follows a change of the colour theme', async () => {
    const corner = async () => {
      const png = await page.locator('#viewport').screenshot();
      return page.evaluate(async (base64) => {
        const image = new Image();
        image.src = `data:image/png;base64,${base64}`;
        await image.decode();
        const canvas = document.createElement('canvas');
        canvas.width = image.width;
        canvas.height = image.height;
        const context = canvas.getContext('2d')!;
        context.drawImage(image, 0, 0);
        return Array.from(context.getImageData(3, 3, 1, 1).data.slice(0, 3));
      }, png.toString('base64'));
    };
    assert.ok((await corner()).every((c) => c < 60), 'dark to begin with');
    await page.evaluate(() => {
      document.documentElement.style.setProperty('--vscode-editor-background', '#f3f3f3');
      document.body.className = 'vscode-light';
    });
    await page.waitForTimeout(100);
    assert.ok((await corner()).every((c) => c > 200), 'light after the theme changed');
    await page.screenshot({ path: path.join(artifacts, '08-light-theme.png') });
  });

  assert.deepEqual(open.errors, []);
});
