/** package.json and the files it names agree with the code: commands, settings, paths. */
import { test } from 'node:test';
import * as assert from 'node:assert/strict';
import * as fs from 'fs';
import * as path from 'path';

const root = path.resolve(__dirname, '../../..');
const manifest = JSON.parse(fs.readFileSync(path.join(root, 'package.json'), 'utf8'));
const read = (file: string) => fs.readFileSync(path.join(root, file), 'utf8');
const sources = ['src/extension.ts', 'src/client.ts', 'src/serverStatus.ts', 'src/previewPanel.ts'].map(read).join('\n');

test('every command the code registers is contributed, and every contributed one is registered', () => {
  const registered = new Set([...sources.matchAll(/registerCommand\('([^']+)'/g)].map((m) => m[1]));
  const contributed = new Set<string>(manifest.contributes.commands.map((c: { command: string }) => c.command));
  assert.deepEqual([...registered].sort(), [...contributed].sort());
  for (const used of sources.matchAll(/command = '([^']+)'/g)) assert.ok(contributed.has(used[1]), `status bar uses ${used[1]}`);
  const preview = manifest.contributes.commands.find((c: { command: string }) => c.command === 'mcl.preview.openToSide');
  assert.equal(`${preview.category}: ${preview.title}`, 'MCL: Open Preview to the Side');
});

test('every setting the code reads is contributed with a default of the right type', () => {
  const properties: { [key: string]: { type: string; default: unknown; enum?: string[] } } = manifest.contributes.configuration.properties;
  const sections = new Set([...sources.matchAll(/getConfiguration\('([^']+)'\)/g)].map((m) => m[1]));
  const reads = [...sources.matchAll(/\.get<(\w+)(\[\])?>\('([^']+)'/g)];
  assert.ok(reads.length >= 6, 'the code reads the preview and server settings');
  for (const [, type, isArray, key] of reads) {
    const matches = [...sections].map((section) => `${section}.${key}`).filter((name) => name in properties);
    assert.equal(matches.length, 1, `setting ${key} is contributed once (found ${matches.join(', ') || 'none'})`);
    const property = properties[matches[0]];
    const expected = isArray ? 'array' : type;
    assert.equal(property.type, expected, matches[0]);
    assert.equal(Array.isArray(property.default) ? 'array' : typeof property.default, expected, `default of ${matches[0]}`);
  }
  assert.deepEqual(properties['mcl.trace.server'].enum, ['off', 'messages', 'verbose']);
});

test('the files the manifest names exist and parse', () => {
  const language = manifest.contributes.languages[0];
  assert.deepEqual(language.extensions, ['.mcl']);
  const configuration = JSON.parse(read(language.configuration));
  assert.deepEqual(configuration.comments, { lineComment: '//', blockComment: ['/*', '*/'] });
  const grammar = JSON.parse(read(manifest.contributes.grammars[0].path));
  assert.equal(grammar.scopeName, manifest.contributes.grammars[0].scopeName);
  const snippets = JSON.parse(read(manifest.contributes.snippets[0].path));
  for (const [name, snippet] of Object.entries<{ prefix: string; body: unknown }>(snippets)) {
    assert.ok(snippet.prefix && snippet.body, name);
  }
  const icon = fs.readFileSync(path.join(root, manifest.icon));
  assert.equal(icon.toString('latin1', 1, 4), 'PNG');
  assert.ok(icon.readUInt32BE(16) >= 128 && icon.readUInt32BE(20) >= 128, 'the marketplace wants at least 128×128');
  assert.equal(manifest.main, './dist/extension.js');
});

test('indentation: a rule head without its semicolon indents the next line', () => {
  const rules = JSON.parse(read('language-configuration.json')).indentationRules;
  const increase = new RegExp(rules.increaseIndentPattern);
  assert.ok(increase.test('Car ->'));
  assert.ok(increase.test('Body -> container(1, 1, 1, Wheel),'));
  assert.ok(!increase.test('Body -> render(Hood);'));
  assert.ok(!increase.test('attr float x (0, 1);'));
  assert.ok(new RegExp(rules.decreaseIndentPattern).test('  )'));
});
