import { strict as assert } from 'assert';
import * as fs from 'fs';
import * as path from 'path';
import { test } from 'node:test';
import { detectDotYLanguage, hasDotYExtension, isYagiDotY, stripCommentsAndStrings } from '../detect';
import { autoLanguageFor, toggledLanguage } from '../languageSwitch';
import { fixtures, repoRoot, yFilesUnder } from './paths';

const samples = yFilesUnder(path.join(repoRoot, 'samples'));
// A `bison` directory under tests/ holds Bison grammars that tools must leave alone (the
// language server's workspace scan fixture): they are checked as Bison, not as YAGI.
const inBisonDirectory = (f: string) => f.split(path.sep).includes('bison');
const testPrograms = yFilesUnder(path.join(repoRoot, 'tests')).filter((f) => !inBisonDirectory(f));
const bisonFiles = [
  ...yFilesUnder(path.join(fixtures, 'bison')),
  ...yFilesUnder(path.join(repoRoot, 'tests')).filter(inBisonDirectory),
];

test('the repository samples exist (the test would be vacuous otherwise)', () => {
  assert.ok(samples.length >= 5, `found ${samples.length} samples`);
  assert.ok(bisonFiles.length >= 4);
});

test('every sample under samples/ is detected as YAGI', () => {
  for (const f of samples) assert.equal(detectDotYLanguage(fs.readFileSync(f, 'utf8')), 'yagi', f);
});

test('every YAGI program under tests/ (conformance, fixtures) is detected as YAGI', () => {
  assert.ok(testPrograms.length >= 20, `found ${testPrograms.length}`);
  for (const f of testPrograms) assert.equal(detectDotYLanguage(fs.readFileSync(f, 'utf8')), 'yagi', f);
});

test('real Bison and Yacc grammars are never claimed', () => {
  for (const f of bisonFiles) assert.equal(detectDotYLanguage(fs.readFileSync(f, 'utf8')), 'bison', f);
});

test('YAGI snippets', () => {
  const cases = [
    'fluent at[String][String];',
    'fact door_open;',
    '\n\n  action goto($to)\nend action',
    'proc main()\n  test true;\nend proc',
    'exogenous-event phase_changed($p)\n  phase = {<$p>};\nend exogenous-event',
    '@include "domain.y";',
    '/* header */\n// comment\nfluent x[{"a", ..., "c"}];',
    // a fragment: only a closer is seen
    '  greet("x");\nend if',
    // statements only
    'test<"a">in f;',
    'test (true);',
    'foreach <$x> in f do\n',
    '  pick<$x> from f such',
    '$v = "a" + $w;',
  ];
  for (const c of cases) assert.equal(detectDotYLanguage(c), 'yagi', c);
});

test('Bison markers win over YAGI evidence', () => {
  assert.equal(detectDotYLanguage('fluent x[String];\n%%\n'), 'bison');
  assert.equal(detectDotYLanguage('%{\n#include <x.h>\n%}\nproc p()\nend proc'), 'bison');
  assert.equal(detectDotYLanguage('  %token NUM\nfact f;'), 'bison');
});

test('markers inside comments and strings do not count as YAGI', () => {
  assert.equal(detectDotYLanguage('// fluent x;\n/* action a(\n*/'), 'unknown');
  assert.equal(detectDotYLanguage('"\nfluent x;\n"'), 'unknown');
  assert.equal(detectDotYLanguage(''), 'unknown');
  assert.equal(detectDotYLanguage('fluentx;'), 'unknown');
  assert.equal(detectDotYLanguage('testing a b'), 'unknown');
  assert.equal(detectDotYLanguage('$x == y'), 'unknown');
  assert.equal(isYagiDotY('just some text'), false);
});

test('stripCommentsAndStrings keeps line structure', () => {
  const src = 'a /* x\ny */ b // c\n"s\nt" d';
  const out = stripCommentsAndStrings(src);
  assert.equal(out.split('\n').length, src.split('\n').length);
  assert.ok(!out.includes('x') && !out.includes('c') && !out.includes('s'));
  assert.ok(out.includes('a') && out.includes('b') && out.includes('d'));
});

test('only the head of a large file is scanned', () => {
  const big = ' '.repeat(100) + 'fluent x;';
  assert.equal(detectDotYLanguage(big, 50), 'unknown');
  assert.equal(detectDotYLanguage(big), 'yagi');
});

test('hasDotYExtension', () => {
  assert.ok(hasDotYExtension('/a/b/hello.y'));
  assert.ok(!hasDotYExtension('/a/b/hello.yagi'));
  assert.ok(!hasDotYExtension('/a/b/hello.yy'));
  assert.ok(!hasDotYExtension('/a/b/y'));
});

test('autoLanguageFor switches only plain-text or Yacc .y files with YAGI content', () => {
  const yagi = 'fluent x[String];';
  const bison = fs.readFileSync(path.join(fixtures, 'bison', 'calc.y'), 'utf8');
  assert.equal(autoLanguageFor('/w/a.y', 'plaintext', yagi), 'yagi');
  assert.equal(autoLanguageFor('/w/a.y', 'yacc', yagi), 'yagi');
  assert.equal(autoLanguageFor('/w/a.y', 'bison', yagi), 'yagi');
  assert.equal(autoLanguageFor('/w/a.y', 'plaintext', bison), undefined);
  assert.equal(autoLanguageFor('/w/a.y', 'yacc', bison), undefined);
  assert.equal(autoLanguageFor('/w/a.y', 'yagi', yagi), undefined);
  assert.equal(autoLanguageFor('/w/a.y', 'cpp', yagi), undefined);
  assert.equal(autoLanguageFor('/w/a.txt', 'plaintext', yagi), undefined);
  assert.equal(autoLanguageFor('/w/a.y', 'plaintext', 'hello'), undefined);
});

test('toggledLanguage', () => {
  assert.equal(toggledLanguage('plaintext', []), 'yagi');
  assert.equal(toggledLanguage('yacc', ['yacc']), 'yagi');
  assert.equal(toggledLanguage('yagi', ['plaintext', 'yacc']), 'yacc');
  assert.equal(toggledLanguage('yagi', ['plaintext', 'bison']), 'bison');
  assert.equal(toggledLanguage('yagi', ['plaintext']), 'plaintext');
});
