// Entry point of the YAGI extension: language detection for `.y`, the language client for
// yagi-lsp, and the commands that manage it. The decisions live in pure modules (detect,
// languageSwitch, serverPath, settings) that are unit-tested without VS Code.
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
import { resolveServerPath } from './serverPath';
import { initializationOptions, readSettings } from './settings';

let client: LanguageClient | undefined;
let outputChannel: vscode.OutputChannel | undefined;
let statusItem: vscode.StatusBarItem | undefined;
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

function setStatus(text: string, tooltip: string, error = false): void {
  if (!statusItem) return;
  statusItem.text = text;
  statusItem.tooltip = tooltip;
  statusItem.backgroundColor = error ? new vscode.ThemeColor('statusBarItem.errorBackground') : undefined;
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
    setStatus('$(error) YAGI', `Language server not started: ${resolved.message}`, true);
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
  const settings = readSettings((k, d) => vscode.workspace.getConfiguration('yagi').get(k, d));
  // The server's workspace index follows created, changed and deleted YAGI files.
  const yagiFiles = vscode.workspace.createFileSystemWatcher('**/*.{y,yagi}');
  context.subscriptions.push(yagiFiles);
  const clientOptions: LanguageClientOptions = {
    documentSelector: [
      { scheme: 'file', language: YAGI },
      { scheme: 'untitled', language: YAGI },
    ],
    initializationOptions: initializationOptions(settings),
    outputChannel,
    revealOutputChannelOn: RevealOutputChannelOn.Never,
    synchronize: { configurationSection: 'yagi', fileEvents: yagiFiles },
  };
  client = new LanguageClient('yagi', 'YAGI Language Server', serverOptions, clientOptions);
  context.subscriptions.push(
    client.onDidChangeState((e) => {
      if (e.newState === State.Running) setStatus('$(check) YAGI', `yagi-lsp running (${resolved.command})`);
      else if (e.newState === State.Starting) setStatus('$(sync~spin) YAGI', 'yagi-lsp starting');
      else setStatus('$(circle-slash) YAGI', 'yagi-lsp stopped', true);
    }),
  );
  setStatus('$(sync~spin) YAGI', 'yagi-lsp starting');
  try {
    await client.start();
  } catch (err) {
    setStatus('$(error) YAGI', `yagi-lsp failed to start: ${String(err)}`, true);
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
    }),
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
}
