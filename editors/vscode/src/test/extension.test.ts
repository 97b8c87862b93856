// Activation of the extension with the `vscode` module and the language client mocked:
// command registration, `.y` language switching, server start, workspace trust, settings
// changes, the code-lens middleware, and the run UI (run / procedure pick / argument prompts /
// stop / evaluate / state view / run trace channel / status bar).
import { strict as assert } from 'assert';
import * as fs from 'fs';
import * as os from 'os';
import * as path from 'path';
import { afterEach, test } from 'node:test';
import { rewriteLensCommand } from '../lenses';
// eslint-disable-next-line @typescript-eslint/no-require-imports
const Module = require('module');

type Listener = (e: unknown) => unknown;
interface FakeDoc {
  uri: { scheme: string; toString(): string };
  fileName: string;
  languageId: string;
  getText(): string;
}

class Emitter {
  listeners: Listener[] = [];
  event = (l: Listener) => {
    this.listeners.push(l);
    return { dispose: () => (this.listeners = this.listeners.filter((x) => x !== l)) };
  };
  async fire(e: unknown): Promise<void> {
    for (const l of [...this.listeners]) await l(e);
  }
}

interface World {
  vscode: Record<string, unknown>;
  commands: Map<string, (...a: unknown[]) => unknown>;
  docs: FakeDoc[];
  languageChanges: Array<[string, string]>;
  /** Globs of the file system watchers created. */
  watchers: string[];
  errors: string[];
  clients: ClientRec[];
  onOpen: Emitter;
  onConfig: Emitter;
  onTrust: Emitter;
  channels: Map<string, string[]>;
  infos: string[];
  statusTexts: string[];
  quickPick: (items: Array<{ label: string }>) => unknown;
  inputs: string[];
  asked: string[];
  panels: Array<{ html: string; title: string; disposed: boolean }>;
  contexts: Record<string, unknown>;
  /** How the fake server answers a request. */
  answer: (method: string, params: Record<string, unknown>, c: ClientRec) => unknown;
  settings: { workspace: Record<string, unknown>; global: Record<string, unknown> };
  trusted: boolean;
  activeDoc?: FakeDoc;
}

interface ClientRec {
  id: string;
  serverOptions: { run: { command: string; args: string[] } };
  clientOptions: Record<string, unknown>;
  started: boolean;
  requests: Array<{ method: string; params: Record<string, unknown> }>;
  notifications: Array<{ method: string; params: unknown }>;
  handlers: Map<string, (p: unknown) => void>;
  progress: Map<string | number, (v: unknown) => void>;
}

function doc(fileName: string, languageId: string, text: string): FakeDoc {
  const uri = `file://${fileName}`;
  return { uri: { scheme: 'file', toString: () => uri }, fileName, languageId, getText: () => text };
}

function makeWorld(docs: FakeDoc[], trusted = true): World {
  const w: World = {
    vscode: {},
    commands: new Map(),
    docs,
    languageChanges: [],
    watchers: [],
    errors: [],
    clients: [],
    onOpen: new Emitter(),
    onConfig: new Emitter(),
    onTrust: new Emitter(),
    channels: new Map(),
    infos: [],
    statusTexts: [],
    quickPick: () => undefined,
    inputs: [],
    asked: [],
    panels: [],
    contexts: {},
    answer: () => null,
    settings: { workspace: {}, global: {} },
    trusted,
  };
  const noEvent = () => ({ dispose() {} });
  const value = (k: string) => (k in w.settings.workspace ? w.settings.workspace[k] : w.settings.global[k]);
  w.vscode = {
    StatusBarAlignment: { Left: 1 },
    ProgressLocation: { Notification: 15 },
    ViewColumn: { Beside: -2 },
    ThemeColor: class {
      constructor(public id: string) {}
    },
    window: {
      createOutputChannel: (name: string) => {
        const lines: string[] = [];
        w.channels.set(name, lines);
        return { appendLine: (l: string) => lines.push(l), show() {}, dispose() {} };
      },
      createStatusBarItem: () => {
        const item = { show() {}, hide() {}, dispose() {} } as Record<string, unknown>;
        Object.defineProperty(item, 'text', { set: (t: string) => w.statusTexts.push(t), get: () => w.statusTexts.at(-1) });
        return item;
      },
      // never resolves, like a message the user has not dismissed yet
      showErrorMessage: (m: string) => {
        w.errors.push(m);
        return new Promise(() => {});
      },
      showWarningMessage: (m: string) => {
        w.errors.push(m);
        return new Promise(() => {});
      },
      showInformationMessage: (m: string) => {
        w.infos.push(m);
        return new Promise(() => {});
      },
      showQuickPick: async (items: Array<{ label: string }>) => w.quickPick(items),
      showInputBox: async (o: { prompt: string }) => {
        w.asked.push(o.prompt);
        return w.inputs.shift();
      },
      withProgress: async (_o: unknown, task: (p: unknown, t: unknown) => Promise<unknown>) =>
        task({ report() {} }, { isCancellationRequested: false }),
      createWebviewPanel: () => {
        const rec = { html: '', title: '', disposed: false };
        w.panels.push(rec);
        return {
          webview: {
            cspSource: 'vscode-webview:',
            set html(h: string) {
              rec.html = h;
            },
          },
          set title(t: string) {
            rec.title = t;
          },
          reveal() {},
          onDidDispose: () => ({ dispose() {} }),
          dispose: () => (rec.disposed = true),
        };
      },
      get activeTextEditor() {
        return w.activeDoc ? { document: w.activeDoc } : undefined;
      },
      onDidChangeActiveTextEditor: noEvent,
    },
    commands: {
      registerCommand: (id: string, f: (...a: unknown[]) => unknown) => {
        w.commands.set(id, f);
        return { dispose() {} };
      },
      executeCommand: async (id: string, key: string, value: unknown) => {
        if (id === 'setContext') w.contexts[key] = value;
      },
    },
    languages: {
      getLanguages: async () => ['plaintext', 'yagi', 'yacc'],
      setTextDocumentLanguage: async (d: FakeDoc, id: string) => {
        w.languageChanges.push([d.fileName, id]);
        // VS Code closes the document and opens it again with the new language
        const again = { ...d, languageId: id };
        w.docs = w.docs.map((x) => (x === d ? again : x));
        if (w.activeDoc === d) w.activeDoc = again;
        await w.onOpen.fire(again);
        return again;
      },
    },
    workspace: {
      get textDocuments() {
        return w.docs;
      },
      get workspaceFolders() {
        return [{ uri: { fsPath: '/nonexistent-ws' } }];
      },
      get isTrusted() {
        return w.trusted;
      },
      getConfiguration: () => ({
        get: (k: string, d: unknown) => value(k) ?? d,
        inspect: (k: string) => ({ globalValue: w.settings.global[k], workspaceValue: w.settings.workspace[k] }),
      }),
      onDidOpenTextDocument: w.onOpen.event,
      onDidChangeConfiguration: w.onConfig.event,
      createFileSystemWatcher: (glob: string) => {
        w.watchers.push(glob);
        return { dispose() {} };
      },
      onDidGrantWorkspaceTrust: w.onTrust.event,
    },
  };
  return w;
}

const languageClientMock = (w: World) => ({
  TransportKind: { stdio: 0 },
  RevealOutputChannelOn: { Never: 4 },
  State: { Stopped: 1, Starting: 3, Running: 2 },
  WorkDoneProgress: { type: { method: '$/progress' } },
  LanguageClient: class {
    rec: ClientRec;
    constructor(id: string, _name: string, serverOptions: never, clientOptions: never) {
      this.rec = {
        id,
        serverOptions,
        clientOptions,
        started: false,
        requests: [],
        notifications: [],
        handlers: new Map(),
        progress: new Map(),
      };
      w.clients.push(this.rec);
    }
    onDidChangeState() {
      return { dispose() {} };
    }
    onNotification(method: string, h: (p: unknown) => void) {
      this.rec.handlers.set(method, h);
      return { dispose: () => this.rec.handlers.delete(method) };
    }
    onProgress(_type: unknown, token: string | number, h: (v: unknown) => void) {
      this.rec.progress.set(token, h);
      return { dispose: () => this.rec.progress.delete(token) };
    }
    async sendRequest(method: string, params: Record<string, unknown>) {
      this.rec.requests.push({ method, params });
      return w.answer(method, params, this.rec);
    }
    async sendNotification(method: string, params: unknown) {
      this.rec.notifications.push({ method, params });
    }
    async start() {
      this.rec.started = true;
    }
    async stop() {}
    async dispose() {}
  },
});

const extensionPath = path.resolve(__dirname, '..', 'extension.js');
const originalLoad = Module._load;

async function activateIn(w: World): Promise<typeof import('../extension')> {
  Module._load = function (request: string, ...rest: unknown[]) {
    if (request === 'vscode') return w.vscode;
    if (request === 'vscode-languageclient/node') return languageClientMock(w);
    return originalLoad.call(this, request, ...rest);
  };
  // every module of the extension is loaded again, bound to this world's `vscode`
  const outDir = path.dirname(extensionPath) + path.sep;
  for (const k of Object.keys(require.cache)) {
    if (k.startsWith(outDir) && !k.includes(`${path.sep}test${path.sep}`)) delete require.cache[k];
  }
  // eslint-disable-next-line @typescript-eslint/no-require-imports
  const ext: typeof import('../extension') = require(extensionPath);
  await ext.activate({ subscriptions: [] } as never);
  return ext;
}

let current: typeof import('../extension') | undefined;
afterEach(async () => {
  await current?.deactivate();
  current = undefined;
  Module._load = originalLoad;
});

function fakeServer(): string {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'yagi-ext-test-'));
  const p = path.join(dir, 'yagi-lsp');
  fs.writeFileSync(p, '#!/bin/sh\n', { mode: 0o755 });
  return p;
}

const yagiText = 'fluent greeted[String];\n';
const bisonText = '%token NUM\n%%\nexp: NUM ;\n';

test('registers every command', async () => {
  const w = makeWorld([]);
  current = await activateIn(w);
  assert.deepEqual([...w.commands.keys()].sort(), [
    'yagi.evaluateFormula',
    'yagi.restartServer',
    'yagi.runProcedure',
    'yagi.runProgram',
    'yagi.showServerLog',
    'yagi.showState',
    'yagi.stopRun',
    'yagi.toggleLanguage',
  ]);
  assert.equal(w.clients.length, 0, 'no YAGI document: no server');
});

test('a plain-text .y with YAGI content becomes YAGI and starts the server; Bison stays', async () => {
  const server = fakeServer();
  const w = makeWorld([doc('/w/hello.y', 'plaintext', yagiText), doc('/w/calc.y', 'plaintext', bisonText)]);
  w.settings.global['server.path'] = server;
  w.settings.global['run.seed'] = 7;
  current = await activateIn(w);
  assert.deepEqual(w.languageChanges, [['/w/hello.y', 'yagi']]);
  assert.equal(w.clients.length, 1);
  const c = w.clients[0];
  assert.equal(c.id, 'yagi');
  assert.equal(c.started, true);
  assert.equal(c.serverOptions.run.command, server);
  assert.deepEqual((c.clientOptions.initializationOptions as { run: unknown }).run, {
    backend: 'console',
    seed: 7,
    choice: 'random',
  });
  // a later YAGI document does not start a second server
  await w.onOpen.fire(doc('/w/other.yagi', 'yagi', yagiText));
  assert.equal(w.clients.length, 1);
});

test('untrusted workspace: the workspace value of yagi.server.path is ignored', async () => {
  const good = fakeServer();
  const evil = fakeServer();
  const w = makeWorld([doc('/w/a.yagi', 'yagi', yagiText)], false);
  w.settings.global['server.path'] = good;
  w.settings.workspace['server.path'] = evil;
  w.settings.workspace['server.args'] = ['--evil'];
  current = await activateIn(w);
  assert.equal(w.clients[0].serverOptions.run.command, good);
  assert.deepEqual(w.clients[0].serverOptions.run.args, []);
});

test('trusted workspace: the workspace value wins', async () => {
  const good = fakeServer();
  const ws = fakeServer();
  const w = makeWorld([doc('/w/a.yagi', 'yagi', yagiText)], true);
  w.settings.global['server.path'] = good;
  w.settings.workspace['server.path'] = ws;
  current = await activateIn(w);
  assert.equal(w.clients[0].serverOptions.run.command, ws);
});

test('server not found: an error message, and activation does not wait for it', async () => {
  const w = makeWorld([doc('/w/a.yagi', 'yagi', yagiText)]);
  w.settings.global['server.path'] = '/nonexistent/yagi-lsp';
  current = await activateIn(w);
  assert.equal(w.clients.length, 0);
  assert.equal(w.errors.length, 1);
  assert.match(w.errors[0], /nonexistent/);
});

test('after the user switches a file by hand, it is not switched back', async () => {
  const server = fakeServer();
  const d = doc('/w/hello.y', 'yagi', yagiText);
  const w = makeWorld([d]);
  w.settings.global['server.path'] = server;
  w.activeDoc = d;
  current = await activateIn(w);
  await w.commands.get('yagi.toggleLanguage')!();
  assert.deepEqual(w.languageChanges, [['/w/hello.y', 'yacc']], 'YAGI -> Yacc, and no automatic switch back');
  await w.commands.get('yagi.toggleLanguage')!();
  assert.deepEqual(w.languageChanges.at(-1), ['/w/hello.y', 'yagi']);
});

// ---- the run UI, the lens middleware, settings changes ------------------------------------

const programUri = 'file:///w/elevator.yagi';

function docAt(uri: string): FakeDoc {
  return { ...doc(uri.slice('file://'.length), 'yagi', yagiText), uri: { scheme: 'file', toString: () => uri } };
}

async function started(trusted = true): Promise<{ w: World; c: ClientRec }> {
  const d = docAt(programUri);
  const w = makeWorld([d], trusted);
  w.settings.global['server.path'] = fakeServer();
  w.activeDoc = d;
  current = await activateIn(w);
  assert.equal(w.clients.length, 1);
  return { w, c: w.clients[0] };
}

/** A fake server run: notifications while the request runs, then the answer. */
function fakeRun(c: ClientRec, params: Record<string, unknown>, ok = true) {
  const token = params.workDoneToken as string;
  c.progress.get(token)?.({ kind: 'begin', title: 'run' });
  c.progress.get(token)?.({ kind: 'report', message: '1 actions, 0 search states' });
  c.handlers.get('yagi/runStarted')!({ runId: 7, uri: programUri, backend: 'console' });
  c.handlers.get('yagi/runTrace')!({ runId: 7, step: 1, action: 'up', arguments: ['5'], signal: 'elevator up 5' });
  c.handlers.get('yagi/runOutput')!({ runId: 7, text: 'hello\n' });
  const end = ok
    ? { runId: 7, ok: true, cancelled: false, steps: 3 }
    : { runId: 7, ok: false, cancelled: false, steps: 1, failure: { message: 'no candidate', location: null, stack: [] } };
  c.handlers.get('yagi/runFinished')!(end);
  c.progress.get(token)?.({ kind: 'end' });
  return { ...end, backend: 'console' };
}

const symbols = [
  { name: 'on', detail: 'fluent', kind: 13, children: [] },
  { name: 'park', detail: 'proc', kind: 12, children: [] },
  { name: 'serve', detail: 'proc', kind: 12, children: [{ name: '$n', detail: 'parameter', kind: 13 }] },
];

test('initialization options carry workspaceTrusted; no raw settings sync; YAGI files watched', async () => {
  const { w, c } = await started(false);
  const init = c.clientOptions.initializationOptions as Record<string, unknown>;
  assert.equal(init.workspaceTrusted, false);
  assert.deepEqual(init.lint, { configPath: null });
  const sync = c.clientOptions.synchronize as Record<string, unknown>;
  assert.equal(sync.configurationSection, undefined);
  assert.ok(sync.fileEvents);
  assert.deepEqual(w.watchers, ['**/*.{y,yagi}']);
});

test('a yagi.* setting change sends didChangeConfiguration in the contract shape; a server path change restarts', async () => {
  const { w, c } = await started();
  w.settings.global['run.seed'] = 11;
  await w.onConfig.fire({ affectsConfiguration: (s: string) => s === 'yagi.run' || s === 'yagi' });
  assert.deepEqual(c.notifications, [
    {
      method: 'workspace/didChangeConfiguration',
      params: {
        settings: {
          yagi: {
            lint: { configPath: null },
            inlayHints: { enabled: true },
            run: { backend: 'console', seed: 11, choice: 'random' },
            workspaceTrusted: true,
          },
        },
      },
    },
  ]);
  await w.onConfig.fire({ affectsConfiguration: (s: string) => s === 'yagi.server' || s === 'yagi' });
  assert.equal(w.clients.length, 2, 'restarted');
  assert.equal(c.notifications.length, 1);
});

test('granting workspace trust restarts the server with workspaceTrusted = true', async () => {
  const { w } = await started(false);
  w.trusted = true;
  await w.onTrust.fire(undefined);
  assert.equal(w.clients.length, 2);
  assert.equal((w.clients[1].clientOptions.initializationOptions as { workspaceTrusted: boolean }).workspaceTrusted, true);
});

test('code-lens middleware rewrites the server lens commands', async () => {
  const { c } = await started();
  const mw = c.clientOptions.middleware as { provideCodeLenses: (d: unknown, t: unknown, next: unknown) => Promise<unknown[]> };
  const lenses = await mw.provideCodeLenses({}, {}, async () => [
    { range: {}, command: { title: '▶ Run program', command: 'yagi.run', arguments: [{ uri: programUri }] } },
    { range: {}, command: { title: '▶ Run', command: 'yagi.run', arguments: [{ uri: programUri, procedure: 'serve', parameters: ['$n'] }] } },
    { range: {}, command: { title: 'Evaluate', command: 'yagi.evaluate', arguments: [{ uri: programUri, expression: 'true' }] } },
    { range: {} },
  ]);
  assert.deepEqual(
    lenses.map((l) => (l as { command?: { command: string } }).command?.command),
    ['yagi.runProgram', 'yagi.runProcedure', 'yagi.evaluateFormula', undefined],
  );
  const resolve = (c.clientOptions.middleware as { resolveCodeLens: (l: unknown, t: unknown, next: unknown) => Promise<{ command: { command: string } }> }).resolveCodeLens;
  const resolved = await resolve({ range: {} }, {}, async () => ({
    range: {},
    command: { title: '▶ Run', command: 'yagi.run', arguments: [{ uri: programUri, procedure: 'park', parameters: [] }] },
  }));
  assert.equal(resolved.command.command, 'yagi.runProcedure', 'a lens resolved later is rewritten too');
});

test('Run Program: the request, the trace channel, the status bar, the state view refreshed', async () => {
  const { w, c } = await started();
  w.settings.global['run.seed'] = 5;
  w.answer = (m, p) => {
    if (m !== 'workspace/executeCommand') return null;
    if (p.command === 'yagi.run') return fakeRun(c, p);
    if (p.command === 'yagi.state') {
      return { state: 'initial', relations: [{ name: 'on', kind: 'fluent', arity: 1, tuples: [['<2>']] }] };
    }
    return null;
  };
  await w.commands.get('yagi.showState')!();
  assert.equal(w.panels.length, 1);
  assert.match(w.panels[0].html, /<td>&lt;2&gt;<\/td>/);
  assert.equal(w.panels[0].title, 'YAGI State: elevator.yagi');
  const result = await w.commands.get('yagi.runProgram')!();
  assert.deepEqual((result as { ok: boolean }).ok, true);
  const run = c.requests.find((r) => r.params.command === 'yagi.run')!;
  assert.equal(run.method, 'workspace/executeCommand');
  assert.deepEqual(run.params.arguments, [{ uri: programUri, backend: 'console', choice: 'random', seed: 5 }]);
  assert.equal(typeof run.params.workDoneToken, 'string');
  assert.equal(c.progress.size, 0, 'the progress handler is removed after the run');
  assert.deepEqual(w.channels.get('YAGI Run'), [
    '── run 7: program of elevator.yagi, backend console',
    '   1  up("5")',
    '        signal: elevator up 5',
    '  │ hello',
    '── run 7: ok, 3 steps',
  ]);
  assert.match(w.statusTexts.at(-1)!, /\$\(pass\) ok, 3 steps/);
  assert.equal(c.requests.filter((r) => r.params.command === 'yagi.state').length, 2, 'the open state view is refreshed');
  assert.equal(w.contexts['yagi.running'], false);
});

test('a failed run: an error message and the status bar says so', async () => {
  const { w, c } = await started();
  w.answer = (m, p) => (p.command === 'yagi.run' ? fakeRun(c, p, false) : null);
  await w.commands.get('yagi.runProgram')!({ uri: programUri });
  assert.match(w.errors.at(-1)!, /failed: no candidate/);
  assert.match(w.statusTexts.at(-1)!, /\$\(error\) failed: no candidate/);
  assert.equal(w.channels.get('YAGI Run')!.at(-1), '── run 7: failed: no candidate after 1 step');
});

test('Run Procedure… from the palette: quick pick from documentSymbol, then argument prompts', async () => {
  const { w, c } = await started();
  w.answer = (m, p) => (m === 'textDocument/documentSymbol' ? symbols : p.command === 'yagi.run' ? fakeRun(c, p) : null);
  let offered: string[] = [];
  w.quickPick = (items) => {
    offered = items.map((i) => i.label);
    return items[1];
  };
  w.inputs = ['"3"'];
  await w.commands.get('yagi.runProcedure')!();
  assert.deepEqual(offered, ['park', 'serve']);
  assert.deepEqual(c.requests[0], { method: 'textDocument/documentSymbol', params: { textDocument: { uri: programUri } } });
  assert.deepEqual(w.asked, ['Value of $n (1 of 1)']);
  const run = c.requests.find((r) => r.params.command === 'yagi.run')!;
  assert.deepEqual(run.params.arguments, [{ uri: programUri, backend: 'console', choice: 'random', procedure: 'serve', arguments: ['3'] }]);
});

test('a lens click on a procedure with parameters asks for them; cancelling runs nothing', async () => {
  const { w, c } = await started();
  w.answer = (m, p) => (p.command === 'yagi.run' ? fakeRun(c, p) : null);
  const lens = rewriteLensCommand({ title: '▶ Run', command: 'yagi.run', arguments: [{ uri: programUri, procedure: 'serve', parameters: ['$n'] }] });
  w.inputs = [];
  await w.commands.get(lens.command)!(...lens.arguments!);
  assert.deepEqual(w.asked, ['Value of $n (1 of 1)']);
  assert.equal(c.requests.length, 0, 'cancelled: no documentSymbol, no run');
  w.inputs = ['4'];
  await w.commands.get(lens.command)!(...lens.arguments!);
  assert.deepEqual(c.requests.map((r) => (r.params.arguments as Array<{ arguments?: string[] }>)[0].arguments), [['4']]);
});

test('untrusted workspace: runs are refused before anything is sent; evaluation still works', async () => {
  const { w, c } = await started(false);
  w.answer = (m, p) => (p.command === 'yagi.evaluate' ? { expression: 'true', kind: 'formula', value: true, state: 'initial' } : null);
  await w.commands.get('yagi.runProgram')!();
  await w.commands.get('yagi.runProcedure')!({ uri: programUri, procedure: 'park', parameters: [] });
  assert.equal(c.requests.length, 0);
  assert.equal(w.errors.length, 2);
  assert.match(w.errors[0], /untrusted workspace/);
  w.inputs = ['true'];
  await w.commands.get('yagi.evaluateFormula')!();
  assert.deepEqual(c.requests[0].params, { command: 'yagi.evaluate', arguments: [{ uri: programUri, expression: 'true' }] });
  assert.equal(w.infos.at(-1), 'true  ⇒  true (in the initial state)');
});

test('Stop during a run sends yagi.stop with the run id', async () => {
  const { w, c } = await started();
  let finish: (v: unknown) => void = () => {};
  w.answer = (m, p) => {
    if (p.command === 'yagi.run') {
      c.handlers.get('yagi/runStarted')!({ runId: 'r1', uri: programUri, backend: 'console' });
      return new Promise((r) => (finish = r));
    }
    if (p.command === 'yagi.stop') {
      finish({ runId: 'r1', ok: false, cancelled: true, steps: 2 });
      return { stopped: true };
    }
    return null;
  };
  const running = w.commands.get('yagi.runProgram')!();
  await new Promise((r) => setImmediate(r));
  assert.equal(w.contexts['yagi.running'], true);
  assert.equal(await w.commands.get('yagi.stopRun')!(), true);
  await running;
  assert.deepEqual(c.requests.at(-1)!.params, { command: 'yagi.stop', arguments: [{ runId: 'r1' }] });
  assert.match(w.statusTexts.at(-1)!, /cancelled, 2 steps/);
  assert.equal(w.channels.get('YAGI Run')!.at(-1), '── run r1: cancelled after 2 steps');
});
