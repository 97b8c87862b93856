// The run UI's pure parts: request arguments, trace lines, outcome, evaluation, trust gate.
import { strict as assert } from 'assert';
import { test } from 'node:test';
import {
  formatEvaluation,
  formatFinished,
  formatOutput,
  formatStarted,
  formatTrace,
  outcomeSummary,
  runArguments,
  statusBarText,
  trustGate,
} from '../runFormat';
import { readSettings } from '../settings';

const defaults = readSettings(<T>(_k: string, d: T) => d);
const loc = (line: number, character: number) => ({
  uri: 'file:///w/dir/my%20elevator.y',
  range: { start: { line, character }, end: { line, character: character + 1 } },
});

test('run arguments: settings defaults, a seed only when set, procedure and values', () => {
  assert.deepEqual(runArguments('file:///a.y', defaults), { uri: 'file:///a.y', backend: 'console', choice: 'random' });
  const s = { ...defaults, runSeed: 0, runBackend: 'sim:x.json', runChoiceMode: 'first' as const };
  assert.deepEqual(runArguments('file:///a.y', s, { procedure: 'serve', arguments: ['3'] }), {
    uri: 'file:///a.y',
    backend: 'sim:x.json',
    choice: 'first',
    seed: 0,
    procedure: 'serve',
    arguments: ['3'],
  });
});

test('trust gate', () => {
  assert.equal(trustGate(true), undefined);
  assert.match(trustGate(false)!, /untrusted workspace/);
});

test('trace lines: step, call with quoted values, signal, bindings', () => {
  assert.equal(formatStarted({ runId: 4, uri: 'file:///w/my%20dir/elevator.y', backend: 'console' }),
    '── run 4: program of elevator.y, backend console');
  assert.match(formatStarted({ runId: 4, uri: 'file:///e.y', procedure: 'serve', backend: 'sim:s.json' }), /procedure serve of e\.y/);
  assert.deepEqual(formatTrace({ runId: 1, step: 3, action: 'up', arguments: ['5', 'a "b"'] }), ['   3  up("5", "a \\"b\\"")']);
  assert.deepEqual(
    formatTrace({ runId: 1, step: 12, action: 'go', arguments: [], signal: 'go 5', bindings: { $n: '5', $m: 'x' } }),
    ['  12  go()', '        signal: go 5', '        bindings: $n = "5", $m = "x"'],
  );
  assert.deepEqual(formatOutput({ runId: 1, text: 'a\nb\n' }), ['  │ a', '  │ b']);
});

test('finish lines and status bar: ok, failed with location and stack, cancelled', () => {
  assert.deepEqual(formatFinished({ runId: 2, ok: true, cancelled: false, steps: 1 }), ['── run 2: ok, 1 step']);
  const failed = {
    runId: 2,
    ok: false,
    cancelled: false,
    steps: 4,
    failure: { message: 'precondition of up("7") is false', location: loc(9, 2), stack: [{ description: 'proc serve', location: loc(20, 4) }] },
  };
  assert.deepEqual(formatFinished(failed), [
    '── run 2: failed: precondition of up("7") is false (my elevator.y:10:3) after 4 steps',
    '    in proc serve at my elevator.y:21:5',
  ]);
  assert.deepEqual(formatFinished({ runId: 2, ok: false, cancelled: true, steps: 7 }), ['── run 2: cancelled after 7 steps']);
  assert.deepEqual(outcomeSummary(failed), { icon: '$(error)', text: 'failed: precondition of up("7") is false' });
  assert.equal(statusBarText('running', undefined), '$(check) YAGI');
  assert.equal(statusBarText('running', { ok: true, cancelled: false, steps: 5 }), '$(check) YAGI $(pass) ok, 5 steps');
  assert.equal(statusBarText('running', { ok: false, cancelled: true, steps: 5 }), '$(check) YAGI $(debug-stop) cancelled, 5 steps');
  assert.equal(statusBarText('starting', { ok: true, cancelled: false, steps: 5 }, true), '$(sync~spin) YAGI $(loading~spin) running');
  const long = statusBarText('running', { ...failed, failure: { message: 'x'.repeat(100) } });
  assert.ok(long.length < 80 && long.endsWith('…'), long);
});

test('evaluation results', () => {
  assert.deepEqual(
    formatEvaluation({ expression: 'exists <$x> in on', kind: 'formula', value: true, witnesses: [{ $x: '2' }, { $x: '3' }], state: 'initial' }),
    ['exists <$x> in on  ⇒  true (in the initial state)', '    $x = "2"', '    $x = "3"'],
  );
  assert.deepEqual(formatEvaluation({ expression: 'on', kind: 'set', value: [['2'], ['3']], state: 'lastRun' }), [
    'on  ⇒  2 tuples (in the state after the last run)',
    '    <"2">',
    '    <"3">',
  ]);
  assert.deepEqual(formatEvaluation({ expression: '"a" + "b"', kind: 'value', value: 'ab', state: 'initial' }), [
    '"a" + "b"  ⇒  "ab" (in the initial state)',
  ]);
  assert.equal(formatEvaluation({ expression: 'false', kind: 'formula', value: false, state: 'initial' })[0], 'false  ⇒  false (in the initial state)');
});
