import { test } from 'node:test';
import * as assert from 'node:assert/strict';
import type { AttributeInfo } from '../../src/protocol';
import {
  defaultValue,
  groupAttributes,
  randomSeed,
  randomValues,
  reconcileValues,
  stepFor,
} from '../../src/webview/attributeValues';

const float = (name: string, min: number, max: number, def: number, group = 'Attributes'): AttributeInfo => ({
  name, type: 'float', min, max, default: def, origin: 'declared', group,
});

/** A deterministic generator (a linear congruential one) so the draws are reproducible. */
function sequence(seed: number): () => number {
  let state = seed;
  return () => {
    state = (state * 1664525 + 1013904223) >>> 0;
    return state / 0x100000000;
  };
}

test('defaults: the given default, ints whole, bools boolean', () => {
  assert.equal(defaultValue(float('a', 0, 1, 0.25)), 0.25);
  assert.equal(defaultValue({ name: 'n', type: 'int', min: 0, max: 9, default: 3, origin: 'declared', group: 'A' }), 3);
  assert.equal(defaultValue({ name: 'b', type: 'bool', default: true, origin: 'declared', group: 'A' }), true);
});

test('enums: the default by name, a value kept while the enum still has it, draws among the values', () => {
  const style = (values: string[], def: string): AttributeInfo => ({
    name: 'style', type: 'enum', values, default: def, origin: 'declared', group: 'A',
  });
  assert.equal(defaultValue(style(['sedan', 'coupe'], 'coupe')), 'coupe');
  assert.equal(defaultValue(style(['sedan', 'coupe'], 'gone')), 'sedan', 'a default it does not have: the first value');
  assert.deepEqual(reconcileValues([style(['sedan', 'coupe', 'wagon'], 'sedan')], { style: 'wagon' }), { style: 'wagon' });
  assert.deepEqual(reconcileValues([style(['sedan', 'coupe'], 'sedan')], { style: 'wagon' }), { style: 'sedan' });
  assert.deepEqual(reconcileValues([style(['sedan', 'coupe'], 'coupe')], { style: 1 }), { style: 'coupe' }, 'a number is no value');
  const random = sequence(7);
  const drawn = new Set<string>();
  for (let i = 0; i < 60; ++i) drawn.add(randomValues([style(['a', 'b', 'c'], 'a')], {}, random).style as string);
  assert.deepEqual([...drawn].sort(), ['a', 'b', 'c']);
});

test('reconcile keeps values that still fit and resets the others', () => {
  const attributes: AttributeInfo[] = [
    float('kept', 0, 1, 0.5),
    float('narrowed', 0, 0.5, 0.1),
    { name: 'now_int', type: 'int', min: 0, max: 10, default: 2, origin: 'declared', group: 'A' },
    { name: 'now_bool', type: 'bool', default: false, origin: 'declared', group: 'A' },
    float('added', 1, 2, 1.5),
  ];
  const previous = { kept: 0.9, narrowed: 0.8, now_int: 2.5, now_bool: 1, removed: 4 };
  assert.deepEqual(reconcileValues(attributes, previous), { kept: 0.9, narrowed: 0.1, now_int: 2, now_bool: false, added: 1.5 });
});

test('Randomize draws every ranged attribute inside its range', () => {
  const attributes: AttributeInfo[] = [
    float('f', -1, 1, 0),
    { name: 'i', type: 'int', min: 2, max: 5, default: 2, origin: 'declared', group: 'A' },
    { name: 'b', type: 'bool', default: false, origin: 'declared', group: 'A' },
    { name: 'free', type: 'float', default: 7, origin: 'declared', group: 'A' },
  ];
  const random = sequence(42);
  const seenInts = new Set<number>();
  const seenBools = new Set<boolean>();
  for (let round = 0; round < 200; round++) {
    const values = randomValues(attributes, { f: 0, i: 2, b: false, free: 7 }, random);
    assert.ok((values.f as number) >= -1 && (values.f as number) <= 1);
    assert.ok(Number.isInteger(values.i) && (values.i as number) >= 2 && (values.i as number) <= 5);
    assert.equal(values.free, 7);
    seenInts.add(values.i as number);
    seenBools.add(values.b as boolean);
  }
  assert.deepEqual([...seenInts].sort(), [2, 3, 4, 5], 'both ends of an int range are drawn');
  assert.equal(seenBools.size, 2);
});

test('the extreme draws stay inside the range', () => {
  const attributes = [float('f', 0.3, 0.8, 0.5), { name: 'i', type: 'int', min: 0, max: 3, default: 0, origin: 'declared', group: 'A' } as AttributeInfo];
  const high = randomValues(attributes, {}, () => 0.9999999);
  const low = randomValues(attributes, {}, () => 0);
  assert.equal(high.i, 3);
  assert.equal(low.i, 0);
  assert.ok((high.f as number) <= 0.8 && (low.f as number) >= 0.3);
});

test('slider steps fit the range', () => {
  assert.equal(stepFor(float('f', 0, 1, 0)), 0.01);
  assert.equal(stepFor(float('f', 0, 100, 0)), 1);
  assert.equal(stepFor({ name: 'i', type: 'int', min: 0, max: 1000, default: 0, origin: 'declared', group: 'A' }), 1);
});

test('seeds are whole numbers below 2^32', () => {
  assert.equal(randomSeed(() => 0.9999999999), 4294967295);
  assert.equal(randomSeed(() => 0), 0);
});

test('groups come in order of first appearance', () => {
  const groups = groupAttributes([float('a', 0, 1, 0), float('width', 1, 2, 1, 'Dimensions'), float('b', 0, 1, 0), float('k', 0, 1, 0, 'Shape keys')]);
  assert.deepEqual([...groups.keys()], ['Attributes', 'Dimensions', 'Shape keys']);
  assert.deepEqual(groups.get('Attributes')!.map((a) => a.name), ['a', 'b']);
});
