// The initialization options sent to yagi-lsp, built from the `yagi.*` settings. Pure.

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

export function initializationOptions(s: YagiSettings): InitializationOptions {
  return {
    lint: { configPath: s.lintConfigPath === '' ? null : s.lintConfigPath },
    inlayHints: { enabled: s.inlayHints },
    run: { backend: s.runBackend, seed: s.runSeed, choice: s.runChoiceMode },
  };
}
