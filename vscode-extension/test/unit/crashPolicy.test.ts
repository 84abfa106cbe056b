import { test } from 'node:test';
import * as assert from 'node:assert/strict';
import { CrashPolicy } from '../../src/crashPolicy';

test('restarts until the fifth crash within three minutes, then gives up', () => {
  let now = 0;
  const policy = new CrashPolicy(5, 180_000, () => now);
  const decisions = [];
  for (let i = 0; i < 5; i++) {
    decisions.push(policy.shouldRestartAfterCrash());
    now += 10_000;
  }
  assert.deepEqual(decisions, [true, true, true, true, false]);
  assert.equal(policy.recentCrashes, 5);
});

test('crashes older than the window are forgotten', () => {
  let now = 0;
  const policy = new CrashPolicy(3, 1000, () => now);
  assert.equal(policy.shouldRestartAfterCrash(), true);
  now = 500;
  assert.equal(policy.shouldRestartAfterCrash(), true);
  now = 1600; // the first two have left the window
  assert.equal(policy.shouldRestartAfterCrash(), true);
  assert.equal(policy.recentCrashes, 1);
});

test('a manual restart starts counting afresh', () => {
  const policy = new CrashPolicy(2, 1000, () => 0);
  assert.equal(policy.shouldRestartAfterCrash(), true);
  assert.equal(policy.shouldRestartAfterCrash(), false);
  policy.reset();
  assert.equal(policy.shouldRestartAfterCrash(), true);
});
