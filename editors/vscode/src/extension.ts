// Entry point of the YAGI extension: language detection for `.y`, the language client for
// yagi-lsp, the commands that manage it, and the run UI (runUi.ts). The decisions live in pure
// modules (detect, languageSwitch, serverPath, settings, lenses, runFormat, stateHtml) that are
// unit-tested without VS Code.
import * as fs from 'fs';
import * as os from 'os';
import * as vscode from 'vscode';
import {
  LanguageClient,
  LanguageClientOptions,
  RevealOutputChannelOn,
  ServerOptions,
  State,
  TransportKind,
} from 'vscode-languageclient/node';
import { autoLanguageFor, toggledLanguage, YAGI } from './languageSwitch';
import { LensCommand, rewriteLensCommand } from './lenses';
import { ServerState, statusBarText } from './runFormat';
import { RunClient, runClientOf, RunUi } from './runUi';
import { resolveServerPath } from './serverPath';
import {
  configurationChange,
  initializationOptions,
  readSettings,
  SERVER_SETTING_SECTIONS,
  YagiSettings,
} from './settings';

let client: LanguageClient | undefined;
let runClient: RunClient | undefined;
let outputChannel: vscode.OutputChannel | undefined;
let statusItem: vscode.StatusBarItem | undefined;
let runUi: RunUi | undefined;
let serverState: ServerState = 'stopped';
let serverTooltip = '';
/** Set once the server was started (or tried): from then on setting changes restart it. */
let startAttempted = false;
/** Documents whose language the user chose with yagi.toggleLanguage: never switched again. */
const switchedByUser = new Set<string>();

function isExecutable(p: string): boolean {
  try {
    const st = fs.statSync(p);
    if (!st.isFile()) return false;
    if (process.platform === 'win32') return true;
    fs.accessSync(p, fs.constants.X_OK);
    return true;
  } catch {
    return false;
  }
}

/** The server path setting; in an untrusted workspace only the user's (global) value counts. */
function configuredServer(): { path: string; args: string[] } {
  const cfg = vscode.workspace.getConfiguration('yagi');
  if (vscode.workspace.isTrusted) {
    return { path: cfg.get<string>('server.path', ''), args: cfg.get<string[]>('server.args', []) };
  }
  return {
    path: cfg.inspect<string>('server.path')?.globalValue ?? '',
    args: cfg.inspect<string[]>('server.args')?.globalValue ?? [],
  };
}

const currentSettings = (): YagiSettings =>
  readSettings((k, d) => vscode.workspace.getConfiguration('yagi').get(k, d));

/** The status bar item: the server's state and the last run's outcome. */
function renderStatus(): void {
  if (!statusItem) return;
  statusItem.text = statusBarText(serverState, runUi?.lastRun, runUi?.running);
  const last = runUi?.lastRun;
  const run = last ? `\nLast run: ${last.cancelled ? 'cancelled' : last.ok ? 'ok' : `failed: ${last.failure?.message ?? ''}`}, ${last.steps} steps` : '';
  statusItem.tooltip = serverTooltip + run;
  statusItem.backgroundColor =
    serverState === 'error' || serverState === 'stopped'
      ? new vscode.ThemeColor('statusBarItem.errorBackground')
      : undefined;
}

function setStatus(state: ServerState, tooltip: string): void {
  serverState = state;
  serverTooltip = tooltip;
  renderStatus();
}

async function startClient(context: vscode.ExtensionContext): Promise<void> {
  const server = configuredServer();
  const resolved = resolveServerPath({
    configured: server.path,
    workspaceFolders: (vscode.workspace.workspaceFolders ?? []).map((f) => f.uri.fsPath),
    pathEnv: process.env.PATH ?? '',
    pathExt: process.env.PATHEXT,
    home: os.homedir(),
    platform: process.platform,
    isExecutable,
  });
  if (!resolved.ok) {
    outputChannel?.appendLine(resolved.message);
    setStatus('error', `Language server not started: ${resolved.message}`);
    // not awaited: activation must not wait for the user to dismiss the message
    void vscode.window.showErrorMessage(resolved.message, 'Open Settings', 'Show Log').then((choice) => {
      if (choice === 'Open Settings') {
        void vscode.commands.executeCommand('workbench.action.openSettings', 'yagi.server.path');
      } else if (choice === 'Show Log') {
        outputChannel?.show(true);
      }
    });
    return;
  }

  const run = { command: resolved.command, args: server.args, transport: TransportKind.stdio };
  const serverOptions: ServerOptions = { run, debug: run };
  const settings = currentSettings();
  // The server's workspace index follows created, changed and deleted YAGI files.
  const yagiFiles = vscode.workspace.createFileSystemWatcher('**/*.{y,yagi}');
  context.subscriptions.push(yagiFiles);
  const clientOptions: LanguageClientOptions = {
    documentSelector: [
      { scheme: 'file', language: YAGI },
      { scheme: 'untitled', language: YAGI },
    ],
    initializationOptions: initializationOptions(settings, vscode.workspace.isTrusted),
    outputChannel,
    revealOutputChannelOn: RevealOutputChannelOn.Never,
    synchronize: { fileEvents: yagiFiles },
    middleware: {
      // The server's lenses name its own commands (yagi.run / yagi.evaluate); a click goes
      // through the extension's commands instead, the same path as the command palette.
      provideCodeLenses: async (document, token, next) => {
        const lenses = await next(document, token);
        for (const lens of lenses ?? []) {
          if (lens.command) lens.command = rewriteLensCommand(lens.command as LensCommand) as vscode.Command;
        }
        return lenses;
      },
      resolveCodeLens: async (lens, token, next) => {
        const resolved = await next(lens, token);
        if (resolved?.command) resolved.command = rewriteLensCommand(resolved.command as LensCommand) as vscode.Command;
        return resolved;
      },
    },
  };
  client = new LanguageClient('yagi', 'YAGI Language Server', serverOptions, clientOptions);
  context.subscriptions.push(
    client.onDidChangeState((e) => {
      if (e.newState === State.Running) setStatus('running', `yagi-lsp running (${resolved.command})`);
      else if (e.newState === State.Starting) setStatus('starting', 'yagi-lsp starting');
      else setStatus('stopped', 'yagi-lsp stopped');
    }),
  );
  runClient = runClientOf(client);
  runUi?.attach(runClient);
  setStatus('starting', 'yagi-lsp starting');
  try {
    await client.start();
  } catch (err) {
    setStatus('error', `yagi-lsp failed to start: ${String(err)}`);
    outputChannel?.appendLine(`yagi-lsp failed to start: ${String(err)}`);
  }
}

async function stopClient(): Promise<void> {
  const c = client;
  client = undefined;
  if (c) {
    try {
      await c.stop();
    } catch {
      // already dead: nothing to stop
    }
    await c.dispose();
  }
}

const hasYagiDocument = (): boolean => vscode.workspace.textDocuments.some((d) => d.languageId === YAGI);

/** Starts the server the first time a YAGI document is open. */
async function ensureStarted(context: vscode.ExtensionContext): Promise<void> {
  if (startAttempted || !hasYagiDocument()) return;
  startAttempted = true;
  await startClient(context);
}

async function restartClient(context: vscode.ExtensionContext): Promise<void> {
  await stopClient();
  startAttempted = true;
  await startClient(context);
}

async function applyAutoLanguage(doc: vscode.TextDocument): Promise<void> {
  if (doc.uri.scheme !== 'file' && doc.uri.scheme !== 'untitled') return;
  if (switchedByUser.has(doc.uri.toString())) return;
  const target = autoLanguageFor(doc.fileName, doc.languageId, doc.getText());
  if (target !== undefined) await vscode.languages.setTextDocumentLanguage(doc, target);
}

export async function activate(context: vscode.ExtensionContext): Promise<void> {
  outputChannel = vscode.window.createOutputChannel('YAGI Language Server');
  statusItem = vscode.window.createStatusBarItem(vscode.StatusBarAlignment.Left, 10);
  statusItem.name = 'YAGI';
  statusItem.command = 'yagi.showServerLog';
  context.subscriptions.push(outputChannel, statusItem);
  runUi = new RunUi({ client: () => (client ? runClient : undefined), settings: currentSettings, changed: renderStatus });
  context.subscriptions.push(...runUi.register());

  const updateStatusVisibility = (): void => {
    if (vscode.window.activeTextEditor?.document.languageId === YAGI) statusItem?.show();
    else statusItem?.hide();
  };

  context.subscriptions.push(
    vscode.commands.registerCommand('yagi.toggleLanguage', async () => {
      const editor = vscode.window.activeTextEditor;
      if (!editor) return;
      const target = toggledLanguage(editor.document.languageId, await vscode.languages.getLanguages());
      switchedByUser.add(editor.document.uri.toString());
      await vscode.languages.setTextDocumentLanguage(editor.document, target);
    }),
    vscode.commands.registerCommand('yagi.restartServer', () => restartClient(context)),
    vscode.commands.registerCommand('yagi.showServerLog', () => outputChannel?.show(true)),
    vscode.workspace.onDidOpenTextDocument(async (doc) => {
      await applyAutoLanguage(doc);
      updateStatusVisibility();
      if (doc.languageId === YAGI) await ensureStarted(context);
    }),
    vscode.window.onDidChangeActiveTextEditor(updateStatusVisibility),
    vscode.workspace.onDidChangeConfiguration(async (e) => {
      if (startAttempted && e.affectsConfiguration('yagi.server')) await restartClient(context);
      else if (client && SERVER_SETTING_SECTIONS.some((s) => e.affectsConfiguration(s))) {
        await client.sendNotification(
          'workspace/didChangeConfiguration',
          configurationChange(currentSettings(), vscode.workspace.isTrusted),
        );
      }
    }),
    // restart: the workspace's server path/arguments now count, and the server learns
    // workspaceTrusted = true from its initialization options
    vscode.workspace.onDidGrantWorkspaceTrust(async () => {
      if (startAttempted) await restartClient(context);
    }),
    { dispose: () => void stopClient() },
  );

  for (const doc of [...vscode.workspace.textDocuments]) await applyAutoLanguage(doc);
  updateStatusVisibility();
  await ensureStarted(context);
}

export async function deactivate(): Promise<void> {
  await stopClient();
  startAttempted = false;
  runUi = undefined;
}
