// Tokenizes YAGI with the real VS Code TextMate engine (vscode-textmate + vscode-oniguruma)
// and checks the scopes of every keyword class and token kind.
import { strict as assert } from 'assert';
import * as fs from 'fs';
import * as path from 'path';
import { before, test } from 'node:test';
import * as oniguruma from 'vscode-oniguruma';
import * as vsctm from 'vscode-textmate';
import { packageRoot, repoRoot, yFilesUnder } from './paths';

let grammar: vsctm.IGrammar;

before(async () => {
  const wasm = fs.readFileSync(require.resolve('vscode-oniguruma/release/onig.wasm'));
  await oniguruma.loadWASM(wasm.buffer.slice(wasm.byteOffset, wasm.byteOffset + wasm.byteLength));
  const registry = new vsctm.Registry({
    onigLib: Promise.resolve({
      createOnigScanner: (sources: string[]) => new oniguruma.OnigScanner(sources),
      createOnigString: (s: string) => new oniguruma.OnigString(s),
    }),
    loadGrammar: async (scopeName: string) => {
      if (scopeName !== 'source.yagi') return null;
      const file = path.join(packageRoot, 'syntaxes', 'yagi.tmLanguage.json');
      return vsctm.parseRawGrammar(fs.readFileSync(file, 'utf8'), file);
    },
  });
  const g = await registry.loadGrammar('source.yagi');
  assert.ok(g, 'grammar loads');
  grammar = g;
});

interface Tok {
  text: string;
  start: number;
  scopes: string[];
}

/** Tokens of every line of `src`, the rule stack carried across lines. */
function tokenize(src: string): Tok[][] {
  let stack = vsctm.INITIAL;
  return src.split('\n').map((line) => {
    const r = grammar.tokenizeLine(line, stack);
    stack = r.ruleStack;
    return r.tokens.map((t) => ({ text: line.slice(t.startIndex, t.endIndex), start: t.startIndex, scopes: t.scopes }));
  });
}

/** Scopes of the token that starts at the `nth` occurrence of `word` in the single line `line`. */
function scopesOf(line: string, word: string, nth = 0): string[] {
  let at = -1;
  for (let i = 0; i <= nth; i++) {
    at = line.indexOf(word, at + 1);
    assert.ok(at >= 0, `"${word}" #${nth} not in "${line}"`);
  }
  const tok = tokenize(line)[0].find((t) => t.start <= at && at < t.start + t.text.length);
  assert.ok(tok, `no token at ${at}`);
  assert.equal(tok.start, at, `"${word}" in "${line}" is not a token of its own: got "${tok.text}"`);
  assert.equal(tok.text, word, `token at "${word}" in "${line}" is "${tok.text}"`);
  return tok.scopes;
}

function expectScope(line: string, word: string, scope: string, nth = 0): void {
  const scopes = scopesOf(line, word, nth);
  assert.ok(
    scopes.includes(scope),
    `"${word}" in "${line}": expected ${scope}, got ${scopes.join(' ')}`,
  );
}

test('comments', () => {
  expectScope('// a comment with fluent and end if', ' a comment with fluent and end if', 'comment.line.double-slash.yagi');
  const lines = tokenize('x; /* block\nfluent f; */ y;');
  const inside = lines[1].find((t) => t.text.includes('fluent'));
  assert.ok(inside?.scopes.includes('comment.block.yagi'), 'block comments span lines');
  const after = lines[1].find((t) => t.text === 'y');
  assert.ok(after && !after.scopes.includes('comment.block.yagi'));
});

test('strings (multi-line, no escapes)', () => {
  expectScope('signal: "move " + $b;', 'move ', 'string.quoted.double.yagi');
  const lines = tokenize('x = "a\\";\nfluent";');
  assert.ok(lines[0].some((t) => t.text === '"' && t.scopes.includes('punctuation.definition.string.end.yagi')),
    'a backslash does not escape the quote');
  const ml = tokenize('signal: "line one\nend if";');
  assert.ok(ml[1].find((t) => t.text.startsWith('end if'))?.scopes.includes('string.quoted.double.yagi'));
});

test('@include directive', () => {
  expectScope('@include "domain.y";', '@include', 'keyword.control.import.yagi');
  expectScope('@include "domain.y";', 'domain.y', 'string.quoted.double.include.yagi');
});

test('relation declarations: fluent, fact, String, domains, ranges', () => {
  const l = 'fluent at[String][{"M1", ..., "M24", "table"}];';
  expectScope(l, 'fluent', 'storage.type.relation.yagi');
  expectScope(l, 'at', 'entity.name.variable.relation.yagi');
  expectScope(l, 'String', 'support.type.builtin.yagi');
  expectScope(l, '...', 'keyword.operator.range.yagi');
  expectScope(l, 'M1', 'string.quoted.double.yagi');
  expectScope('fact door_open;', 'fact', 'storage.type.relation.yagi');
  expectScope('fact door_open;', 'door_open', 'entity.name.variable.relation.yagi');
});

test('callable declarations: names and parameters', () => {
  const a = 'action sense_light($m) external ($red, $green)';
  expectScope(a, 'action', 'storage.type.function.yagi');
  expectScope(a, 'sense_light', 'entity.name.function.yagi');
  expectScope(a, '$m', 'variable.parameter.yagi');
  expectScope(a, 'external', 'storage.modifier.external.yagi');
  expectScope(a, '$red', 'variable.parameter.yagi');
  expectScope('proc main()', 'proc', 'storage.type.function.yagi');
  expectScope('proc main()', 'main', 'entity.name.function.yagi');
  expectScope('exogenous-event phase_changed($p)', 'exogenous-event', 'storage.type.function.yagi');
  expectScope('exogenous-event phase_changed($p)', 'phase_changed', 'entity.name.function.yagi');
  expectScope('sense s($x)', 'sense', 'storage.type.function.yagi');
});

test('section labels', () => {
  expectScope('precondition: true;', 'precondition', 'keyword.other.section.yagi');
  expectScope('effect:', 'effect', 'keyword.other.section.yagi');
  expectScope('signal : "x";', 'signal', 'keyword.other.section.yagi');
  expectScope('precondition: true;', ':', 'punctuation.separator.section.yagi');
});

test('every closer: end takes the group of its construct', () => {
  const groups: Record<string, string> = {
    if: 'keyword.control.conditional.yagi',
    while: 'keyword.control.loop.yagi',
    for: 'keyword.control.loop.yagi',
    pick: 'keyword.control.yagi',
    choose: 'keyword.control.yagi',
    search: 'keyword.control.yagi',
    action: 'storage.type.function.yagi',
    proc: 'storage.type.function.yagi',
    'exogenous-event': 'storage.type.function.yagi',
    sense: 'storage.type.function.yagi',
  };
  for (const [kw, scope] of Object.entries(groups)) {
    expectScope(`  end ${kw}`, 'end', scope);
    expectScope(`  end ${kw}`, kw, scope);
  }
  expectScope('end   if', 'if', 'keyword.control.conditional.yagi');
});

test('control keywords', () => {
  const cond = 'if $to != "table" then x; else y; end if';
  for (const k of ['if', 'then', 'else']) expectScope(cond, k, 'keyword.control.conditional.yagi');
  expectScope('while not (<"A"> in on) do', 'while', 'keyword.control.loop.yagi');
  expectScope('while not (<"A"> in on) do', 'do', 'keyword.control.loop.yagi');
  expectScope('foreach <$x> in todo do', 'foreach', 'keyword.control.loop.yagi');
  const pick = 'pick <$b, $from> from on such';
  expectScope(pick, 'pick', 'keyword.control.yagi');
  expectScope(pick, 'from', 'keyword.control.yagi', 1);
  expectScope(pick, 'such', 'keyword.control.yagi');
  expectScope('  choose', 'choose', 'keyword.control.yagi');
  expectScope('search', 'search', 'keyword.control.yagi');
  expectScope('test <"world"> in greeted;', 'test', 'keyword.control.yagi');
});

test('or: choice between choose branches vs. the connective', () => {
  expectScope('  or', 'or', 'keyword.control.choice.yagi');
  expectScope('  or // next branch', 'or', 'keyword.control.choice.yagi');
  expectScope('test true or false;', 'or', 'keyword.operator.logical.yagi');
});

test('formula keywords and constants', () => {
  const f = 'test not (true and false) or exists <$x> in s such all <$y> in t implies <$x> in u;';
  for (const k of ['not', 'and', 'or', 'implies']) expectScope(f, k, 'keyword.operator.logical.yagi');
  expectScope(f, 'exists', 'keyword.operator.quantifier.yagi');
  expectScope(f, 'all', 'keyword.operator.quantifier.yagi');
  expectScope(f, 'in', 'keyword.operator.membership.yagi');
  expectScope(f, 'true', 'constant.language.boolean.yagi');
  expectScope(f, 'false', 'constant.language.boolean.yagi');
});

test('variables, wildcard, unknown', () => {
  const l = 'at -= {<"robot", _>}; $x = "a" + $y; test <*> in k;';
  expectScope(l, '_', 'variable.language.wildcard.yagi');
  expectScope(l, '$x', 'variable.other.yagi');
  expectScope(l, '*', 'constant.language.unknown.yagi');
  expectScope('is_at;', 'is_at', 'variable.other.relation.yagi');
});

test('calls and relation references', () => {
  expectScope('  move($b, $from, $to);', 'move', 'entity.name.function.call.yagi');
  expectScope('on += <$b, $to>;', 'on', 'variable.other.relation.yagi');
});

test('operators: assignments, comparisons, tuple brackets', () => {
  const l = 'on += <$b>; on -= <$c>; on = {<"x">};';
  expectScope(l, '+=', 'keyword.operator.assignment.compound.yagi');
  expectScope(l, '-=', 'keyword.operator.assignment.compound.yagi');
  expectScope(l, '=', 'keyword.operator.assignment.yagi', 2);
  expectScope(l, '<', 'punctuation.definition.tuple.begin.yagi');
  expectScope(l, '>', 'punctuation.definition.tuple.end.yagi');
  const c = 'test $a == $b and $a != $c and $a <= "3" and $a >= "1" and $a < "9" and $a > "0";';
  for (const op of ['==', '!=', '<=', '>=']) expectScope(c, op, 'keyword.operator.comparison.yagi');
  expectScope(c, '<', 'keyword.operator.comparison.yagi', 1);
  expectScope(c, '>', 'keyword.operator.comparison.yagi', 1);
  expectScope('test s + <"a"> == t - u;', '+', 'keyword.operator.arithmetic.yagi');
  expectScope('test s + <"a"> == t - u;', '-', 'keyword.operator.arithmetic.yagi');
});

test('keywords are whole words only', () => {
  expectScope('endif;', 'endif', 'variable.other.relation.yagi');
  expectScope('order;', 'order', 'variable.other.relation.yagi');
  expectScope('if_done;', 'if_done', 'variable.other.relation.yagi');
  expectScope('exogenous;', 'exogenous', 'variable.other.relation.yagi');
});

test('every non-blank character of every sample gets a scope beyond source.yagi', () => {
  const files = yFilesUnder(path.join(repoRoot, 'samples'));
  assert.ok(files.length >= 5);
  for (const f of files) {
    const lines = tokenize(fs.readFileSync(f, 'utf8'));
    lines.forEach((toks, i) => {
      for (const t of toks) {
        if (t.text.trim() === '') continue;
        assert.ok(t.scopes.length > 1, `${path.basename(f)}:${i + 1}: "${t.text}" is unscoped`);
      }
    });
  }
});
