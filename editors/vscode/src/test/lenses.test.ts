// Lens rewriting, procedure quick-pick items from documentSymbol, argument prompting.
import { strict as assert } from 'assert';
import { test } from 'node:test';
import { argumentValue, procedureItems, promptArguments, rewriteLensCommand } from '../lenses';

test('the server lens commands are rewritten onto the UI commands, arguments kept', () => {
  assert.deepEqual(rewriteLensCommand({ title: '▶ Run program', command: 'yagi.run', arguments: [{ uri: 'file:///a.y' }] }), {
    title: '▶ Run program',
    command: 'yagi.runProgram',
    arguments: [{ uri: 'file:///a.y' }],
  });
  const proc = { uri: 'file:///a.y', procedure: 'serve', parameters: ['$n'] };
  assert.deepEqual(rewriteLensCommand({ title: '▶ Run', command: 'yagi.run', arguments: [proc] }), {
    title: '▶ Run',
    command: 'yagi.runProcedure',
    arguments: [proc],
  });
  const ev = { uri: 'file:///a.y', expression: '<"1"> in on' };
  assert.equal(rewriteLensCommand({ title: 'Evaluate', command: 'yagi.evaluate', arguments: [ev] }).command, 'yagi.evaluateFormula');
  const other = { title: '3 references', command: 'editor.action.showReferences', arguments: [1, 2] };
  assert.deepEqual(rewriteLensCommand(other), other);
});

test('procedure items come from symbols with detail "proc" and their $ children', () => {
  const sym = (name: string, detail: string, children: string[] = []) => ({
    name,
    detail,
    kind: detail === 'proc' || detail === 'action' ? 12 : 13,
    selectionRange: { start: { line: 4, character: 5 } },
    children: children.map((c) => ({ name: c, detail: c.startsWith('$') ? 'parameter' : 'String', kind: 13 })),
  });
  const items = procedureItems([
    sym('on', 'fluent', ['column 1']),
    sym('up', 'action', ['$n']),
    sym('serve', 'proc', ['$n', '$m']),
    sym('park', 'proc'),
  ]);
  assert.deepEqual(items, [
    { label: 'serve', description: '($n, $m)', procedure: 'serve', parameters: ['$n', '$m'], line: 4 },
    { label: 'park', description: '()', procedure: 'park', parameters: [], line: 4 },
  ]);
  assert.deepEqual(procedureItems(null), []);
});

test('arguments are asked in order; quotes around a value are optional; cancel stops', async () => {
  const asked: string[] = [];
  const answers = [' "5" ', 'a b'];
  const values = await promptArguments('serve', ['$n', '$m'], async (p) => {
    asked.push(`${p.title}|${p.prompt}`);
    return answers[p.index];
  });
  assert.deepEqual(values, ['5', 'a b']);
  assert.deepEqual(asked, ['serve($n, $m)|Value of $n (1 of 2)', 'serve($n, $m)|Value of $m (2 of 2)']);
  let calls = 0;
  assert.equal(await promptArguments('serve', ['$n', '$m'], async () => (calls++, undefined)), undefined);
  assert.equal(calls, 1, 'no further question after a cancel');
  assert.deepEqual(await promptArguments('park', [], async () => assert.fail('no question')), []);
  assert.equal(argumentValue('"'), '"');
  assert.equal(argumentValue('""'), '');
});
