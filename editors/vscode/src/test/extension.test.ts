// Activation of the extension with the `vscode` module and the language client mocked:
// command registration, `.y` language switching, server start, workspace trust.
import { strict as assert } from 'assert';
import * as fs from 'fs';
import * as os from 'os';
import * as path from 'path';
import { afterEach, test } from 'node:test';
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
  errors: string[];
  clients: Array<{ id: string; serverOptions: { run: { command: string; args: string[] } }; clientOptions: Record<string, unknown>; started: boolean }>;
  onOpen: Emitter;
  settings: { workspace: Record<string, unknown>; global: Record<string, unknown> };
  trusted: boolean;
  activeDoc?: FakeDoc;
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
    errors: [],
    clients: [],
    onOpen: new Emitter(),
    settings: { workspace: {}, global: {} },
    trusted,
  };
  const noEvent = () => ({ dispose() {} });
  const value = (k: string) => (k in w.settings.workspace ? w.settings.workspace[k] : w.settings.global[k]);
  w.vscode = {
    StatusBarAlignment: { Left: 1 },
    ThemeColor: class {
      constructor(public id: string) {}
    },
    window: {
      createOutputChannel: () => ({ appendLine() {}, show() {}, dispose() {} }),
      createStatusBarItem: () => ({ show() {}, hide() {}, dispose() {} }),
      // never resolves, like a message the user has not dismissed yet
      showErrorMessage: (m: string) => {
        w.errors.push(m);
        return new Promise(() => {});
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
      executeCommand: async () => undefined,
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
      onDidChangeConfiguration: noEvent,
      onDidGrantWorkspaceTrust: noEvent,
    },
  };
  return w;
}

const languageClientMock = (w: World) => ({
  TransportKind: { stdio: 0 },
  RevealOutputChannelOn: { Never: 4 },
  State: { Stopped: 1, Starting: 3, Running: 2 },
  LanguageClient: class {
    rec: World['clients'][number];
    constructor(id: string, _name: string, serverOptions: never, clientOptions: never) {
      this.rec = { id, serverOptions, clientOptions, started: false };
      w.clients.push(this.rec);
    }
    onDidChangeState() {
      return { dispose() {} };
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
  delete require.cache[extensionPath];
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
  assert.deepEqual([...w.commands.keys()].sort(), ['yagi.restartServer', 'yagi.showServerLog', 'yagi.toggleLanguage']);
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
