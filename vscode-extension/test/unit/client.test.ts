import '../support/registerVscode';
import { test, beforeEach, afterEach } from 'node:test';
import * as assert from 'node:assert/strict';
import * as fs from 'fs';
import * as os from 'os';
import * as path from 'path';
import * as vscode from 'vscode';
import { answers, executedCommands, recorded, resetRecorded, settings, workspace } from '../support/vscode';
import { behaviour, clients, CloseAction, State } from '../support/languageclient';
import { ServerSupervisor } from '../../src/client';

let dir: string;
let fakeServer: string;
const settle = () => new Promise((resolve) => setTimeout(resolve, 5));

beforeEach(() => {
  resetRecorded();
  clients.length = 0;
  behaviour.startError = undefined;
  behaviour.serverNeedsOpenDocuments = false;
  behaviour.answer = undefined;
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'mcl-client-'));
  fakeServer = path.join(dir, 'mcl-lsp');
  fs.writeFileSync(fakeServer, '#!/bin/sh\n');
  fs.chmodSync(fakeServer, 0o755);
});

afterEach(() => fs.rmSync(dir, { recursive: true, force: true }));

function statusItem() {
  return recorded.statusBarItems.at(-1)!;
}

test('starts the server from the setting as client "mcl" for .mcl documents and shows it running', async () => {
  settings['mcl.server.path'] = fakeServer;
  settings['mcl.server.args'] = ['--log', 'debug'];
  const supervisor = new ServerSupervisor(dir);
  await supervisor.start();
  assert.equal(clients.length, 1);
  const client = clients[0];
  assert.equal(client.id, 'mcl', 'the id makes the client honour mcl.trace.server');
  assert.equal(client.serverOptions.run.command, fakeServer);
  assert.deepEqual(client.serverOptions.run.args, ['--log', 'debug']);
  assert.ok(client.clientOptions.documentSelector!.every((s) => s.language === 'mcl'));
  assert.match(statusItem().text, /check/);
  assert.match(String(statusItem().tooltip), /setting/);
});

test('without a server: an error with the fix, a red status item, and Open Settings goes to the setting', async () => {
  settings['mcl.server.path'] = path.join(dir, 'missing', 'mcl-lsp');
  answers.messageChoice = 'Open Settings';
  const supervisor = new ServerSupervisor(dir);
  await supervisor.start();
  await settle();
  assert.equal(clients.length, 0);
  const error = recorded.messages.find((m) => m.level === 'error')!;
  assert.match(error.text, /does not exist/);
  assert.match(error.text, /scripts\/build\.sh/);
  assert.deepEqual(error.items, ['Open Settings', 'Retry']);
  assert.match(statusItem().text, /error/);
  assert.equal(statusItem().command, 'mcl.server.restart');
  assert.deepEqual(executedCommands.at(-1), { command: 'workbench.action.openSettings', args: ['mcl.server.path'] });
});

test('a server that fails to start is reported with the path', async () => {
  settings['mcl.server.path'] = fakeServer;
  behaviour.startError = new Error('spawn EACCES');
  const supervisor = new ServerSupervisor(dir);
  await supervisor.start();
  const error = recorded.messages.find((m) => m.level === 'error')!;
  assert.match(error.text, /could not be started from .*mcl-lsp: spawn EACCES/);
  assert.match(statusItem().text, /error/);
});

test('after a crash the server restarts, until the fifth crash within the window', async () => {
  settings['mcl.server.path'] = fakeServer;
  const supervisor = new ServerSupervisor(dir);
  await supervisor.start();
  const handler = clients[0].clientOptions.errorHandler!;
  const actions = [1, 2, 3, 4, 5].map(() => handler.closed());
  assert.deepEqual(actions.map((a) => a.action), [CloseAction.Restart, CloseAction.Restart, CloseAction.Restart, CloseAction.Restart, CloseAction.DoNotRestart]);
  assert.match(actions[4].message!, /crashed 5 times .* "MCL: Restart Language Server"/);

  // A manual restart stops the old client, starts a new one, and forgives the crashes.
  await supervisor.restart();
  assert.equal(clients.length, 2);
  assert.equal(clients[0].stopped, true);
  assert.equal(clients[1].clientOptions.errorHandler!.closed().action, CloseAction.Restart);
});

test('custom requests go to the running server; without one they fail with advice', async () => {
  settings['mcl.server.path'] = fakeServer;
  const supervisor = new ServerSupervisor(dir);
  await assert.rejects(async () => supervisor.attributes({ textDocument: { uri: 'file:///a.mcl' } }), /not running.*Restart Language Server/);
  await supervisor.start();
  clients[0].answer = (method) => (method === 'mcl/attributes' ? { attributes: [] } : { nodes: [] });
  assert.deepEqual(await supervisor.attributes({ textDocument: { uri: 'file:///a.mcl' } }), { attributes: [] });
  await supervisor.preview({ textDocument: { uri: 'file:///a.mcl' }, values: { a: 1 }, seed: 3 });
  assert.deepEqual(clients[0].requests.map((r) => r.method), ['mcl/attributes', 'mcl/preview']);
  clients[0].setState(State.Stopped);
  assert.match(statusItem().text, /error/, 'a stopped server shows in the status bar');
  await assert.rejects(async () => supervisor.preview({ textDocument: { uri: 'file:///a.mcl' }, values: {}, seed: 0 }), /not running/);
});

const carUri = vscode.Uri.file('/projects/cars/car.mcl');
const car = carUri.toString();

test('after a restart and after a crash, a request made as soon as the server runs waits for didOpen', async () => {
  settings['mcl.server.path'] = fakeServer;
  behaviour.serverNeedsOpenDocuments = true;
  behaviour.answer = () => ({ attributes: [] });
  workspace.textDocuments.push({ uri: carUri, languageId: 'mcl' });
  const supervisor = new ServerSupervisor(dir);
  // What the preview does: ask again whenever the server (re)started.
  const answered: Array<Promise<unknown>> = [];
  supervisor.onDidStart(() => answered.push(supervisor.attributes({ textDocument: { uri: car } })));

  await supervisor.start();
  await Promise.all(answered);
  assert.deepEqual(clients[0].wire, ['initialize', 'initialized', `textDocument/didOpen ${car}`, `mcl/attributes ${car}`]);

  // "MCL: Restart Language Server": a new client, whose server has nothing open at first.
  await supervisor.restart();
  assert.equal(answered.length, 2);
  assert.deepEqual(await answered[1], { attributes: [] }, 'not "the document is not open"');
  assert.deepEqual(clients[1].wire, ['initialize', 'initialized', `textDocument/didOpen ${car}`, `mcl/attributes ${car}`]);

  // The server process dies; the same client starts a new one and opens the document again.
  clients[1].wire.length = 0;
  await clients[1].crash();
  assert.equal(answered.length, 3);
  assert.deepEqual(await answered[2], { attributes: [] });
  assert.deepEqual(clients[1].wire, ['initialize', 'initialized', `textDocument/didOpen ${car}`, `mcl/attributes ${car}`]);

  // Once the document is open, requests go at once.
  await supervisor.preview({ textDocument: { uri: car }, values: {}, seed: 1 });
  assert.equal(clients[1].wire.at(-1), `mcl/preview ${car}`);
});

test('a request waiting for its didOpen fails when the server stops; a document the editor has not open is asked about at once', async () => {
  settings['mcl.server.path'] = fakeServer;
  behaviour.serverNeedsOpenDocuments = true;
  const supervisor = new ServerSupervisor(dir);
  await supervisor.start();
  await settle();

  // Not open in the editor: the client will never open it on the server, so nothing to wait for.
  await assert.rejects(async () => supervisor.attributes({ textDocument: { uri: car } }), /the document is not open/);

  // Open in the editor, but its didOpen has not gone out yet: the request waits ...
  workspace.textDocuments.push({ uri: carUri, languageId: 'mcl' });
  let settled = false;
  const waiting = supervisor.attributes({ textDocument: { uri: car } }).finally(() => (settled = true));
  await settle();
  assert.equal(settled, false, 'the request waits for didOpen');
  assert.equal(clients[0].wire.filter((m) => m.startsWith('mcl/')).length, 1, 'and has not been sent');
  // ... and fails, instead of hanging, when the server stops before it.
  clients[0].setState(State.Stopped);
  await assert.rejects(waiting, /mcl-lsp stopped/);
});
