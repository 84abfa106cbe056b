import '../support/registerVscode';
import { test, beforeEach, afterEach } from 'node:test';
import * as assert from 'node:assert/strict';
import * as fs from 'fs';
import * as os from 'os';
import * as path from 'path';
import * as vscode from 'vscode';
import { panelSerializers, panels, recorded, registeredCommands, resetRecorded, settings, window as fakeWindow, workspace } from '../support/vscode';
import { behaviour, clients } from '../support/languageclient';
import { activate, deactivate } from '../../src/extension';

const manifest = JSON.parse(fs.readFileSync(path.resolve(__dirname, '../../../package.json'), 'utf8'));
let dir: string;
const settle = () => new Promise((resolve) => setTimeout(resolve, 5));

beforeEach(() => {
  resetRecorded();
  clients.length = 0;
  behaviour.serverNeedsOpenDocuments = false;
  behaviour.answer = undefined;
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'mcl-ext-'));
  fs.mkdirSync(path.join(dir, 'server'));
  fs.writeFileSync(path.join(dir, 'server', 'mcl-lsp'), '#!/bin/sh\n');
  fs.chmodSync(path.join(dir, 'server', 'mcl-lsp'), 0o755);
});

afterEach(async () => {
  await deactivate();
  fs.rmSync(dir, { recursive: true, force: true });
});

function fakeContext() {
  return { extensionPath: dir, extensionUri: vscode.Uri.file(dir), subscriptions: [] as Array<{ dispose(): void }> } as unknown as vscode.ExtensionContext;
}

test('activation registers every contributed command and starts the bundled server', async () => {
  await activate(fakeContext());
  const contributed = manifest.contributes.commands.map((c: { command: string }) => c.command).sort();
  assert.deepEqual([...registeredCommands.keys()].sort(), contributed);
  assert.equal(clients.length, 1);
  assert.equal(clients[0].serverOptions.run.command, path.join(dir, 'server', 'mcl-lsp'));
});

test('Open Preview to the Side needs an .mcl editor', async () => {
  await activate(fakeContext());
  await registeredCommands.get('mcl.preview.openToSide')!();
  assert.equal(panels.length, 0);
  assert.match(recorded.messages.at(-1)!.text, /open a \.mcl file/);
});

test('the preview opens beside the editor, loads the page and asks the server for the attributes', async () => {
  await activate(fakeContext());
  clients[0].answer = (method) =>
    method === 'mcl/attributes'
      ? { attributes: [{ name: 'doors', type: 'int', min: 2, max: 5, default: 4, origin: 'declared', group: 'Attributes' }] }
      : { nodes: [], glb: 'Z2xURg==' };
  const document = { uri: vscode.Uri.file('/projects/cars/car.mcl'), languageId: 'mcl' };
  fakeWindow.activeTextEditor = { document };
  await registeredCommands.get('mcl.preview.openToSide')!();
  assert.equal(panels.length, 1);
  const panel = panels[0];
  assert.equal(panel.column, vscode.ViewColumn.Beside);
  assert.equal(panel.title, 'Preview car.mcl');
  assert.equal(panel.options.enableScripts, true);
  assert.match(panel.webview.html, /Content-Security-Policy/);
  assert.match(panel.webview.html, /dist\/webview\/preview\.js/);

  panel.webview.receive({ type: 'ready' });
  await settle();
  const request = clients[0].requests.find((r) => r.method === 'mcl/attributes')!;
  assert.deepEqual(request.params, { textDocument: { uri: document.uri.toString() } });
  const posted = panel.webview.posted as Array<{ type: string; attributes?: Array<{ name: string }> }>;
  assert.equal(posted.find((m) => m.type === 'attributes')!.attributes![0].name, 'doors');

  // Running the command again reuses the panel; Export goes to the panel's controller.
  await registeredCommands.get('mcl.preview.openToSide')!();
  assert.equal(panels.length, 1);
  assert.deepEqual(panel.revealedIn, [vscode.ViewColumn.Beside]);
});

test('Export without a preview says how to open one', async () => {
  settings['mcl.server.path'] = '';
  await activate(fakeContext());
  await registeredCommands.get('mcl.preview.exportGltf')!();
  assert.match(recorded.messages.at(-1)!.text, /open the preview first/);
});

test('a preview open when VS Code closed comes back for the same file', async () => {
  await activate(fakeContext());
  const serializer = panelSerializers.get('mcl.preview');
  assert.ok(serializer, 'a serializer is registered for the preview');
  const restored = fakeWindow.createWebviewPanel('mcl.preview', 'old title', { viewColumn: 2 as never }, {});
  await serializer.deserializeWebviewPanel(restored, { documentUri: 'file:///projects/cars/truck.mcl', values: {} });
  assert.equal(restored.title, 'Preview truck.mcl');
  assert.match(restored.webview.html, /Content-Security-Policy/);
  restored.webview.receive({ type: 'ready' });
  await settle();
  const request = clients[0].requests.find((r) => r.method === 'mcl/attributes');
  assert.deepEqual(request?.params, { textDocument: { uri: 'file:///projects/cars/truck.mcl' } });

  // A state without a document (an older page) closes the panel instead of showing nothing.
  const stale = fakeWindow.createWebviewPanel('mcl.preview', 'stale', { viewColumn: 2 as never }, {});
  await serializer.deserializeWebviewPanel(stale, undefined);
  assert.equal(stale.disposed, true);
});

/** Resolves when `condition` holds, polling; fails after two seconds. */
async function until(condition: () => boolean, what: string): Promise<void> {
  const deadline = Date.now() + 2000;
  while (!condition()) {
    if (Date.now() > deadline) assert.fail(`timed out waiting for ${what}`);
    await new Promise((resolve) => setTimeout(resolve, 2));
  }
}

test('after "Restart Language Server" and after a crash the open preview shows the file again by itself', async () => {
  // The server answers only for documents it was sent didOpen for, as mcl-lsp does.
  behaviour.serverNeedsOpenDocuments = true;
  behaviour.answer = (method) =>
    method === 'mcl/attributes'
      ? { attributes: [{ name: 'doors', type: 'int', min: 2, max: 5, default: 4, origin: 'declared', group: 'Attributes' }] }
      : { nodes: [], glb: 'Z2xURg==' };
  const document = { uri: vscode.Uri.file('/projects/cars/car.mcl'), languageId: 'mcl' };
  workspace.textDocuments.push(document);
  fakeWindow.activeTextEditor = { document };
  await activate(fakeContext());
  await registeredCommands.get('mcl.preview.openToSide')!();
  const panel = panels[0];
  const posted = panel.webview.posted as Array<{ type: string; message?: string }>;
  panel.webview.receive({ type: 'ready' });
  await until(() => posted.some((m) => m.type === 'attributes'), 'the first attributes');
  const car = document.uri.toString();
  const expectedWire = ['initialize', 'initialized', `textDocument/didOpen ${car}`, `mcl/attributes ${car}`];

  const afterRestart = posted.length;
  await registeredCommands.get('mcl.server.restart')!();
  assert.equal(clients.length, 2);
  await until(() => posted.slice(afterRestart).some((m) => m.type === 'attributes' || m.type === 'unavailable'), 'an answer after the restart');
  assert.deepEqual(posted.slice(afterRestart).filter((m) => m.type === 'unavailable'), [], 'no "the document is not open"');
  assert.deepEqual(clients[1].wire, expectedWire, 'mcl/attributes goes after didOpen');

  // The page asks for the vehicle with the controls' values; it arrives without a click on Generate.
  panel.webview.receive({ type: 'generate', requestId: 5, params: { values: { doors: 4 }, seed: 1, primaryColor: '#ff0000', secondaryColor: '#000000', originalColors: false } });
  await until(() => posted.some((m) => m.type === 'preview'), 'the vehicle');

  const afterCrash = posted.length;
  clients[1].wire.length = 0;
  await clients[1].crash();
  await until(() => posted.slice(afterCrash).some((m) => m.type === 'attributes' || m.type === 'unavailable'), 'an answer after the crash');
  assert.deepEqual(posted.slice(afterCrash).filter((m) => m.type === 'unavailable'), []);
  assert.deepEqual(clients[1].wire, expectedWire);
});
