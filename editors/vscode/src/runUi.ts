// The run UI: Run Program, Run Procedure…, Stop, Evaluate Formula…, Show State; the
// "YAGI Run" output channel fed by the server's run notifications; the State view (a
// webview with one table per relation). It talks to yagi-lsp through `workspace/executeCommand`
// with the argument objects of the contract (docs/lsp.md, "Commands"). Code lenses reach
// these same commands (see lenses.ts). The formatting is in the pure modules runFormat.ts,
// stateHtml.ts and lenses.ts.
import * as vscode from 'vscode';
import { WorkDoneProgress } from 'vscode-languageclient/node';
import { EvaluateTarget, procedureItems, promptArguments, RunTarget, SymbolLike } from './lenses';
import {
  EvaluateResult,
  RunFinished,
  RunOutput,
  RunResult,
  RunStarted,
  RunTrace,
  SERVER_COMMANDS,
  StateResult,
  UI_COMMANDS,
} from './protocol';
import {
  formatEvaluation,
  formatFinished,
  formatOutput,
  formatStarted,
  formatTrace,
  outcomeSummary,
  runArguments,
  trustGate,
} from './runFormat';
import { YagiSettings } from './settings';
import { renderStateHtml } from './stateHtml';
import { YAGI } from './languageSwitch';

/** The parts of the LanguageClient the run UI uses. */
export interface RunClient {
  sendRequest<R>(method: string, params: unknown, token?: vscode.CancellationToken): Promise<R>;
  // eslint-disable-next-line @typescript-eslint/no-explicit-any
  onNotification(method: string, handler: (params: any) => void): vscode.Disposable;
  // eslint-disable-next-line @typescript-eslint/no-explicit-any
  onProgress(type: typeof WorkDoneProgress.type, token: string | number, handler: (value: any) => void): vscode.Disposable;
}

/** The run UI's view of a LanguageClient. */
export function runClientOf(c: {
  sendRequest(method: string, params: unknown, token?: vscode.CancellationToken): Promise<unknown>;
  // eslint-disable-next-line @typescript-eslint/no-explicit-any
  onNotification(method: string, handler: (params: any) => void): vscode.Disposable;
  // eslint-disable-next-line @typescript-eslint/no-explicit-any
  onProgress(type: typeof WorkDoneProgress.type, token: string | number, handler: (value: any) => void): vscode.Disposable;
}): RunClient {
  return {
    sendRequest: <R>(m: string, p: unknown, t?: vscode.CancellationToken) => c.sendRequest(m, p, t) as Promise<R>,
    onNotification: (m, h) => c.onNotification(m, h),
    onProgress: (type, token, h) => c.onProgress(type, token, h),
  };
}

export interface RunUiDeps {
  client: () => RunClient | undefined;
  settings: () => YagiSettings;
  /** Called when the running flag or the last run's outcome changed. */
  changed: () => void;
}

const REQUEST_CANCELLED = -32800;
let tokenCounter = 0;

export class RunUi implements vscode.Disposable {
  readonly channel: vscode.OutputChannel;
  lastRun: RunResult | undefined;
  running = false;
  private runId: number | string | undefined;
  private printedFinish = new Set<string>();
  private panel: vscode.WebviewPanel | undefined;
  private panelUri: string | undefined;
  private clientSubscriptions: vscode.Disposable[] = [];

  constructor(private readonly deps: RunUiDeps) {
    this.channel = vscode.window.createOutputChannel('YAGI Run');
  }

  register(): vscode.Disposable[] {
    return [
      vscode.commands.registerCommand(UI_COMMANDS.runProgram, (t?: RunTarget) => this.run(t, false)),
      vscode.commands.registerCommand(UI_COMMANDS.runProcedure, (t?: RunTarget) => this.run(t, true)),
      vscode.commands.registerCommand(UI_COMMANDS.stop, () => this.stop()),
      vscode.commands.registerCommand(UI_COMMANDS.evaluate, (t?: EvaluateTarget) => this.evaluate(t)),
      vscode.commands.registerCommand(UI_COMMANDS.showState, (t?: { uri?: string }) => this.showState(t?.uri)),
      this,
    ];
  }

  /** Subscribes to a (new) client's run notifications. */
  attach(client: RunClient): void {
    for (const d of this.clientSubscriptions) d.dispose();
    this.clientSubscriptions = [
      client.onNotification('yagi/runStarted', (n: RunStarted) => {
        this.runId = n.runId;
        this.channel.appendLine(formatStarted(n));
      }),
      client.onNotification('yagi/runTrace', (n: RunTrace) => {
        for (const l of formatTrace(n)) this.channel.appendLine(l);
      }),
      client.onNotification('yagi/runOutput', (n: RunOutput) => {
        for (const l of formatOutput(n)) this.channel.appendLine(l);
      }),
      client.onNotification('yagi/runFinished', (n: RunFinished) => {
        this.printedFinish.add(String(n.runId));
        for (const l of formatFinished(n)) this.channel.appendLine(l);
      }),
    ];
  }

  dispose(): void {
    for (const d of this.clientSubscriptions) d.dispose();
    this.panel?.dispose();
    this.channel.dispose();
  }

  private readyClient(): RunClient | undefined {
    const c = this.deps.client();
    if (!c) void vscode.window.showErrorMessage('YAGI: the language server is not running (YAGI: Restart Server).');
    return c;
  }

  /** The target document: the lens's uri, else the active YAGI editor's. */
  private documentUri(uri: string | undefined): string | undefined {
    if (uri) return uri;
    const doc = vscode.window.activeTextEditor?.document;
    if (doc && doc.languageId === YAGI) return doc.uri.toString();
    void vscode.window.showErrorMessage('YAGI: open a YAGI file first.');
    return undefined;
  }

  private async pickProcedure(client: RunClient, uri: string): Promise<RunTarget | undefined> {
    const symbols = await client.sendRequest<SymbolLike[] | null>('textDocument/documentSymbol', {
      textDocument: { uri },
    });
    const items = procedureItems(symbols);
    if (items.length === 0) {
      void vscode.window.showInformationMessage('YAGI: this file declares no procedure.');
      return undefined;
    }
    const picked = await vscode.window.showQuickPick(items, { placeHolder: 'Procedure to run' });
    return picked ? { uri, procedure: picked.procedure, parameters: picked.parameters } : undefined;
  }

  async run(target: RunTarget | undefined, procedure: boolean): Promise<RunResult | undefined> {
    const refused = trustGate(vscode.workspace.isTrusted);
    if (refused) {
      void vscode.window.showErrorMessage(refused);
      return undefined;
    }
    if (this.running) {
      void vscode.window.showWarningMessage('YAGI: a run is going on; stop it first (YAGI: Stop).');
      return undefined;
    }
    const client = this.readyClient();
    if (!client) return undefined;
    const uri = this.documentUri(target?.uri);
    if (!uri) return undefined;
    let t: RunTarget = { ...target, uri };
    if (procedure && !t.procedure) {
      const picked = await this.pickProcedure(client, uri);
      if (!picked) return undefined;
      t = picked;
    }
    let call: { procedure: string; arguments: string[] } | undefined;
    if (t.procedure) {
      const values = await promptArguments(t.procedure, t.parameters ?? [], (p) =>
        vscode.window.showInputBox({ title: p.title, prompt: p.prompt, ignoreFocusOut: true }),
      );
      if (!values) return undefined;
      call = { procedure: t.procedure, arguments: values };
    }
    return this.execute(client, runArguments(uri, this.deps.settings(), call), t.procedure);
  }

  private async execute(
    client: RunClient,
    args: ReturnType<typeof runArguments>,
    procedure: string | undefined,
  ): Promise<RunResult | undefined> {
    this.running = true;
    this.runId = undefined;
    this.deps.changed();
    void vscode.commands.executeCommand('setContext', 'yagi.running', true);
    this.channel.show(true);
    const title = procedure ? `YAGI: running ${procedure}` : 'YAGI: running the program';
    let result: RunResult | undefined;
    try {
      result = await vscode.window.withProgress(
        { location: vscode.ProgressLocation.Notification, title, cancellable: true },
        async (progress, token) => {
          const workDoneToken = `yagi-run-${++tokenCounter}`;
          const sub = client.onProgress(
            WorkDoneProgress.type,
            workDoneToken,
            (v: { kind: string; message?: string }) => {
              if (v.kind !== 'end' && v.message) progress.report({ message: v.message });
            },
          );
          try {
            return await client.sendRequest<RunResult>(
              'workspace/executeCommand',
              { command: SERVER_COMMANDS.run, arguments: [args], workDoneToken },
              token,
            );
          } catch (err) {
            const e = err as { code?: number; message?: string };
            if (e.code === REQUEST_CANCELLED || token.isCancellationRequested) {
              return { runId: this.runId ?? '?', ok: false, cancelled: true, steps: 0 };
            }
            const message = e.message ?? String(err);
            this.channel.appendLine(`── run refused: ${message}`);
            void vscode.window.showErrorMessage(`YAGI: ${message}`);
            return undefined;
          } finally {
            sub.dispose();
          }
        },
      );
    } finally {
      this.running = false;
      void vscode.commands.executeCommand('setContext', 'yagi.running', false);
    }
    if (result) {
      this.lastRun = result;
      if (!this.printedFinish.has(String(result.runId))) {
        for (const l of formatFinished(result)) this.channel.appendLine(l);
      }
      if (!result.ok && !result.cancelled) {
        void vscode.window
          .showErrorMessage(`YAGI run ${outcomeSummary(result).text}`, 'Show Output')
          .then((c) => c && this.channel.show(true));
      }
      if (this.panel && this.panelUri === args.uri) await this.showState(args.uri, false);
    }
    this.deps.changed();
    return result;
  }

  async stop(): Promise<boolean> {
    const client = this.deps.client();
    if (!client || !this.running) {
      void vscode.window.showInformationMessage('YAGI: no run is going on.');
      return false;
    }
    const arg = this.runId === undefined ? {} : { runId: this.runId };
    const r = await client.sendRequest<{ stopped: boolean }>('workspace/executeCommand', {
      command: SERVER_COMMANDS.stop,
      arguments: [arg],
    });
    return r?.stopped === true;
  }

  async evaluate(target: EvaluateTarget | undefined): Promise<EvaluateResult | undefined> {
    const client = this.readyClient();
    if (!client) return undefined;
    const uri = this.documentUri(target?.uri);
    if (!uri) return undefined;
    const expression =
      target?.expression ??
      (await vscode.window.showInputBox({
        title: 'YAGI: Evaluate Formula',
        prompt: 'A formula (exists <$x> in at such …), a set expression (at + {<"a">}) or a value',
        ignoreFocusOut: true,
      }));
    if (expression === undefined || expression.trim() === '') return undefined;
    try {
      const r = await client.sendRequest<EvaluateResult>('workspace/executeCommand', {
        command: SERVER_COMMANDS.evaluate,
        arguments: [{ uri, expression }],
      });
      const lines = formatEvaluation(r);
      for (const l of lines) this.channel.appendLine(l);
      void vscode.window.showInformationMessage(lines[0]);
      return r;
    } catch (err) {
      void vscode.window.showErrorMessage(`YAGI: ${(err as Error).message ?? String(err)}`);
      return undefined;
    }
  }

  /** Opens (or refreshes) the State view of `uri`. */
  async showState(uri: string | undefined, reveal = true): Promise<StateResult | undefined> {
    const client = this.readyClient();
    if (!client) return undefined;
    const target = this.documentUri(uri ?? (reveal ? undefined : this.panelUri));
    if (!target) return undefined;
    let state: StateResult;
    try {
      state = await client.sendRequest<StateResult>('workspace/executeCommand', {
        command: SERVER_COMMANDS.state,
        arguments: [{ uri: target }],
      });
    } catch (err) {
      void vscode.window.showErrorMessage(`YAGI: ${(err as Error).message ?? String(err)}`);
      return undefined;
    }
    if (!this.panel) {
      this.panel = vscode.window.createWebviewPanel('yagi.state', 'YAGI State', vscode.ViewColumn.Beside, {
        enableScripts: false,
      });
      this.panel.onDidDispose(() => {
        this.panel = undefined;
        this.panelUri = undefined;
      });
    } else if (reveal) {
      this.panel.reveal(undefined, true);
    }
    this.panelUri = target;
    const name = decodeURIComponent(target.slice(target.lastIndexOf('/') + 1));
    this.panel.title = `YAGI State: ${name}`;
    this.panel.webview.html = renderStateHtml(state, { title: name, cspSource: this.panel.webview.cspSource });
    return state;
  }
}
