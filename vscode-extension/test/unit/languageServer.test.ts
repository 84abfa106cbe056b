/**
 * The preview protocol against a real mcl-lsp, when one is built: the shapes that
 * src/protocol.ts promises. Skipped when no binary is found ($MCL_LSP, $MCL_BUILD_DIR/lsp,
 * ../build/lsp), so `npm test` never needs the C++ build.
 */
import { test, after } from 'node:test';
import * as assert from 'node:assert/strict';
import { findBuiltTool } from '../support/serverBinary';
import { RunningServer, plateCollada } from '../support/languageServer';
import {
  AttributesRequestMethod,
  AttributesResult,
  PreviewParams,
  PreviewRequestMethod,
  PreviewResult,
  Range,
} from '../../src/protocol';

type PreviewParamsValues = PreviewParams['values'];

const serverPath = findBuiltTool('MCL_LSP', 'lsp', 'mcl-lsp');
const skip = serverPath === undefined ? 'no built mcl-lsp (set MCL_LSP or build into ../build)' : false;

const goodProgram = `// Wheel diameter in metres.
attr float wheel_size (0.3, 0.8, 0.5);
attr bool spoiler (true);
attr int doors (2, 5, 4);
attr float width (1.2, 2.5, 2.0);
model Plate "plate";
start Car;
Car -> container(1, 0.5, 1, Bottom, Body);
Body -> render(Plate);
`;
const renderLine = 8;

let server: RunningServer | undefined;

function isRange(value: unknown): value is Range {
  const r = value as Range;
  return (
    typeof r === 'object' && r !== null &&
    [r.start?.line, r.start?.character, r.end?.line, r.end?.character].every((n) => Number.isInteger(n) && n >= 0)
  );
}

after(async () => {
  await server?.stop();
});

test('mcl/attributes and mcl/preview answer as src/protocol.ts says', { skip, timeout: 30_000 }, async () => {
  server = await RunningServer.start(serverPath!);
  const c = server.connection;
  server.writeFile('plate.dae', plateCollada);
  const uri = await server.open('car.mcl', goodProgram);

  const attributes = await c.sendRequest<AttributesResult>(AttributesRequestMethod, { textDocument: { uri } });
  const byName = new Map(attributes.attributes.map((a) => [a.name, a]));
  assert.deepEqual(
    { ...byName.get('wheel_size'), doc: undefined },
    { name: 'wheel_size', type: 'float', min: 0.3, max: 0.8, default: 0.5, origin: 'declared', group: 'Attributes', doc: undefined },
  );
  assert.equal(byName.get('spoiler')?.default, true);
  assert.equal(byName.get('spoiler')?.min, undefined);
  assert.equal(byName.get('doors')?.type, 'int');
  assert.equal(byName.get('width')?.origin, 'declared', 'a redeclared built-in is declared');
  assert.equal(byName.get('width')?.group, 'Dimensions');
  for (const name of ['height', 'length']) {
    assert.equal(byName.get(name)?.origin, 'builtin', name);
    assert.equal(byName.get(name)?.group, 'Dimensions', name);
  }
  const names = attributes.attributes.map((a) => a.name);
  assert.ok(names.indexOf('wheel_size') < names.indexOf('spoiler') && names.indexOf('spoiler') < names.indexOf('doors'), 'declaration order');

  const preview = await c.sendRequest<PreviewResult>(PreviewRequestMethod, {
    textDocument: { uri },
    values: { wheel_size: 0.6, spoiler: false, not_an_attribute: 3 },
    seed: 42,
    primaryColor: '#ff0000',
    secondaryColor: '#000000',
    originalColors: false,
  });
  assert.ok(Array.isArray(preview.nodes));
  if (preview.error !== undefined) {
    // A server built without the generator answers with an error; its shape is still the contract.
    assert.match(preview.error.message, /without the generator/, 'a name that is not an attribute is ignored');
    assert.equal(preview.glb, undefined);
    assert.ok(isRange(preview.error.range));
  } else {
    const glb = Buffer.from(preview.glb!, 'base64');
    assert.equal(glb.toString('latin1', 0, 4), 'glTF');
    assert.equal(glb.readUInt32LE(8), glb.length, 'the .glb length field matches');
    const json = JSON.parse(glb.toString('utf8', 20, 20 + glb.readUInt32LE(12))) as { nodes?: Array<{ mesh?: number }> };
    assert.equal(preview.nodes.length, 1, 'one part rendered');
    const [part] = preview.nodes;
    assert.equal(part.name, 'Plate');
    assert.equal(part.rule, 'Body');
    assert.ok(part.node >= 0 && part.node < (json.nodes?.length ?? 0), `node ${part.node} is in the .glb`);
    assert.ok(isRange(part.range) && isRange(part.ruleRange));
    assert.equal(part.range.start.line, renderLine, 'the range is the render call');
    assert.equal(part.range.start.character, goodProgram.split('\n')[renderLine].indexOf('render'));
    assert.equal(part.ruleRange.start.line, renderLine);
    assert.equal(part.ruleRange.start.character, 0);
    for (const container of preview.containers ?? []) {
      assert.equal(container.min.length, 3);
      assert.ok(container.min.every((v, axis) => v <= container.max[axis]), `container of ${container.rule} has min <= max`);
      assert.ok(Number.isInteger(container.depth) && container.depth >= 0);
    }
    // A value outside its range is an error, not clamped.
    const outside = await c.sendRequest<PreviewResult>(PreviewRequestMethod, { textDocument: { uri }, values: { wheel_size: 5 }, seed: 1 });
    assert.equal(outside.glb, undefined);
    assert.match(outside.error?.message ?? '', /wheel_size/);
  }

  // A broken file: the first error with its line, no .glb.
  const broken = await server.open('broken.mcl', 'start Car;\nCar -> container(1, 1, 1, Missing);\n');
  const failed = await c.sendRequest<PreviewResult>(PreviewRequestMethod, { textDocument: { uri: broken }, values: {}, seed: 1 });
  assert.equal(failed.glb, undefined);
  assert.deepEqual(failed.nodes, []);
  assert.ok(failed.error !== undefined);
  assert.match(failed.error.message, /MCL002/);
  assert.equal(failed.error.range.start.line, 1);
});

const enumProgram = `attr enum body_style (sedan, coupe, wagon) = coupe;
model Plate "plate";
start Car;
Car -> body_style == wagon ? container(Two) : container(One);
Two -> render(Plate), container(1, 1, 0.5, Front, One);
One -> render(Plate);
`;

test('an enum attribute: its values and default by name, and the chosen name generates', { skip, timeout: 30_000 }, async () => {
  server ??= await RunningServer.start(serverPath!);
  const c = server.connection;
  server.writeFile('plate.dae', plateCollada);
  const uri = await server.open('styles.mcl', enumProgram);
  const attributes = await c.sendRequest<AttributesResult>(AttributesRequestMethod, { textDocument: { uri } });
  const style = attributes.attributes.find((a) => a.name === 'body_style');
  assert.deepEqual(style, {
    name: 'body_style', type: 'enum', values: ['sedan', 'coupe', 'wagon'], default: 'coupe', origin: 'declared', group: 'Attributes',
  });

  const generate = (values: PreviewParamsValues) =>
    c.sendRequest<PreviewResult>(PreviewRequestMethod, { textDocument: { uri }, values, seed: 1 });
  const byDefault = await generate({});
  if (byDefault.error !== undefined) return;  // a server built without the generator: the shape above is the contract
  assert.equal(byDefault.nodes.length, 1, 'coupe: one plate');
  assert.equal((await generate({ body_style: 'wagon' })).nodes.length, 2, 'wagon: two plates');
  const misspelt = await generate({ body_style: 'wagn' });
  assert.equal(misspelt.glb, undefined);
  assert.match(misspelt.error?.message ?? '', /MCL201.*'wagn'.*did you mean 'wagon'/);
});
