import { test } from 'node:test';
import * as assert from 'node:assert/strict';
import * as fs from 'fs';
import * as os from 'os';
import * as path from 'path';
import { LocatorEnvironment, locateServer, nodeLocatorEnvironment, restoreBundledExecutable } from '../../src/serverLocator';

/** An environment whose files are exactly `executables` (and `plainFiles`, not executable). */
function fakeEnvironment(executables: string[], plainFiles: string[] = [], overrides: Partial<LocatorEnvironment> = {}): LocatorEnvironment {
  return {
    platform: 'linux',
    searchPath: '/usr/local/bin::/usr/bin',
    homeDir: '/home/ada',
    workspaceFolder: '/projects/cars',
    extensionPath: '/ext/mcl',
    isFile: (p) => executables.includes(p) || plainFiles.includes(p),
    isExecutable: (p) => executables.includes(p),
    ...overrides,
  };
}

test('the setting wins over the bundled server and PATH', () => {
  const env = fakeEnvironment(['/opt/mcl/mcl-lsp', '/ext/mcl/server/mcl-lsp', '/usr/bin/mcl-lsp']);
  assert.deepEqual(locateServer('/opt/mcl/mcl-lsp', env), { found: true, path: '/opt/mcl/mcl-lsp', source: 'setting' });
});

test('a relative setting is taken from the workspace folder; ~ and ${workspaceFolder} expand', () => {
  const env = fakeEnvironment(['/projects/cars/build/lsp/mcl-lsp', '/home/ada/bin/mcl-lsp']);
  assert.equal((locateServer('build/lsp/mcl-lsp', env) as { path: string }).path, '/projects/cars/build/lsp/mcl-lsp');
  assert.equal((locateServer('${workspaceFolder}/build/lsp/mcl-lsp', env) as { path: string }).path, '/projects/cars/build/lsp/mcl-lsp');
  assert.equal((locateServer('~/bin/mcl-lsp', env) as { path: string }).path, '/home/ada/bin/mcl-lsp');
});

test('a setting that points nowhere is an error naming the path, not a silent fallback', () => {
  const env = fakeEnvironment(['/ext/mcl/server/mcl-lsp']);
  const location = locateServer('build/lsp/mcl-lsp', env);
  assert.equal(location.found, false);
  if (location.found) return;
  assert.match(location.message, /"mcl\.server\.path" is set to \/projects\/cars\/build\/lsp\/mcl-lsp, which does not exist/);
  assert.match(location.fix, /scripts\/build\.sh/);
});

test('a setting that names a file without execute permission says so', () => {
  const env = fakeEnvironment([], ['/opt/mcl/mcl-lsp']);
  const location = locateServer('/opt/mcl/mcl-lsp', env);
  assert.equal(location.found, false);
  if (!location.found) assert.match(location.message, /not executable/);
});

test('without a setting the bundled server comes before PATH', () => {
  const env = fakeEnvironment(['/ext/mcl/server/mcl-lsp', '/usr/bin/mcl-lsp']);
  assert.deepEqual(locateServer('', env), { found: true, path: '/ext/mcl/server/mcl-lsp', source: 'bundled' });
  assert.deepEqual(locateServer('   ', env), { found: true, path: '/ext/mcl/server/mcl-lsp', source: 'bundled' });
});

test('PATH is searched in order, skipping empty entries and files that cannot run', () => {
  const env = fakeEnvironment(['/usr/bin/mcl-lsp'], ['/usr/local/bin/mcl-lsp']);
  assert.deepEqual(locateServer(undefined, env), { found: true, path: '/usr/bin/mcl-lsp', source: 'path' });
});

test('Windows looks for mcl-lsp.exe on a ;-separated PATH', () => {
  const env = fakeEnvironment(['C:\\tools\\mcl-lsp.exe'], [], {
    platform: 'win32',
    searchPath: 'C:\\Windows;C:\\tools',
    isFile: (p) => p.replace(/\//g, '\\') === 'C:\\tools\\mcl-lsp.exe',
    isExecutable: () => true,
  });
  const location = locateServer('', env);
  assert.equal(location.found, true);
  if (location.found) assert.match(location.path, /mcl-lsp\.exe$/);
});

test('when nothing is found the message says where it looked and how to fix it', () => {
  const location = locateServer('', fakeEnvironment([]));
  assert.equal(location.found, false);
  if (location.found) return;
  assert.match(location.message, /not found/);
  assert.match(location.fix, /mcl\.server\.path/);
  assert.match(location.fix, /PATH/);
  assert.match(location.fix, /lsp\/mcl-lsp/);
});

test('the real environment checks existence and the execute bit', { skip: process.platform === 'win32' }, () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'mcl-locator-'));
  try {
    const server = path.join(dir, 'server', 'mcl-lsp');
    fs.mkdirSync(path.dirname(server));
    fs.writeFileSync(server, '#!/bin/sh\n');
    fs.chmodSync(server, 0o644);
    const env = nodeLocatorEnvironment(dir, dir);
    assert.equal(locateServer('server/mcl-lsp', env).found, false, 'not executable yet');
    fs.chmodSync(server, 0o755);
    assert.deepEqual(locateServer('server/mcl-lsp', env), { found: true, path: server, source: 'setting' });
    assert.deepEqual(locateServer('', { ...env, searchPath: '' }), { found: true, path: server, source: 'bundled' });
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
});

test('a bundled server that lost its execute bit gets it back', { skip: process.platform === 'win32' }, () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'mcl-bundled-'));
  try {
    const server = path.join(dir, 'server', 'mcl-lsp');
    fs.mkdirSync(path.dirname(server));
    fs.writeFileSync(server, '#!/bin/sh\n');
    fs.chmodSync(server, 0o644);
    restoreBundledExecutable(dir);
    assert.equal(fs.statSync(server).mode & 0o111, 0o111);
    restoreBundledExecutable(path.join(dir, 'nowhere')); // no bundled server: nothing happens
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
});
