// Resolves the yagi-lsp executable from the `yagi.server.path` setting. Pure apart from the
// injected file-system probe, so that it is unit-tested under plain Node.
import * as path from 'path';

export interface ResolveEnv {
  /** The setting as written (may be empty). */
  configured: string;
  /** Workspace folder paths, first one first. */
  workspaceFolders: string[];
  /** Value of the PATH environment variable. */
  pathEnv: string;
  /** Home directory for `~` expansion. */
  home: string;
  /** `process.platform`. */
  platform: NodeJS.Platform;
  /** Value of PATHEXT on Windows. */
  pathExt?: string;
  /** True when `p` is an existing, executable regular file. */
  isExecutable: (p: string) => boolean;
}

export type ResolveResult =
  | { ok: true; command: string; source: 'setting' | 'PATH' }
  | { ok: false; message: string; tried: string[] };

export const SERVER_NAME = 'yagi-lsp';

/** Expands `~`, `${workspaceFolder}`, `${userHome}` and `${env:NAME}` in a setting value. */
export function expandVariables(
  value: string,
  workspaceFolder: string | undefined,
  home: string,
  env: Record<string, string | undefined> = {},
): string {
  let v = value.trim();
  if (v === '~') v = home;
  else if (v.startsWith('~/') || v.startsWith('~\\')) v = path.join(home, v.slice(2));
  v = v.replace(/\$\{userHome\}/g, home);
  v = v.replace(/\$\{env:([A-Za-z_][A-Za-z0-9_]*)\}/g, (_m, name: string) => env[name] ?? '');
  if (workspaceFolder !== undefined) v = v.replace(/\$\{workspaceFolder\}/g, workspaceFolder);
  return v;
}

function pathApi(platform: NodeJS.Platform): path.PlatformPath {
  return platform === 'win32' ? path.win32 : path.posix;
}

function candidatesFor(file: string, env: ResolveEnv): string[] {
  if (env.platform !== 'win32') return [file];
  const exts = (env.pathExt ?? '.EXE;.CMD;.BAT').split(';').filter((e) => e !== '');
  if (exts.some((e) => file.toLowerCase().endsWith(e.toLowerCase()))) return [file];
  return [file, ...exts.map((e) => file + e.toLowerCase())];
}

export function resolveServerPath(env: ResolveEnv): ResolveResult {
  const p = pathApi(env.platform);
  const tried: string[] = [];
  const configured = expandVariables(env.configured, env.workspaceFolders[0], env.home);
  if (configured !== '') {
    const looksLikePath = configured.includes('/') || configured.includes(p.sep);
    let bases: string[];
    if (p.isAbsolute(configured)) bases = [configured];
    else if (looksLikePath) {
      bases = env.workspaceFolders.map((f) => p.resolve(f, configured));
      if (bases.length === 0) {
        return {
          ok: false,
          tried,
          message: `yagi.server.path "${env.configured}" is relative, but no workspace folder is open to resolve it against.`,
        };
      }
    } else {
      // a bare command name: look it up on PATH like a shell would
      bases = env.pathEnv
        .split(env.platform === 'win32' ? ';' : ':')
        .filter((d) => d !== '')
        .map((d) => p.join(d, configured));
    }
    for (const b of bases) {
      for (const c of candidatesFor(b, env)) {
        tried.push(c);
        if (env.isExecutable(c)) return { ok: true, command: c, source: 'setting' };
      }
    }
    return {
      ok: false,
      tried,
      message: `yagi.server.path is "${env.configured}", but no executable was found (tried ${tried.join(', ') || 'nothing'}).`,
    };
  }
  const dirs = env.pathEnv.split(env.platform === 'win32' ? ';' : ':').filter((d) => d !== '');
  for (const d of dirs) {
    for (const c of candidatesFor(p.join(d, SERVER_NAME), env)) {
      tried.push(c);
      if (env.isExecutable(c)) return { ok: true, command: c, source: 'PATH' };
    }
  }
  return {
    ok: false,
    tried,
    message: `${SERVER_NAME} was not found on PATH. Build it (cmake --build build) and put it on PATH, or set yagi.server.path.`,
  };
}
