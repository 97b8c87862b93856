// Just enough of the `vscode` module for runUi.ts to run under plain Node against the real
// server: output channels, messages, input boxes, progress, a webview panel, trust.
// eslint-disable-next-line @typescript-eslint/no-require-imports
const Module = require('module');

export interface FakeVscode {
  channels: Map<string, string[]>;
  messages: string[];
  inputs: string[];
  panelHtml: string;
  trusted: boolean;
}

/** Installs the fake for every later `require('vscode')`; returns its recorder. */
export function installFakeVscode(): FakeVscode {
  const f: FakeVscode = { channels: new Map(), messages: [], inputs: [], panelHtml: '', trusted: true };
  const never = () => new Promise(() => {});
  const api = {
    ProgressLocation: { Notification: 15 },
    ViewColumn: { Beside: -2 },
    window: {
      createOutputChannel: (name: string) => {
        const lines: string[] = [];
        f.channels.set(name, lines);
        return { appendLine: (l: string) => lines.push(l), show() {}, dispose() {} };
      },
      showErrorMessage: (m: string) => (f.messages.push(`error: ${m}`), never()),
      showWarningMessage: (m: string) => (f.messages.push(`warning: ${m}`), never()),
      showInformationMessage: (m: string) => (f.messages.push(`info: ${m}`), never()),
      showInputBox: async () => f.inputs.shift(),
      showQuickPick: async () => undefined,
      withProgress: async (_o: unknown, task: (p: unknown, t: unknown) => Promise<unknown>) =>
        task({ report() {} }, { isCancellationRequested: false, onCancellationRequested: () => ({ dispose() {} }) }),
      createWebviewPanel: () => ({
        webview: {
          cspSource: 'vscode-webview:',
          set html(h: string) {
            f.panelHtml = h;
          },
        },
        title: '',
        reveal() {},
        onDidDispose: () => ({ dispose() {} }),
        dispose() {},
      }),
      activeTextEditor: undefined,
    },
    commands: { registerCommand: () => ({ dispose() {} }), executeCommand: async () => undefined },
    workspace: {
      get isTrusted() {
        return f.trusted;
      },
    },
  };
  // runUi.ts takes only WorkDoneProgress from the client library (the real one needs VS Code)
  // eslint-disable-next-line @typescript-eslint/no-require-imports
  const { WorkDoneProgress } = require('vscode-languageserver-protocol');
  const originalLoad = Module._load;
  Module._load = function (request: string, ...rest: unknown[]) {
    if (request === 'vscode') return api;
    if (request === 'vscode-languageclient/node') return { WorkDoneProgress };
    return originalLoad.call(this, request, ...rest);
  };
  return f;
}
