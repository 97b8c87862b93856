// Checks language-configuration.json: its regexes (compiled the way VS Code compiles them,
// as JavaScript RegExps) on every opener and closer, and a model of VS Code's indentation
// rules that must reproduce the formatter's indentation of every repository sample.
import { strict as assert } from 'assert';
import * as fs from 'fs';
import * as path from 'path';
import { test } from 'node:test';
import { packageRoot, repoRoot, yFilesUnder } from './paths';

interface OnEnterRule {
  beforeText: string;
  afterText?: string;
  previousLineText?: string;
  action: { indent: string; appendText?: string };
}
const cfg = JSON.parse(fs.readFileSync(path.join(packageRoot, 'language-configuration.json'), 'utf8'));
const increase = new RegExp(cfg.indentationRules.increaseIndentPattern);
const decrease = new RegExp(cfg.indentationRules.decreaseIndentPattern);
const indentNext = new RegExp(cfg.indentationRules.indentNextLinePattern);
const unindented = new RegExp(cfg.indentationRules.unIndentedLinePattern);
const onEnter: OnEnterRule[] = cfg.onEnterRules;

/** The onEnter action VS Code applies for a cursor between `before` and `after`. */
function enterAction(before: string, after = '', previous = ''): string | undefined {
  for (const r of onEnter) {
    if (!new RegExp(r.beforeText).test(before)) continue;
    if (r.afterText !== undefined && !new RegExp(r.afterText).test(after)) continue;
    if (r.previousLineText !== undefined && !new RegExp(r.previousLineText).test(previous)) continue;
    return r.action.indent + (r.action.appendText !== undefined ? `+${JSON.stringify(r.action.appendText)}` : '');
  }
  return undefined;
}

const openers = [
  'proc main()',
  'proc go($from, $to) // doc',
  'exogenous-event phase_changed($p)',
  'sense s($x)',
  'effect:',
  'effect :',
  '  if $to != "table" then',
  '  if (not (<$x> in s)) then // why',
  '  else',
  '  while exists <_> in on do',
  '  foreach <$x> in todo do',
  '  pick <$b, $from> from on such',
  '  choose',
  '  or',
  'search',
];
const closers = ['end action', 'end proc', 'end exogenous-event', 'end sense', '  end if', '  end while', '  end for',
  '  end pick', '  end choose', '  end search', '  else', '  or', 'signal: "x";'];
const plain = ['action move($b, $from, $to)', 'precondition: true;', 'effect: x += <"a">;', '  move($b);',
  'fluent at[String];', '// if x then', '  test a or b;', 'proc p() test true; end proc', '  ordering;'];

test('increaseIndentPattern matches every opener and nothing else', () => {
  for (const l of openers) assert.ok(increase.test(l), `opener: ${l}`);
  for (const l of [...plain, ...closers.filter((c) => !openers.includes(c))]) {
    assert.ok(!increase.test(l), `not an opener: ${l}`);
  }
});

test('decreaseIndentPattern matches every closer and nothing else', () => {
  for (const l of closers) assert.ok(decrease.test(l), `closer: ${l}`);
  for (const l of [...plain, ...openers.filter((o) => !closers.includes(o))]) {
    assert.ok(!decrease.test(l), `not a closer: ${l}`);
  }
});

test('onEnterRules: indent after openers, indentOutdent between opener and its end', () => {
  for (const l of openers) {
    assert.equal(enterAction(l), 'indent', `enter after: ${l}`);
    assert.equal(enterAction(l, 'end if'), 'indentOutdent', `enter between "${l}" and end`);
  }
  for (const l of plain) assert.equal(enterAction(l), undefined, `no rule after: ${l}`);
});

test('onEnterRules: doc block comments continue', () => {
  assert.equal(enterAction('/** doc', ' */'), 'indentOutdent+" * "');
  assert.equal(enterAction('/** doc'), 'none+" * "');
  assert.equal(enterAction(' * more', '', '/** doc'), 'none+"* "');
});

test('indentNextLinePattern: an unfinished statement indents the next line only', () => {
  assert.ok(indentNext.test('precondition: <$b, $from> in on and <$b> in clear'));
  assert.ok(indentNext.test('fluent machine_types[{"M1"}]'));
  for (const l of [...openers, ...closers, ...plain.filter((p) => p !== 'action move($b, $from, $to)' && !p.startsWith('//'))]) {
    if (l === 'action move($b, $from, $to)') continue;
    assert.ok(!indentNext.test(l), `finished: ${l}`);
  }
  assert.ok(!indentNext.test('action move($b, $from, $to)'), 'the action header is not a continuation');
  assert.ok(unindented.test('   // comment') && unindented.test(''));
});

/**
 * VS Code's indentation model (the "auto-indent on type/paste/reindent" algorithm of
 * `indentRules`): a line's indent is that of the previous code line, +1 when that line
 * matches increaseIndentPattern, +1 when it is a continuation (indentNextLinePattern, and then
 * the reference is the line that began the statement), -1 when the line itself matches
 * decreaseIndentPattern.
 */
function reindent(lines: string[], unit: number): number[] {
  const out: number[] = [];
  let ref: { text: string; level: number } | undefined; // last line that began a statement
  let prev: { text: string; level: number } | undefined;
  for (const raw of lines) {
    const text = raw.trim();
    if (unindented.test(text)) {
      out.push(-1);
      continue;
    }
    let level = 0;
    if (prev && ref) {
      if (indentNext.test(prev.text) && !increase.test(prev.text)) level = ref.level + 1;
      else level = ref.level + (increase.test(ref.text) ? 1 : 0);
    }
    if (decrease.test(text)) level = Math.max(0, level - 1);
    out.push(level * unit);
    const continuing = prev !== undefined && indentNext.test(prev.text) && !increase.test(prev.text);
    if (!continuing) ref = { text, level };
    else if (increase.test(text)) ref = { text, level: ref!.level };
    prev = { text, level };
  }
  return out;
}

test('the indentation rules reproduce the indentation of every sample', () => {
  const files = [
    ...yFilesUnder(path.join(repoRoot, 'samples')),
    ...yFilesUnder(path.join(repoRoot, 'tests', 'conformance', 'programs')),
  ];
  assert.ok(files.length >= 5);
  let checked = 0;
  for (const f of files) {
    const src = fs.readFileSync(f, 'utf8');
    if (src.includes('/*')) continue; // block comments are outside the model
    const lines = src.split('\n');
    const want = reindent(lines, 2);
    lines.forEach((l, i) => {
      if (want[i] < 0) return;
      const have = l.length - l.trimStart().length;
      assert.equal(have, want[i], `${path.relative(repoRoot, f)}:${i + 1}: ${l}`);
      checked++;
    });
  }
  assert.ok(checked > 500, `checked ${checked} lines`);
});

test('auto-closing and brackets', () => {
  const pairs = cfg.autoClosingPairs.map((p: { open: string; close: string }) => p.open + p.close);
  for (const p of ['""', '<>', '{}', '()', '[]']) assert.ok(pairs.includes(p), p);
  assert.deepEqual(cfg.comments, { lineComment: '//', blockComment: ['/*', '*/'] });
  const word = new RegExp(cfg.wordPattern);
  assert.equal('  $place = x'.match(word)?.[0], '$place');
  assert.equal('exogenous-event e'.match(word)?.[0], 'exogenous-event');
});
