// The State view's HTML: one table per relation with its tuples. Every value from the
// program is escaped; the page runs no script (the webview's Content-Security-Policy forbids
// it). Pure.
import type { StateResult } from './protocol';

export function escapeHtml(s: string): string {
  return s.replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c]!);
}

export interface StatePage {
  /** Shown above the tables (the file name). */
  title: string;
  /** The webview's `cspSource`, allowed for styles; undefined outside VS Code. */
  cspSource?: string;
}

export function renderStateHtml(state: StateResult, page: StatePage): string {
  const which = state.state === 'lastRun' ? 'after the last run' : 'initial state';
  const relations = [...state.relations].sort((a, b) => a.name.localeCompare(b.name));
  const body = relations.map((r) => {
    const cols = Math.max(r.arity, 0);
    const head = Array.from({ length: cols }, (_, i) => `<th>${i + 1}</th>`).join('');
    const rows =
      r.tuples.length === 0
        ? `<tr><td class="empty" colspan="${Math.max(cols, 1)}">empty</td></tr>`
        : r.tuples
            .map((t) =>
              cols === 0
                ? '<tr><td class="unit">&lt;&gt;</td></tr>'
                : `<tr>${t.map((v) => `<td>${escapeHtml(v)}</td>`).join('')}</tr>`,
            )
            .join('\n');
    const count = `${r.tuples.length} tuple${r.tuples.length === 1 ? '' : 's'}`;
    return [
      `<section class="relation" id="rel-${escapeHtml(r.name)}">`,
      `<h2><span class="kind">${escapeHtml(r.kind)}</span> ${escapeHtml(r.name)} <span class="count">(${count})</span></h2>`,
      `<table>${cols > 0 ? `<thead><tr>${head}</tr></thead>` : ''}<tbody>`,
      rows,
      '</tbody></table>',
      '</section>',
    ].join('\n');
  });
  const style = page.cspSource ? ` ${page.cspSource}` : '';
  return `<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="UTF-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; style-src 'unsafe-inline'${style};">
<meta name="viewport" content="width=device-width, initial-scale=1.0">
<title>YAGI State</title>
<style>
body { font-family: var(--vscode-font-family); color: var(--vscode-foreground); }
h1 { font-size: 1.1em; } h2 { font-size: 1em; margin: 1.2em 0 0.3em; }
.kind, .count { color: var(--vscode-descriptionForeground); font-weight: normal; }
table { border-collapse: collapse; }
th, td { border: 1px solid var(--vscode-panel-border, #8884); padding: 2px 8px; text-align: left;
  font-family: var(--vscode-editor-font-family); }
.empty { color: var(--vscode-descriptionForeground); font-style: italic; }
</style>
</head>
<body>
<h1>${escapeHtml(page.title)} — ${which}</h1>
${relations.length === 0 ? '<p class="empty">The program declares no relations.</p>' : body.join('\n')}
</body>
</html>
`;
}
