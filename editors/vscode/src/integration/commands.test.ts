// The server's run commands and code lenses, against the contract in docs/lsp.md ("Commands",
// "Code lenses"), through the extension's own helpers: lens commands rewritten onto the UI
// commands, the run request built by runArguments, the trace formatted for the YAGI Run
// channel, the state rendered as the State view's tables. These need yagi-lsp with the
// yagi.run / yagi.state / yagi.evaluate commands and code lenses (CTest
// editors.vscode.lsp_commands).
import { strict as assert } from 'assert';
import { after, before, test } from 'node:test';
import { LensCommand, rewriteLensCommand } from '../lenses';
import type { EvaluateResult, RunResult, RunTrace, StateResult } from '../protocol';
import { formatTrace, runArguments } from '../runFormat';
import { renderStateHtml } from '../stateHtml';
import { installFakeVscode } from './fakeVscode';
import { defaultSettings, Server } from './server';

const fake = installFakeVscode();
// eslint-disable-next-line @typescript-eslint/no-require-imports
const { RunUi, runClientOf } = require('../runUi') as typeof import('../runUi');

let server: Server;
let uri: string;
before(async () => {
  server = new Server();
  const init = await server.initialize(true);
  const commands = (init.capabilities.executeCommandProvider as { commands: string[] } | undefined)?.commands ?? [];
  for (const c of ['yagi.run', 'yagi.stop', 'yagi.evaluate', 'yagi.state']) assert.ok(commands.includes(c), `executeCommandProvider lists ${c}`);
  assert.ok(init.capabilities.codeLensProvider, 'codeLensProvider');
  ({ uri } = await server.open('tour.yagi'));
});
after(async () => {
  await server.close();
});

test('code lenses, rewritten onto the extension commands', async () => {
  const lenses = await server.conn.sendRequest<Array<{ range: { start: { line: number } }; command?: LensCommand }>>(
    'textDocument/codeLens',
    { textDocument: { uri } },
  );
  const rewritten = lenses.filter((l) => l.command).map((l) => ({ line: l.range.start.line, ...rewriteLensCommand(l.command!) }));
  const program = rewritten.find((l) => l.command === 'yagi.runProgram');
  assert.ok(program, JSON.stringify(lenses));
  assert.deepEqual(program.arguments, [{ uri }]);
  const proc = rewritten.find((l) => l.command === 'yagi.runProcedure');
  assert.ok(proc, JSON.stringify(lenses));
  assert.equal(proc.line, 11);
  assert.deepEqual(proc.arguments, [{ uri, procedure: 'tour', parameters: ['$a', '$b'] }]);
  const ev = rewritten.find((l) => l.command === 'yagi.evaluateFormula');
  assert.ok(ev, JSON.stringify(lenses));
  assert.equal(ev.line, 17); // 0-based: `test` is on the file's line 18
  assert.equal((ev.arguments![0] as { uri: string }).uri, uri);
  assert.match((ev.arguments![0] as { expression: string }).expression, /<"home"> in visited/);
});

test('yagi.state before a run: the initial state, rendered as tables', async () => {
  const s = await server.executeCommand<StateResult>('yagi.state', { uri });
  assert.equal(s.state, 'initial');
  const visited = s.relations.find((r) => r.name === 'visited');
  assert.deepEqual({ ...visited, tuples: undefined }, { name: 'visited', kind: 'fluent', arity: 1, tuples: undefined });
  const html = renderStateHtml(s, { title: 'tour.yagi' });
  assert.match(html, /<span class="kind">fluent<\/span> visited/);
});

test('yagi.run of the program: progress, notifications, the answer, then the state after it', async () => {
  const token = 'itest-run-1';
  const seen = server.notifications.length;
  const r = await server.executeCommand<RunResult>('yagi.run', runArguments(uri, { ...defaultSettings, runSeed: 1 }), token);
  assert.equal(r.ok, true, JSON.stringify(r));
  assert.equal(r.cancelled, false);
  assert.ok(r.steps >= 1);
  const mine = server.notifications.slice(seen);
  const kinds = mine.map((n) => n.method);
  assert.ok(kinds.includes('yagi/runStarted') && kinds.includes('yagi/runFinished'), kinds.join(' '));
  const traces = mine.filter((n) => n.method === 'yagi/runTrace').map((n) => n.params as RunTrace);
  assert.ok(traces.length >= 1);
  assert.deepEqual(formatTrace(traces[0]).slice(0, 2), ['   1  visit("home")', '        signal: visit home']);
  const progress = mine.filter((n) => n.method === '$/progress').map((n) => n.params as { token: string; value: { kind: string } });
  assert.ok(progress.every((p) => p.token === token));
  assert.equal(progress[0]?.value.kind, 'begin');
  assert.equal(progress.at(-1)?.value.kind, 'end');
  const s = await server.executeCommand<StateResult>('yagi.state', { uri });
  assert.equal(s.state, 'lastRun');
  assert.deepEqual(s.relations.find((x) => x.name === 'visited')?.tuples, [['home']]);
  const ev = await server.executeCommand<EvaluateResult>('yagi.evaluate', { uri, expression: '<"home"> in visited' });
  assert.equal(ev.kind, 'formula');
  assert.equal(ev.value, true);
});

test('yagi.run of a procedure with arguments', async () => {
  const r = await server.executeCommand<RunResult>(
    'yagi.run',
    runArguments(uri, defaultSettings, { procedure: 'tour', arguments: ['a', 'b'] }),
  );
  assert.equal(r.ok, true, JSON.stringify(r));
  const s = await server.executeCommand<StateResult>('yagi.state', { uri });
  assert.deepEqual(s.relations.find((x) => x.name === 'visited')?.tuples.map((t) => t[0]).sort(), ['a', 'b', 'home']);
  const failed = await server.executeCommand<RunResult>(
    'yagi.run',
    runArguments(uri, defaultSettings, { procedure: 'tour', arguments: ['home', 'c'] }),
  );
  assert.equal(failed.ok, false, 'visit("home") twice: the precondition fails');
  assert.ok(failed.failure?.message);
});

test('an untrusted workspace: yagi.run is refused', async () => {
  const s = new Server();
  try {
    await s.initialize(false);
    const { uri: u } = await s.open('tour.yagi');
    await assert.rejects(s.executeCommand('yagi.run', runArguments(u, defaultSettings)), /trust/i);
  } finally {
    await s.close();
  }
});

test('the run UI itself (runUi.ts) against the server: state view, run, procedure run, trace channel', async () => {
  const client = runClientOf({
    sendRequest: (m, p) => server.conn.sendRequest(m, p),
    onNotification: (m, h) => server.conn.onNotification(m, h),
    onProgress: (type, token, h) => server.conn.onProgress(type, token, h),
  });
  let changes = 0;
  const ui = new RunUi({ client: () => client, settings: () => defaultSettings, changed: () => changes++ });
  ui.attach(client);
  const before = await ui.showState(uri);
  assert.ok(before && fake.panelHtml.includes('visited'), fake.panelHtml);
  const r = await ui.run({ uri }, false);
  assert.equal(r?.ok, true, JSON.stringify(r) + fake.messages.join('\n'));
  const lines = fake.channels.get('YAGI Run')!;
  assert.ok(lines.some((l) => l.startsWith('── run ') && l.includes('program of tour.yagi')), lines.join('\n'));
  assert.ok(lines.includes('   1  visit("home")'), lines.join('\n'));
  assert.match(lines.at(-1)!, /^── run .*: ok, \d+ steps?$/);
  assert.ok(fake.panelHtml.includes('<td>home</td>'), 'the state view is refreshed after the run');
  fake.inputs.push('"x"', 'y');
  const p = await ui.run({ uri, procedure: 'tour', parameters: ['$a', '$b'] }, true);
  assert.equal(p?.ok, true, JSON.stringify(p));
  assert.ok(fake.panelHtml.includes('<td>x</td>') && fake.panelHtml.includes('<td>y</td>'));
  assert.ok(changes >= 4);
  const ev = await ui.evaluate({ uri, expression: '<"x"> in visited' });
  assert.equal(ev?.value, true);
  ui.dispose();
});
