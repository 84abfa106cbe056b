import '../support/registerVscode';
import { test, beforeEach } from 'node:test';
import * as assert from 'node:assert/strict';
import * as vscode from 'vscode';
import * as fs from 'fs';
import * as path from 'path';
import { recorded, answers, resetRecorded, Uri as FakeUri } from '../support/vscode';
import { PreviewBackend, PreviewController } from '../../src/previewController';
import type { AttributesResult, PreviewParams, PreviewResult } from '../../src/protocol';
import type { GenerateParams, HostToPage, PageToHost } from '../../src/webview/messages';

const documentUri = vscode.Uri.file('/projects/cars/car.mcl');
const params: GenerateParams = { values: { wheel_size: 0.6 }, seed: 7, primaryColor: '#ff0000', secondaryColor: '#000000', originalColors: false };
const glb = Buffer.from('glTF fake binary').toString('base64');

/** The page side of the channel: records what the host posts and lets the test send messages. */
class FakePage {
  readonly received: HostToPage[] = [];
  private listener: ((message: PageToHost) => void) | undefined;
  postMessage(message: HostToPage): Promise<boolean> {
    this.received.push(message);
    return Promise.resolve(true);
  }
  onDidReceiveMessage(listener: (message: PageToHost) => void): vscode.Disposable {
    this.listener = listener;
    return new vscode.Disposable(() => (this.listener = undefined));
  }
  send(message: PageToHost): void {
    this.listener?.(message);
  }
  ofType<T extends HostToPage['type']>(type: T): Array<Extract<HostToPage, { type: T }>> {
    return this.received.filter((m): m is Extract<HostToPage, { type: T }> => m.type === type);
  }
}

/** A server whose answers the test releases one by one. */
class FakeServer implements PreviewBackend {
  readonly attributeCalls: string[] = [];
  readonly previewCalls: PreviewParams[] = [];
  private pendingPreviews: Array<(result: PreviewResult) => void> = [];
  attributesAnswer: () => Promise<AttributesResult> = () =>
    Promise.resolve({ attributes: [{ name: 'wheel_size', type: 'float', min: 0.3, max: 0.8, default: 0.5, origin: 'declared', group: 'Attributes' }] });
  attributes(p: { textDocument: { uri: string } }): Promise<AttributesResult> {
    this.attributeCalls.push(p.textDocument.uri);
    return this.attributesAnswer();
  }
  preview(p: PreviewParams): Promise<PreviewResult> {
    this.previewCalls.push(p);
    return new Promise((resolve) => this.pendingPreviews.push(resolve));
  }
  answerPreview(result: PreviewResult): void {
    const resolve = this.pendingPreviews.shift();
    assert.ok(resolve, 'no preview request is waiting');
    resolve(result);
  }
}

const tick = () => new Promise((resolve) => setImmediate(resolve));
const sleep = (ms: number) => new Promise((resolve) => setTimeout(resolve, ms));

function setup(debounceMs = 20) {
  const page = new FakePage();
  const server = new FakeServer();
  const controller = new PreviewController(documentUri, server, page, {
    debounceMs,
    view: { showContainers: true, wireframe: false, autoGenerate: true },
  });
  return { page, server, controller };
}

beforeEach(() => resetRecorded());

test('when the page is ready it gets the view options and the attributes of the file', async () => {
  const { page, server } = setup();
  page.send({ type: 'ready' });
  await tick();
  await tick();
  assert.deepEqual(page.received[0], { type: 'options', options: { showContainers: true, wireframe: false, autoGenerate: true } });
  const attributes = page.ofType('attributes');
  assert.equal(attributes.length, 1);
  assert.equal(attributes[0].documentName, 'car.mcl');
  assert.equal(attributes[0].documentUri, documentUri.toString());
  assert.equal(attributes[0].attributes[0].name, 'wheel_size');
  assert.deepEqual(server.attributeCalls, [documentUri.toString()]);
  assert.deepEqual(recorded.openedDocuments.map(String), [documentUri.toString()], 'the document is kept open for the server');
});

test('a generate request goes to mcl/preview with the document and comes back with its id', async () => {
  const { page, server } = setup();
  page.send({ type: 'generate', requestId: 3, params });
  await tick();
  assert.deepEqual(server.previewCalls, [{ textDocument: { uri: documentUri.toString() }, ...params }]);
  server.answerPreview({ glb, nodes: [] });
  await tick();
  assert.deepEqual(page.ofType('preview'), [{ type: 'preview', requestId: 3, result: { glb, nodes: [] } }]);
});

test('while one preview runs only the newest of the following requests is sent', async () => {
  const { page, server } = setup();
  page.send({ type: 'generate', requestId: 1, params });
  for (let id = 2; id <= 5; id++) page.send({ type: 'generate', requestId: id, params: { ...params, seed: id } });
  await tick();
  assert.equal(server.previewCalls.length, 1);
  server.answerPreview({ glb, nodes: [] });
  await tick();
  await tick();
  assert.equal(server.previewCalls.length, 2);
  assert.equal(server.previewCalls[1].seed, 5);
  server.answerPreview({ glb, nodes: [] });
  await tick();
  assert.deepEqual(page.ofType('preview').map((m) => m.requestId), [1, 5]);
});

test('edits are debounced into one attributes request', async () => {
  const { page, server, controller } = setup(30);
  for (let i = 0; i < 5; i++) {
    controller.onDocumentChanged();
    await sleep(5);
  }
  assert.equal(server.attributeCalls.length, 0, 'nothing before the pause');
  await sleep(60);
  assert.equal(server.attributeCalls.length, 1);
  assert.equal(page.ofType('attributes').length, 1);
});

test('with the default debounce an edit reaches the page as new attributes well within 200 ms', async () => {
  const manifest = JSON.parse(fs.readFileSync(path.join(__dirname, '../../../package.json'), 'utf8'));
  const debounceMs: number = manifest.contributes.configuration.properties['mcl.preview.debounceMs'].default;
  const { page, controller } = setup(debounceMs);
  const edited = performance.now();
  controller.onDocumentChanged();
  while (page.ofType('attributes').length === 0) {
    assert.ok(performance.now() - edited < 1000, 'no attributes after an edit');
    await sleep(2);
  }
  const latency = performance.now() - edited;
  // What is left of the 200 ms is for the server and the page to generate and draw.
  assert.ok(latency < 180, `attributes arrived ${latency.toFixed(0)} ms after the edit`);
});

test('an older attributes answer arriving after a newer one is dropped', async () => {
  const { page, server, controller } = setup();
  let releaseSlow: (r: AttributesResult) => void = () => {};
  server.attributesAnswer = () => new Promise((resolve) => (releaseSlow = resolve));
  const slow = controller.refresh();
  server.attributesAnswer = () => Promise.resolve({ attributes: [{ name: 'new', type: 'bool', default: true, origin: 'declared', group: 'Attributes' }] });
  await controller.refresh();
  releaseSlow({ attributes: [{ name: 'old', type: 'bool', default: false, origin: 'declared', group: 'Attributes' }] });
  await slow;
  assert.deepEqual(page.ofType('attributes').map((m) => m.attributes[0].name), ['new']);
});

test('a server that cannot answer is reported to the page', async () => {
  const { page, server, controller } = setup();
  server.attributesAnswer = () => Promise.reject(new Error('mcl-lsp is not running'));
  await controller.refresh();
  assert.deepEqual(page.ofType('unavailable'), [{ type: 'unavailable', message: 'mcl-lsp is not running' }]);
});

test('clicking a part opens its call in the editor that shows the file', async () => {
  const { page } = setup();
  (vscode.window.visibleTextEditors as unknown as object[]).push({ document: { uri: documentUri }, viewColumn: vscode.ViewColumn.Two });
  page.send({
    type: 'reveal',
    range: { start: { line: 4, character: 2 }, end: { line: 4, character: 14 } },
    ruleRange: { start: { line: 3, character: 0 }, end: { line: 6, character: 1 } },
  });
  await tick();
  await tick();
  assert.equal(recorded.shownDocuments.length, 1);
  assert.deepEqual(recorded.revealedRanges, [{ range: new vscode.Range(3, 0, 6, 1), type: vscode.TextEditorRevealType.InCenterIfOutsideViewport }]);
  const shown = recorded.shownDocuments[0];
  assert.equal(shown.uri.toString(), documentUri.toString());
  assert.equal(shown.options.viewColumn, vscode.ViewColumn.Two);
  assert.deepEqual(shown.options.selection, new vscode.Range(4, 2, 4, 14));
});

test('a part from an included file opens that file', async () => {
  const { page } = setup();
  page.send({ type: 'reveal', range: { start: { line: 1, character: 0 }, end: { line: 1, character: 5 } }, uri: 'file:///projects/cars/wheels.mcl' });
  await tick();
  assert.equal(recorded.shownDocuments[0].uri.path, '/projects/cars/wheels.mcl');
  assert.equal(recorded.shownDocuments[0].options.viewColumn, vscode.ViewColumn.One);
});

test('export writes the last good .glb, decoded, where the user chose', async () => {
  const { page, server, controller } = setup();
  page.send({ type: 'generate', requestId: 1, params });
  await tick();
  server.answerPreview({ glb, nodes: [] });
  await tick();
  // A later error must not replace the vehicle that is exported.
  page.send({ type: 'generate', requestId: 2, params });
  await tick();
  server.answerPreview({ nodes: [], error: { message: 'MCL002', range: { start: { line: 0, character: 0 }, end: { line: 0, character: 1 } } } });
  await tick();
  answers.saveDialog = FakeUri.file('/projects/cars/out/car.glb') as unknown as typeof answers.saveDialog;
  page.send({ type: 'exportGltf' });
  await sleep(5);
  assert.equal(recorded.saveDialogs[0].defaultUri?.path, '/projects/cars/car.glb');
  assert.equal(recorded.writtenFiles.length, 1);
  assert.equal(recorded.writtenFiles[0].uri.path, '/projects/cars/out/car.glb');
  assert.equal(Buffer.from(recorded.writtenFiles[0].content).toString(), 'glTF fake binary');
  assert.equal(controller.currentGlb, glb);
  assert.match(recorded.messages.at(-1)!.text, /saved \/projects\/cars\/out\/car\.glb/);
});

test('export without a vehicle warns; a cancelled dialog writes nothing; a failed write says why', async () => {
  const { page, server, controller } = setup();
  assert.equal(await controller.exportGltf(), undefined);
  assert.equal(recorded.messages[0].level, 'warning');
  page.send({ type: 'generate', requestId: 1, params });
  await tick();
  server.answerPreview({ glb, nodes: [] });
  await tick();
  answers.saveDialog = undefined;
  assert.equal(await controller.exportGltf(), undefined);
  assert.equal(recorded.writtenFiles.length, 0);
  answers.saveDialog = FakeUri.file('/read-only/car.glb') as unknown as typeof answers.saveDialog;
  assert.equal(await controller.exportGltf(), undefined);
  assert.match(recorded.messages.at(-1)!.text, /could not write \/read-only\/car\.glb: EACCES/);
});

test('switching the document asks for the new file and forgets the old vehicle', async () => {
  const { page, server, controller } = setup();
  page.send({ type: 'generate', requestId: 1, params });
  await tick();
  server.answerPreview({ glb, nodes: [] });
  await tick();
  const other = vscode.Uri.file('/projects/cars/truck.mcl');
  controller.setDocument(other);
  await tick();
  assert.equal(server.attributeCalls.at(-1), other.toString());
  assert.equal(page.ofType('attributes').at(-1)!.documentName, 'truck.mcl');
  assert.equal(controller.currentGlb, undefined);
});

test('after dispose nothing more is posted', async () => {
  const { page, controller } = setup();
  controller.onDocumentChanged();
  controller.dispose();
  await sleep(40);
  assert.equal(page.received.length, 0);
});
