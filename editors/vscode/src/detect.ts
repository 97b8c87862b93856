// Decides whether the text of a `.y` file is YAGI or Yacc/Bison. Pure: no `vscode` import,
// so that it is unit-tested under plain Node.
//
// `.y` is the usual YAGI extension (language specification, section 1) and also the Yacc/Bison
// one. A Bison file must never be claimed: any Bison/Yacc marker wins over YAGI evidence.

/** Lines that only a Yacc/Bison grammar has: `%%`, `%{`, `%}` and `%` directives at a line start. */
const BISON_MARKER =
  /^[ \t]*(?:%%|%\{|%\}|%(?:token|type|union|start|left|right|nonassoc|precedence|define|code|require|skeleton|expect(?:-rr)?|prec|glr-parser|defines|header|output|file-prefix|name-prefix|language|locations|pure[-_]parser|debug|verbose|error[-_]verbose|param|lex-param|parse-param|initial-action|destructor|printer|empty|nterm|no-lines|token-table|yacc|api\.[a-z.]+|\w+\s*<))/m;

/**
 * Lines that start a YAGI declaration, directive, closer or a statement that no other
 * language starts a line with (`test <…`, `foreach <…`, `pick <…`, `$x = …`). Every
 * Yacc/Bison file has a `%%` line, so broad YAGI evidence cannot claim one.
 */
const YAGI_MARKER =
  /^[ \t]*(?:(?:fluent|fact)[ \t]+[A-Za-z][A-Za-z0-9_]*[ \t]*[[;]|(?:action|proc|exogenous-event|sense)[ \t]+[A-Za-z][A-Za-z0-9_]*[ \t]*\(|@include[ \t]+"|end[ \t]+(?:action|proc|exogenous-event|sense|if|while|for|pick|choose|search)\b|test(?=[ \t(<])|(?:foreach|pick)[ \t]*<|\$[A-Za-z][A-Za-z0-9_]*[ \t]*=(?!=))/m;

/** Removes `//` and `/* … *\/` comments and string contents so that markers in them do not count. */
export function stripCommentsAndStrings(text: string): string {
  let out = '';
  let i = 0;
  const n = text.length;
  while (i < n) {
    const c = text[i];
    const d = i + 1 < n ? text[i + 1] : '';
    if (c === '/' && d === '/') {
      while (i < n && text[i] !== '\n') i++;
    } else if (c === '/' && d === '*') {
      const end = text.indexOf('*/', i + 2);
      const stop = end < 0 ? n : end + 2;
      // keep the line structure so that `^` anchors still mean a line start
      out += text.slice(i, stop).replace(/[^\n]/g, ' ');
      i = stop;
    } else if (c === '"') {
      const end = text.indexOf('"', i + 1);
      const stop = end < 0 ? n : end + 1;
      out += '"' + text.slice(i + 1, stop).replace(/[^\n"]/g, ' ');
      i = stop;
    } else {
      out += c;
      i++;
    }
  }
  return out;
}

export type DetectedLanguage = 'yagi' | 'bison' | 'unknown';

/** Classifies the content of a `.y` file. Only the first `limit` characters are looked at. */
export function detectDotYLanguage(text: string, limit = 64 * 1024): DetectedLanguage {
  const head = text.length > limit ? text.slice(0, limit) : text;
  // Bison markers are checked on the raw text: `%{ … %}` prologues contain C code whose
  // comments and strings must not hide the marker.
  if (BISON_MARKER.test(head)) return 'bison';
  if (YAGI_MARKER.test(stripCommentsAndStrings(head))) return 'yagi';
  return 'unknown';
}

/** True when a `.y` file should be opened as YAGI. */
export function isYagiDotY(text: string): boolean {
  return detectDotYLanguage(text) === 'yagi';
}

/** True for a path whose extension is `.y` (case-sensitive, like the file systems YAGI uses). */
export function hasDotYExtension(path: string): boolean {
  return /\.y$/.test(path);
}
