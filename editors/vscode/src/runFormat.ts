// Pure helpers of the run UI: the request arguments of a run, the lines of the "YAGI Run"
// output channel (from the server's run notifications), the status bar text, the evaluation
// result and the workspace-trust gate.
import type {
  EvaluateResult,
  Location,
  RunArguments,
  RunFailure,
  RunOutput,
  RunResult,
  RunStarted,
  RunTrace,
} from './protocol';
import type { YagiSettings } from './settings';

/** The `yagi.run` argument object for a run of the program or of one procedure. */
export function runArguments(
  uri: string,
  settings: YagiSettings,
  call?: { procedure: string; arguments: string[] },
): RunArguments {
  const a: RunArguments = { uri, backend: settings.runBackend, choice: settings.runChoiceMode };
  if (settings.runSeed !== null) a.seed = settings.runSeed;
  if (call) {
    a.procedure = call.procedure;
    a.arguments = call.arguments;
  }
  return a;
}

/** The message shown instead of running in an untrusted workspace, or undefined when trusted. */
export function trustGate(trusted: boolean): string | undefined {
  return trusted
    ? undefined
    : 'YAGI: running programs is disabled in an untrusted workspace (a run executes actions, signals and backends). Trust the workspace to run.';
}

function fileOf(uri: string): string {
  const i = uri.lastIndexOf('/');
  return decodeURIComponent(i >= 0 ? uri.slice(i + 1) : uri);
}

export function formatLocation(l: Location | null | undefined): string {
  if (!l) return '';
  return `${fileOf(l.uri)}:${l.range.start.line + 1}:${l.range.start.character + 1}`;
}

/** `name("a", "b")`: a call with its argument values quoted like YAGI strings. */
export function formatCall(name: string, args: readonly string[]): string {
  return `${name}(${args.map((a) => JSON.stringify(a)).join(', ')})`;
}

export function formatStarted(n: RunStarted): string {
  const what = n.procedure ? `procedure ${n.procedure}` : 'program';
  return `── run ${n.runId}: ${what} of ${fileOf(n.uri)}, backend ${n.backend}`;
}

/** One step: `  3  go("a", "b")`, then its signal and bindings on indented lines. */
export function formatTrace(n: RunTrace): string[] {
  const lines = [`${String(n.step).padStart(4)}  ${formatCall(n.action, n.arguments ?? [])}`];
  if (n.signal !== undefined && n.signal !== null) lines.push(`        signal: ${n.signal}`);
  const b = Object.entries(n.bindings ?? {});
  if (b.length > 0) lines.push(`        bindings: ${b.map(([k, v]) => `${k} = ${JSON.stringify(v)}`).join(', ')}`);
  return lines;
}

/** Output of the program (print statements, the console backend): line by line, marked. */
export function formatOutput(n: RunOutput): string[] {
  const text = n.text.endsWith('\n') ? n.text.slice(0, -1) : n.text;
  return text.split('\n').map((l) => `  │ ${l}`);
}

function steps(n: number): string {
  return n === 1 ? '1 step' : `${n} steps`;
}

export function formatFailure(f: RunFailure): string[] {
  const where = formatLocation(f.location);
  const lines = [`failed: ${f.message}${where ? ` (${where})` : ''}`];
  for (const s of f.stack ?? []) {
    const at = formatLocation(s.location);
    lines.push(`    in ${s.description}${at ? ` at ${at}` : ''}`);
  }
  return lines;
}

/** The last line(s) of a run in the output channel. */
export function formatFinished(r: Pick<RunResult, 'runId' | 'ok' | 'cancelled' | 'steps' | 'failure'>): string[] {
  if (r.cancelled) return [`── run ${r.runId}: cancelled after ${steps(r.steps)}`];
  if (r.ok) return [`── run ${r.runId}: ok, ${steps(r.steps)}`];
  const f = formatFailure(r.failure ?? { message: 'the program failed' });
  return [`── run ${r.runId}: ${f[0]} after ${steps(r.steps)}`, ...f.slice(1)];
}

/** The short outcome of the last run for the status bar ("ok, 4 steps" …) and its icon. */
export function outcomeSummary(r: Pick<RunResult, 'ok' | 'cancelled' | 'steps' | 'failure'>): {
  icon: string;
  text: string;
} {
  if (r.cancelled) return { icon: '$(debug-stop)', text: `cancelled, ${steps(r.steps)}` };
  if (r.ok) return { icon: '$(pass)', text: `ok, ${steps(r.steps)}` };
  return { icon: '$(error)', text: `failed: ${r.failure?.message ?? 'the program failed'}` };
}

export type ServerState = 'starting' | 'running' | 'stopped' | 'error';

/** The status bar item: the server's state, then the last run's outcome. */
export function statusBarText(
  server: ServerState,
  lastRun: Pick<RunResult, 'ok' | 'cancelled' | 'steps' | 'failure'> | undefined,
  running = false,
): string {
  const icon = { starting: '$(sync~spin)', running: '$(check)', stopped: '$(circle-slash)', error: '$(error)' }[server];
  let text = `${icon} YAGI`;
  if (running) text += ' $(loading~spin) running';
  else if (lastRun) {
    const o = outcomeSummary(lastRun);
    const short = o.text.length > 40 ? o.text.slice(0, 39) + '…' : o.text;
    text += ` ${o.icon} ${short}`;
  }
  return text;
}

function tupleText(t: readonly string[]): string {
  return `<${t.map((v) => JSON.stringify(v)).join(', ')}>`;
}

/** The answer of yagi.evaluate as lines for the output channel (the first is the summary). */
export function formatEvaluation(r: EvaluateResult): string[] {
  const where = r.state === 'lastRun' ? 'in the state after the last run' : 'in the initial state';
  if (r.kind === 'formula') {
    const lines = [`${r.expression}  ⇒  ${r.value === true ? 'true' : 'false'} (${where})`];
    for (const w of r.witnesses ?? []) {
      lines.push(`    ${Object.entries(w).map(([k, v]) => `${k} = ${JSON.stringify(v)}`).join(', ')}`);
    }
    return lines;
  }
  if (r.kind === 'set') {
    const tuples = Array.isArray(r.value) ? (r.value as string[][]) : [];
    return [
      `${r.expression}  ⇒  ${tuples.length} tuple${tuples.length === 1 ? '' : 's'} (${where})`,
      ...tuples.map((t) => `    ${tupleText(t)}`),
    ];
  }
  return [`${r.expression}  ⇒  ${JSON.stringify(String(r.value))} (${where})`];
}
