// Locations used by the tests (compiled to out/test/, so the package root is two levels up).
import * as fs from 'fs';
import * as path from 'path';

export const packageRoot = path.resolve(__dirname, '..', '..');
export const repoRoot = path.resolve(packageRoot, '..', '..');
export const fixtures = path.join(packageRoot, 'test-fixtures');

/** Every `*.y` file below `dir` (recursively); empty when `dir` does not exist. */
export function yFilesUnder(dir: string): string[] {
  if (!fs.existsSync(dir)) return [];
  const out: string[] = [];
  for (const e of fs.readdirSync(dir, { withFileTypes: true })) {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) out.push(...yFilesUnder(p));
    else if (e.name.endsWith('.y')) out.push(p);
  }
  return out.sort();
}
