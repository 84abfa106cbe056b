/**
 * src/protocol.ts against the sample messages it shares with the server's tests
 * (test/protocol/samples.json; the server reads and writes each sample unchanged in
 * tests/lsp/test_protocol_samples.cpp). The key lists below must name exactly the fields of
 * protocol.ts (the compiler holds them to it), and the samples must use exactly those fields.
 */
import { test } from 'node:test';
import * as assert from 'node:assert/strict';
import * as fs from 'fs';
import * as path from 'path';
import {
  AttributeInfo,
  AttributesParams,
  AttributesRequestMethod,
  AttributesResult,
  Diagnostic,
  PreviewContainer,
  PreviewError,
  PreviewNode,
  PreviewParams,
  PreviewRequestMethod,
  PreviewResult,
} from '../../src/protocol';

/** Every field of T, required or optional, and nothing else: a missing or extra key does not compile. */
type AllKeys<T> = { [K in keyof Required<T>]: true };
const fields = <T>(keys: AllKeys<T>): string[] => Object.keys(keys).sort();

const attributeInfo = fields<AttributeInfo>({
  name: true, type: true, min: true, max: true, values: true, default: true, origin: true, group: true, doc: true,
});
const attributesParams = fields<AttributesParams>({ textDocument: true });
const attributesResult = fields<AttributesResult>({ attributes: true, diagnostics: true });
const previewParams = fields<PreviewParams>({
  textDocument: true, values: true, seed: true, primaryColor: true, secondaryColor: true, originalColors: true,
});
const previewNode = fields<PreviewNode>({ node: true, name: true, rule: true, range: true, ruleRange: true, uri: true });
const previewContainer = fields<PreviewContainer>({ min: true, max: true, rule: true, depth: true, range: true, uri: true });
const previewError = fields<PreviewError>({ message: true, range: true, uri: true });
const previewResult = fields<PreviewResult>({ glb: true, nodes: true, containers: true, error: true });
const diagnostic = fields<Diagnostic>({ range: true, severity: true, code: true, message: true });

type Sample = { [key: string]: unknown };
const samples = JSON.parse(
  fs.readFileSync(path.resolve(__dirname, '../../../test/protocol/samples.json'), 'utf8'),
).requests as { [method: string]: { params: Sample[]; results: Sample[] } };

/** The union of the keys of `objects`, sorted. */
function keysOf(objects: Sample[]): string[] {
  return [...new Set(objects.flatMap((o) => Object.keys(o)))].sort();
}

test('the samples cover exactly the custom requests protocol.ts defines', () => {
  assert.deepEqual(Object.keys(samples).sort(), [AttributesRequestMethod, PreviewRequestMethod].sort());
});

test('mcl/attributes samples use exactly the fields of protocol.ts', () => {
  const { params, results } = samples[AttributesRequestMethod];
  assert.deepEqual(keysOf(params), attributesParams);
  assert.deepEqual(keysOf(results), attributesResult);
  const attributes = results.flatMap((r) => r.attributes as Sample[]);
  assert.deepEqual(keysOf(attributes), attributeInfo);
  for (const a of attributes) {
    assert.ok(['int', 'float', 'bool', 'enum'].includes(a.type as string), `type of ${a.name}`);
    assert.ok(['declared', 'builtin', 'shapeKey'].includes(a.origin as string), `origin of ${a.name}`);
    const defaultType = a.type === 'bool' ? 'boolean' : a.type === 'enum' ? 'string' : 'number';
    assert.equal(typeof a.default, defaultType, `default of ${a.name}`);
    assert.equal('min' in a, 'max' in a, `min and max of ${a.name} come together`);
    // An enum has its values and no range; its default is one of them.
    assert.equal('values' in a, a.type === 'enum', `values of ${a.name} exactly for an enum`);
    if (a.type === 'enum') {
      assert.ok(!('min' in a), `no range on enum ${a.name}`);
      assert.ok((a.values as string[]).includes(a.default as string), `default of ${a.name} among its values`);
    }
  }
  // The server sends full LSP diagnostics; protocol.ts names the part the preview reads.
  const diagnostics = results.flatMap((r) => (r.diagnostics ?? []) as Sample[]);
  assert.ok(diagnostics.length > 0);
  for (const d of diagnostics) for (const key of diagnostic) assert.ok(key in d, `diagnostic has ${key}`);
});

test('mcl/preview samples use exactly the fields of protocol.ts', () => {
  const { params, results } = samples[PreviewRequestMethod];
  assert.deepEqual(keysOf(params), previewParams);
  assert.deepEqual(keysOf(results), previewResult);
  assert.deepEqual(keysOf(results.flatMap((r) => r.nodes as Sample[])), previewNode);
  assert.deepEqual(keysOf(results.flatMap((r) => (r.containers ?? []) as Sample[])), previewContainer);
  assert.deepEqual(keysOf(results.filter((r) => r.error).map((r) => r.error as Sample)), previewError);
  for (const r of results) assert.equal('glb' in r, !('error' in r), 'glb is absent exactly when error is set');
  const valueTypes = new Set(params.flatMap((p) => Object.values(p.values as Sample).map((v) => typeof v)));
  assert.deepEqual([...valueTypes].sort(), ['boolean', 'number', 'string'], 'values of every kind, an enum by name');
  for (const p of params) {
    const seed = p.seed as number;
    assert.ok(Number.isInteger(seed) && seed >= 0 && seed < 2 ** 32, 'seed is a whole number in [0, 2^32)');
  }
});
