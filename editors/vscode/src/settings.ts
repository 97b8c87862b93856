// The settings sent to yagi-lsp, built from the `yagi.*` settings: the `initializationOptions`
// at start and the `workspace/didChangeConfiguration` payload on every change, both in the
// shape of the server contract (docs/lsp.md, "Settings"). Pure.

export interface YagiSettings {
  lintConfigPath: string;
  inlayHints: boolean;
  runBackend: string;
  runSeed: number | null;
  runChoiceMode: 'random' | 'first';
}

export interface InitializationOptions {
  lint: { configPath: string | null };
  inlayHints: { enabled: boolean };
  run: { backend: string; seed: number | null; choice: 'random' | 'first' };
  workspaceTrusted: boolean;
}

type Getter = <T>(key: string, fallback: T) => T;

export function readSettings(get: Getter): YagiSettings {
  const choice = get<string>('run.choiceMode', 'random');
  const seed = get<number | null>('run.seed', null);
  return {
    lintConfigPath: get<string>('lint.configPath', '').trim(),
    inlayHints: get<boolean>('inlayHints.enabled', true),
    runBackend: get<string>('run.backend', 'console').trim() || 'console',
    runSeed: typeof seed === 'number' && Number.isInteger(seed) ? seed : null,
    runChoiceMode: choice === 'first' ? 'first' : 'random',
  };
}

export function initializationOptions(s: YagiSettings, workspaceTrusted: boolean): InitializationOptions {
  return {
    lint: { configPath: s.lintConfigPath === '' ? null : s.lintConfigPath },
    inlayHints: { enabled: s.inlayHints },
    run: { backend: s.runBackend, seed: s.runSeed, choice: s.runChoiceMode },
    workspaceTrusted,
  };
}

/** The params of the `workspace/didChangeConfiguration` notification sent on a change. */
export function configurationChange(s: YagiSettings, workspaceTrusted: boolean): {
  settings: { yagi: InitializationOptions };
} {
  return { settings: { yagi: initializationOptions(s, workspaceTrusted) } };
}

/**
 * Settings whose change the server learns by `workspace/didChangeConfiguration`. The server
 * path and arguments restart the server instead; `trace.server` is the client's own.
 */
export const SERVER_SETTING_SECTIONS = ['yagi.lint', 'yagi.inlayHints', 'yagi.run'];
