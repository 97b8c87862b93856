import { strict as assert } from 'assert';
import { test } from 'node:test';
import { configurationChange, initializationOptions, readSettings, SERVER_SETTING_SECTIONS } from '../settings';

function getter(values: Record<string, unknown>) {
  return <T>(key: string, fallback: T): T => (key in values ? (values[key] as T) : fallback);
}

test('defaults, in the shape of the server contract', () => {
  assert.deepEqual(initializationOptions(readSettings(getter({})), true), {
    lint: { configPath: null },
    inlayHints: { enabled: true },
    run: { backend: 'console', seed: null, choice: 'random' },
    workspaceTrusted: true,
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
  assert.deepEqual(initializationOptions(s, false), {
    lint: { configPath: 'cfg/yagi-lint.toml' },
    inlayHints: { enabled: false },
    run: { backend: 'sim:world.sim.json', seed: 42, choice: 'first' },
    workspaceTrusted: false,
  });
  const bad = readSettings(getter({ 'run.seed': 1.5, 'run.choiceMode': 'weird', 'run.backend': '  ' }));
  assert.equal(bad.runSeed, null);
  assert.equal(bad.runChoiceMode, 'random');
  assert.equal(bad.runBackend, 'console');
});

test('didChangeConfiguration carries the same object under settings.yagi', () => {
  const s = readSettings(getter({ 'run.seed': 3 }));
  const change = configurationChange(s, true);
  assert.deepEqual(Object.keys(change), ['settings']);
  assert.deepEqual(Object.keys(change.settings), ['yagi']);
  assert.deepEqual(change.settings.yagi, initializationOptions(s, true));
  assert.ok(!SERVER_SETTING_SECTIONS.includes('yagi.server'), 'server path changes restart instead');
});
