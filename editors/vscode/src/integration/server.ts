// Starts the real yagi-lsp (the executable named by the YAGI_LSP environment variable; CTest
// passes the built one) and talks to it over stdio with vscode-jsonrpc, the JSON-RPC library
// under vscode-languageclient. initialize sends the extension's own initializationOptions.
import { ChildProcess, spawn } from 'child_process';
import * as fs from 'fs';
import * as path from 'path';
import { pathToFileURL } from 'url';
import { createMessageConnection, MessageConnection, StreamMessageReader, StreamMessageWriter } from 'vscode-jsonrpc/node';
import { initializationOptions, readSettings } from '../settings';

export const fixtureDir = path.resolve(__dirname, '..', '..', 'test-fixtures', 'lsp');
export const defaultSettings = readSettings(<T>(_k: string, d: T) => d);

export function serverPath(): string {
  const p = process.env.YAGI_LSP;
  if (!p) throw new Error('set YAGI_LSP to the yagi-lsp executable (CTest does: editors.vscode.lsp*)');
  if (!fs.existsSync(p)) throw new Error(`YAGI_LSP=${p} does not exist`);
  return p;
}

export interface Notification {
  method: string;
  params: unknown;
}

export class Server {
  readonly proc: ChildProcess;
  readonly conn: MessageConnection;
  readonly notifications: Notification[] = [];
  readonly stderr: string[] = [];
  private waiters: Array<() => void> = [];

  constructor() {
    this.proc = spawn(serverPath(), [], { stdio: ['pipe', 'pipe', 'pipe'] });
    this.proc.stderr!.on('data', (d: Buffer) => this.stderr.push(d.toString()));
    this.conn = createMessageConnection(new StreamMessageReader(this.proc.stdout!), new StreamMessageWriter(this.proc.stdin!));
    this.conn.onNotification((method: string, params: unknown) => {
      this.notifications.push({ method, params });
      for (const w of this.waiters.splice(0)) w();
    });
    // $/progress for a token nobody subscribed to (with conn.onProgress) is recorded too
    this.conn.onUnhandledProgress((params) => {
      this.notifications.push({ method: '$/progress', params });
      for (const w of this.waiters.splice(0)) w();
    });
    this.conn.listen();
  }

  async initialize(trusted = true): Promise<{ capabilities: Record<string, unknown> }> {
    const r = await this.conn.sendRequest<{ capabilities: Record<string, unknown> }>('initialize', {
      processId: process.pid,
      rootUri: null,
      capabilities: { window: { workDoneProgress: true }, textDocument: { hover: { contentFormat: ['markdown', 'plaintext'] } } },
      initializationOptions: initializationOptions(defaultSettings, trusted),
    });
    await this.conn.sendNotification('initialized', {});
    return r;
  }

  /** Opens a fixture (its text, as the editor would) and returns its URI. */
  async open(file: string): Promise<{ uri: string; text: string }> {
    const p = path.join(fixtureDir, file);
    const uri = pathToFileURL(p).toString();
    const text = fs.readFileSync(p, 'utf8');
    await this.conn.sendNotification('textDocument/didOpen', { textDocument: { uri, languageId: 'yagi', version: 1, text } });
    return { uri, text };
  }

  /** The first notification (received so far or within `ms`) matching `pred`. */
  async waitFor<P>(method: string, pred: (p: P) => boolean = () => true, ms = 15000): Promise<P> {
    const deadline = Date.now() + ms;
    for (;;) {
      const hit = this.notifications.find((n) => n.method === method && pred(n.params as P));
      if (hit) return hit.params as P;
      const left = deadline - Date.now();
      if (left <= 0) throw new Error(`no ${method} notification within ${ms} ms; stderr: ${this.stderr.join('')}`);
      await new Promise<void>((resolve) => {
        const t = setTimeout(resolve, left);
        this.waiters.push(() => {
          clearTimeout(t);
          resolve();
        });
      });
    }
  }

  async executeCommand<R>(command: string, arg: unknown, workDoneToken?: string): Promise<R> {
    return this.conn.sendRequest<R>('workspace/executeCommand', { command, arguments: [arg], workDoneToken });
  }

  async close(): Promise<number | null> {
    try {
      await this.conn.sendRequest('shutdown');
      await this.conn.sendNotification('exit');
    } catch {
      // already gone
    }
    const code = await new Promise<number | null>((resolve) => {
      if (this.proc.exitCode !== null) resolve(this.proc.exitCode);
      else {
        const t = setTimeout(() => this.proc.kill(), 5000);
        this.proc.on('exit', (c) => {
          clearTimeout(t);
          resolve(c);
        });
      }
    });
    this.conn.dispose();
    return code;
  }
}

/** The zero-based position of the `nth` occurrence of `word` in `text`. */
export function positionOf(text: string, word: string, nth = 0): { line: number; character: number } {
  let at = -1;
  for (let i = 0; i <= nth; i++) {
    at = text.indexOf(word, at + 1);
    if (at < 0) throw new Error(`"${word}" #${nth} not found`);
  }
  const before = text.slice(0, at).split('\n');
  return { line: before.length - 1, character: before[before.length - 1].length };
}
