import { strict as assert } from 'assert';
import { test } from 'node:test';
import { initializationOptions, readSettings } from '../settings';

function getter(values: Record<string, unknown>) {
  return <T>(key: string, fallback: T): T => (key in values ? (values[key] as T) : fallback);
}

test('defaults', () => {
  assert.deepEqual(initializationOptions(readSettings(getter({}))), {
    lint: { configPath: null },
    inlayHints: { enabled: true },
    run: { backend: 'console', seed: null, choice: 'random' },
  });
});

test('values are passed through and sanitised', () => {
  const s = readSettings(
    getter({
      'lint.configPath': ' cfg/yagi-lint.toml ',
      'inlayHints.enabled': false,
      'run.backend': 'sim:world.sim.json',
      'run.seed': 42,
      'run.choiceMode': 'first',
    }),
  );
  assert.deepEqual(initializationOptions(s), {
    lint: { configPath: 'cfg/yagi-lint.toml' },
    inlayHints: { enabled: false },
    run: { backend: 'sim:world.sim.json', seed: 42, choice: 'first' },
  });
  const bad = readSettings(getter({ 'run.seed': 1.5, 'run.choiceMode': 'weird', 'run.backend': '  ' }));
  assert.equal(bad.runSeed, null);
  assert.equal(bad.runChoiceMode, 'random');
  assert.equal(bad.runBackend, 'console');
});
