// Code lenses and procedure runs, pure parts: rewriting the server's lens commands onto the
// extension's UI commands, the quick-pick items of "Run Procedure…" from documentSymbol, and
// asking for procedure arguments.
import { SERVER_COMMANDS, UI_COMMANDS } from './protocol';

export interface LensCommand {
  title: string;
  command: string;
  arguments?: unknown[];
  tooltip?: string;
}

/** The argument of the UI run commands (what a lens or the palette passes). */
export interface RunTarget {
  uri?: string;
  procedure?: string;
  parameters?: string[];
}

export interface EvaluateTarget {
  uri?: string;
  expression?: string;
}

/**
 * The server's lens command mapped onto the extension's command: `yagi.run` without a
 * procedure → Run Program, with one → Run Procedure (which asks for `parameters`),
 * `yagi.evaluate` → Evaluate Formula. The argument object is passed on unchanged; other
 * commands are returned as they are.
 */
export function rewriteLensCommand(c: LensCommand): LensCommand {
  const arg = (c.arguments?.[0] ?? {}) as Record<string, unknown>;
  if (c.command === SERVER_COMMANDS.run) {
    const command = typeof arg.procedure === 'string' ? UI_COMMANDS.runProcedure : UI_COMMANDS.runProgram;
    return { ...c, command, arguments: [arg] };
  }
  if (c.command === SERVER_COMMANDS.evaluate) return { ...c, command: UI_COMMANDS.evaluate, arguments: [arg] };
  return c;
}

/** LSP DocumentSymbol, the parts used here. */
export interface SymbolLike {
  name: string;
  detail?: string;
  kind: number;
  children?: SymbolLike[];
  selectionRange?: { start: { line: number; character: number } };
}

export interface ProcedureItem {
  label: string;
  description: string;
  procedure: string;
  parameters: string[];
  line?: number;
}

/** One quick-pick item per procedure (symbols with detail "proc"), parameters listed. */
export function procedureItems(symbols: readonly SymbolLike[] | null | undefined): ProcedureItem[] {
  const out: ProcedureItem[] = [];
  for (const s of symbols ?? []) {
    if (s.detail !== 'proc') continue;
    const parameters = (s.children ?? []).filter((c) => c.name.startsWith('$')).map((c) => c.name);
    out.push({
      label: s.name,
      description: `(${parameters.join(', ')})`,
      procedure: s.name,
      parameters,
      line: s.selectionRange?.start.line,
    });
  }
  return out;
}

/**
 * An entered argument value: surrounding white space is dropped, and one pair of double
 * quotes around it too (`"a"` and `a` both mean the string a).
 */
export function argumentValue(input: string): string {
  const t = input.trim();
  return t.length >= 2 && t.startsWith('"') && t.endsWith('"') ? t.slice(1, -1) : t;
}

/**
 * Asks for a value of every parameter in order; undefined when the user cancels one (`ask`
 * answering undefined).
 */
export async function promptArguments(
  procedure: string,
  parameters: readonly string[],
  ask: (prompt: { title: string; prompt: string; index: number }) => PromiseLike<string | undefined>,
): Promise<string[] | undefined> {
  const values: string[] = [];
  for (let i = 0; i < parameters.length; i++) {
    const answer = await ask({
      title: `${procedure}(${parameters.join(', ')})`,
      prompt: `Value of ${parameters[i]} (${i + 1} of ${parameters.length})`,
      index: i,
    });
    if (answer === undefined) return undefined;
    values.push(argumentValue(answer));
  }
  return values;
}
