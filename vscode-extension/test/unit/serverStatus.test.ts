import '../support/registerVscode';
import { test } from 'node:test';
import * as assert from 'node:assert/strict';
import { recorded } from '../support/vscode';
import { ServerStatus } from '../../src/serverStatus';
import { renderPreviewHtml } from '../../src/previewHtml';

test('the status bar item shows each server state and offers the right action', () => {
  const status = new ServerStatus();
  const item = recorded.statusBarItems.at(-1)!;
  status.show({ kind: 'starting', path: '/b/lsp/mcl-lsp' });
  assert.match(item.text, /sync~spin/);
  status.show({ kind: 'running', path: '/b/lsp/mcl-lsp', source: 'setting' });
  assert.match(item.text, /check/);
  assert.match(item.tooltip!, /\/b\/lsp\/mcl-lsp/);
  assert.equal(item.command, 'mcl.server.showOutput');
  assert.equal(item.backgroundColor, undefined);
  status.show({ kind: 'missing', reason: 'mcl-lsp was not found' });
  assert.match(item.text, /error/);
  assert.match(item.tooltip!, /not found/);
  assert.equal(item.command, 'mcl.server.restart');
  assert.notEqual(item.backgroundColor, undefined);
  assert.equal(item.visible, true);
});

test('the webview page allows only its own nonce-tagged script', () => {
  const html = renderPreviewHtml({ scriptUri: 'vscode-resource:/p.js', styleUri: 'vscode-resource:/p.css', cspSource: 'vscode-resource:', nonce: 'abc123' });
  assert.match(html, /Content-Security-Policy/);
  assert.match(html, /script-src 'nonce-abc123'/);
  assert.match(html, /<script nonce="abc123" src="vscode-resource:\/p.js">/);
  assert.doesNotMatch(html, /unsafe-eval/);
  const standalone = renderPreviewHtml({ scriptUri: 'preview.js', styleUri: 'preview.css' });
  assert.doesNotMatch(standalone, /Content-Security-Policy/);
  for (const id of ['controls', 'seed', 'primary-color', 'secondary-color', 'original-colors', 'generate', 'randomize', 'show-containers', 'wireframe', 'export', 'viewport', 'banner']) {
    assert.match(standalone, new RegExp(`id="${id}"`), id);
  }
});
