/**
 * The whole preview path without VS Code: the real page in Chromium, the extension's
 * PreviewController (with the `vscode` stand-in), and a real mcl-lsp. Edits go to the server as
 * the editor would send them; the test measures how long an edit takes to reach the screen.
 * Skipped when no mcl-lsp is built.
 */
import '../support/registerVscode';
import { test } from 'node:test';
import * as assert from 'node:assert/strict';
import * as fs from 'fs';
import * as path from 'path';
import * as vscode from 'vscode';
import { recorded, resetRecorded } from '../support/vscode';
import { PreviewController } from '../../src/previewController';
import type { AttributesResult, PreviewResult } from '../../src/protocol';
import type { PageToHost } from '../../src/webview/messages';
import { findBuiltTool } from '../support/serverBinary';
import { RunningServer, plateCollada } from '../support/languageServer';
import { artifacts, extensionRoot, openPreviewPage } from '../support/previewPage';

const serverPath = findBuiltTool('MCL_LSP', 'lsp', 'mcl-lsp');
const skip = serverPath === undefined ? 'no built mcl-lsp (set MCL_LSP or build into ../build)' : false;

const program = (body: string) => `attr float plate_width (0.2, 1, 0.5);
model Plate "plate";
start Car;
Car -> container(1, 0.5, 1, Bottom, Body);
${body}
`;
const onePlate = program('Body -> container(plate_width, 1, 1, Left, Side);\nSide -> render(Plate);');
const twoPlates = program('Body -> container(plate_width, 1, 1, Left, Side), container(plate_width, 1, 1, Right, Side);\nSide -> render(Plate);');
const broken = program('Body -> container(plate_width, 1, 1, Left, Sied);\nSide -> render(Plate);');

test('edits, controls and clicks travel between a real mcl-lsp and the page', { skip, timeout: 90_000 }, async (t) => {
  resetRecorded();
  const server = await RunningServer.start(serverPath!);
  const open = await openPreviewPage();
  const { page } = open;
  try {
    server.writeFile('plate.dae', plateCollada);
    const uri = await server.open('car.mcl', onePlate);
    const manifest = JSON.parse(fs.readFileSync(path.join(extensionRoot, 'package.json'), 'utf8'));
    const debounceMs: number = manifest.contributes.configuration.properties['mcl.preview.debounceMs'].default;

    // The webview channel: host → page by window.postMessage, page → host through a binding.
    let deliver: (message: PageToHost) => void = () => undefined;
    await page.exposeFunction('mclHostReceive', (message: PageToHost) => deliver(message));
    const controller = new PreviewController(
      vscode.Uri.parse(uri),
      {
        attributes: (params) => server.connection.sendRequest<AttributesResult>('mcl/attributes', params),
        preview: (params) => server.connection.sendRequest<PreviewResult>('mcl/preview', params),
      },
      {
        postMessage: (message) => page.evaluate((m) => window.postMessage(m, '*'), message).then(() => true),
        onDidReceiveMessage: (listener) => {
          deliver = listener;
          return new vscode.Disposable(() => (deliver = () => undefined));
        },
      },
      { debounceMs, view: { showContainers: false, wireframe: false, autoGenerate: true } },
    );
    await page.evaluate(() => {
      const outbox = (window as unknown as { mclPreviewOutbox: PageToHost[] }).mclPreviewOutbox;
      const forward = (window as unknown as { mclHostReceive: (m: PageToHost) => void }).mclHostReceive;
      window.addEventListener('mcl-preview-outgoing', (event) => forward((event as CustomEvent<PageToHost>).detail));
      for (const message of outbox) forward(message); // 'ready' was posted before the bridge existed
    });

    const viewport = page.locator('#viewport');
    const partsShown = (count: number) =>
      page.waitForFunction((n) => document.getElementById('viewport')!.dataset.parts === String(n), count, { timeout: 10_000 });

    await t.test('the opened file is generated and shown, with its controls', async () => {
      await partsShown(1);
      assert.equal(await page.locator('[data-attribute="plate_width"] input[type=range]').count(), 1);
      assert.equal(await page.locator('details[data-group="Dimensions"] [data-attribute="width"]').count(), 1);
      await page.screenshot({ path: path.join(artifacts, '20-end-to-end.png') });
    });

    await t.test('an edit reaches the screen shortly after the debounce', async () => {
      const latencies: number[] = [];
      for (const [text, parts] of [[twoPlates, 2], [onePlate, 1], [twoPlates, 2]] as const) {
        const edited = Date.now();
        await server.change(uri, text);
        controller.onDocumentChanged();
        await partsShown(parts);
        latencies.push(Date.now() - edited);
      }
      console.log(`edit → new vehicle on screen: ${latencies.join(', ')} ms (debounce ${debounceMs} ms)`);
      // The goal is 200 ms; the bound leaves room for a loaded CI machine and software WebGL.
      assert.ok(Math.min(...latencies) < 500, `edit to screen took ${latencies.join(', ')} ms`);
    });

    await t.test('an error keeps the vehicle under a banner with the line', async () => {
      await server.change(uri, broken);
      controller.onDocumentChanged();
      await page.locator('#banner').waitFor({ state: 'visible', timeout: 10_000 });
      const text = (await page.locator('#banner').textContent()) ?? '';
      assert.match(text, /MCL002/);
      assert.match(text, /\(line 5\)/);
      assert.equal(await viewport.getAttribute('data-parts'), '2', 'the last good vehicle stays');
      await page.screenshot({ path: path.join(artifacts, '21-end-to-end-error.png') });
      await server.change(uri, twoPlates);
      controller.onDocumentChanged();
      await page.locator('#banner').waitFor({ state: 'hidden', timeout: 10_000 });
    });

    await t.test('a slider change regenerates with the new value', async () => {
      const before = await page.evaluate(() => document.body.dataset.previewRequest);
      await page.locator('[data-attribute="plate_width"] input[type=range]').evaluate((slider) => {
        const input = slider as HTMLInputElement;
        input.value = '0.9';
        input.dispatchEvent(new Event('input', { bubbles: true }));
      });
      await page.waitForFunction((b) => document.body.dataset.previewRequest !== b, before, { timeout: 10_000 });
      assert.equal(await page.locator('#banner').isHidden(), true);
    });

    await t.test('clicking a part selects its render call in the editor', async () => {
      await page.getByRole('button', { name: 'Fit to view' }).click();
      await page.locator('#wireframe').uncheck();
      // The plates lie flat at the left and right of the box: look for a pixel that is a part.
      const box = (await viewport.boundingBox())!;
      let revealed = false;
      for (let step = 1; step < 12 && !revealed; step++) {
        await page.mouse.click(box.x + (box.width * step) / 12, box.y + box.height * 0.55);
        await new Promise((resolve) => setTimeout(resolve, 50));
        revealed = recorded.shownDocuments.length > 0;
      }
      assert.ok(revealed, 'no click hit a part');
      const shown = recorded.shownDocuments[0];
      assert.equal(shown.uri.toString(), vscode.Uri.parse(uri).toString());
      const renderLine = twoPlates.split('\n').findIndex((line) => line.includes('render(Plate)'));
      assert.equal(shown.options.selection?.start.line, renderLine);
    });

    controller.dispose();
    assert.deepEqual(open.errors, []);
  } finally {
    await open.browser.close();
    await server.stop();
  }
});
