// The yagi-lsp command contract (docs/lsp.md, "Commands"): the shapes of the arguments and
// answers of yagi.run / yagi.stop / yagi.evaluate / yagi.state and of the run notifications.
// Types only.

export interface Location {
  uri: string;
  range: { start: { line: number; character: number }; end: { line: number; character: number } };
}

export interface RunArguments {
  uri: string;
  procedure?: string;
  arguments?: string[];
  backend?: string;
  seed?: number;
  choice?: 'random' | 'first';
  maxSteps?: number;
}

export interface RunFailure {
  message: string;
  location?: Location | null;
  stack?: Array<{ description: string; location?: Location | null }>;
}

export interface RunResult {
  runId: number | string;
  ok: boolean;
  cancelled: boolean;
  steps: number;
  backend?: string;
  failure?: RunFailure;
}

export interface RunStarted {
  runId: number | string;
  uri: string;
  procedure?: string;
  backend: string;
}

export interface RunTrace {
  runId: number | string;
  step: number;
  action: string;
  arguments: string[];
  signal?: string;
  bindings?: Record<string, string>;
}

export interface RunOutput {
  runId: number | string;
  text: string;
}

export type RunFinished = Omit<RunResult, 'backend'>;

export interface EvaluateResult {
  expression: string;
  kind: 'formula' | 'set' | 'value';
  value: boolean | string[][] | string;
  witnesses?: Array<Record<string, string>>;
  state: 'initial' | 'lastRun';
}

export interface Relation {
  name: string;
  kind: 'fluent' | 'fact';
  arity: number;
  tuples: string[][];
}

export interface StateResult {
  state: 'initial' | 'lastRun';
  relations: Relation[];
}

/** The commands the server executes (`executeCommandProvider.commands`). */
export const SERVER_COMMANDS = {
  run: 'yagi.run',
  stop: 'yagi.stop',
  evaluate: 'yagi.evaluate',
  state: 'yagi.state',
} as const;

/** The extension's own UI commands (different ids: the client registers the server's). */
export const UI_COMMANDS = {
  runProgram: 'yagi.runProgram',
  runProcedure: 'yagi.runProcedure',
  stop: 'yagi.stopRun',
  evaluate: 'yagi.evaluateFormula',
  showState: 'yagi.showState',
} as const;
