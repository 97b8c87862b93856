// Consistency of package.json with the code and the contributed files.
import { strict as assert } from 'assert';
import * as fs from 'fs';
import * as path from 'path';
import { test } from 'node:test';
import { SERVER_COMMANDS, UI_COMMANDS } from '../protocol';
import { packageRoot } from './paths';

const pkg = JSON.parse(fs.readFileSync(path.join(packageRoot, 'package.json'), 'utf8'));
const extensionSrc = fs.readFileSync(path.join(packageRoot, 'src', 'extension.ts'), 'utf8');
const settingsSrc = fs.readFileSync(path.join(packageRoot, 'src', 'settings.ts'), 'utf8');
const c = pkg.contributes;

test('every contributed command is registered, and every registered command contributed', () => {
  const contributed = c.commands.map((x: { command: string }) => x.command).sort();
  const registered = [
    ...[...extensionSrc.matchAll(/registerCommand\('([^']+)'/g)].map((m) => m[1]),
    ...Object.values(UI_COMMANDS), // registered by runUi.ts
  ].sort();
  assert.deepEqual(registered, contributed);
  for (const cmd of c.commands) assert.equal(cmd.category, 'YAGI', cmd.command);
  // the client registers the server's own command ids: the extension must not take them
  for (const id of Object.values(SERVER_COMMANDS)) assert.ok(!contributed.includes(id), id);
  for (const m of [...c.menus.commandPalette, ...c.menus['editor/title']]) assert.ok(contributed.includes(m.command), m.command);
});

test('semantic token types and scopes cover the server legend', () => {
  const legend = ['fluent', 'fact', 'action', 'settingAction', 'procedure', 'event', 'parameter', 'variable'];
  const standard = new Set(['event', 'parameter', 'variable', 'function']);
  const declared = new Map<string, string>(
    c.semanticTokenTypes.map((t: { id: string; superType: string; description: string }) => {
      assert.ok(t.description, t.id);
      return [t.id, t.superType];
    }),
  );
  for (const t of legend) assert.ok(standard.has(t) || declared.has(t), `token type ${t} is contributed`);
  for (const [id, sup] of declared) assert.ok(standard.has(sup) || declared.has(sup), `${id}: super type ${sup}`);
  const scopes = c.semanticTokenScopes.find((s: { language: string }) => s.language === 'yagi').scopes;
  for (const t of legend) assert.ok(Array.isArray(scopes[t]) && scopes[t].length > 0, `scope for ${t}`);
  for (const sel of Object.keys(scopes)) assert.ok(legend.includes(sel.split('.')[0]), sel);
});

test('every setting has a type, a default and a description, and every setting read exists', () => {
  const props: Record<string, Record<string, unknown>> = c.configuration.properties;
  for (const [k, v] of Object.entries(props)) {
    assert.ok(k.startsWith('yagi.'), k);
    assert.ok('type' in v && 'default' in v, k);
    assert.ok(typeof (v.markdownDescription ?? v.description) === 'string', `${k} has a description`);
  }
  const read = [
    ...[...extensionSrc.matchAll(/(?:get|inspect)<[^>]+>\('([^']+)'/g)].map((m) => 'yagi.' + m[1]),
    ...[...settingsSrc.matchAll(/get<[^>]+>\('([^']+)'/g)].map((m) => 'yagi.' + m[1]),
  ];
  assert.ok(read.length >= 7);
  for (const k of read) assert.ok(k in props, `setting ${k} is read but not contributed`);
  for (const k of Object.keys(props)) {
    if (k === 'yagi.trace.server') continue; // read by vscode-languageclient itself (client id "yagi")
    assert.ok(read.includes(k), `setting ${k} is contributed but never read`);
  }
  for (const k of pkg.capabilities.untrustedWorkspaces.restrictedConfigurations) assert.ok(k in props, k);
});

test('language, grammar, snippets and configuration files exist and agree', () => {
  const lang = c.languages[0];
  assert.equal(lang.id, 'yagi');
  assert.deepEqual(lang.extensions, ['.yagi']);
  assert.equal(c.grammars[0].language, 'yagi');
  const grammar = JSON.parse(fs.readFileSync(path.join(packageRoot, c.grammars[0].path), 'utf8'));
  assert.equal(grammar.scopeName, c.grammars[0].scopeName);
  JSON.parse(fs.readFileSync(path.join(packageRoot, lang.configuration), 'utf8'));
  const snippets = JSON.parse(fs.readFileSync(path.join(packageRoot, c.snippets[0].path), 'utf8'));
  assert.ok(Object.keys(snippets).length >= 10);
  assert.ok(pkg.configurationDefaults === undefined && c.configurationDefaults['[yagi]']['editor.formatOnSave']);
});

test('firstLine claims YAGI first lines and no Bison first line', () => {
  const first = new RegExp(c.languages[0].firstLine);
  for (const l of ['fluent at[String];', 'fact f;', 'action a($x)', 'proc main()', 'exogenous-event e()',
    '@include "domain.y";']) {
    assert.ok(first.test(l), l);
  }
  for (const l of ['%{', '%token NUM', '/* calculator */', '// Bison grammar for YAGI', '// Hello, YAGI', '%%', 'fluent: x;', '']) {
    assert.ok(!first.test(l), l);
  }
});

test('snippet bodies are indented the way the formatter indents', () => {
  const snippets: Record<string, { body: string[] }> = JSON.parse(
    fs.readFileSync(path.join(packageRoot, c.snippets[0].path), 'utf8'),
  );
  for (const [name, s] of Object.entries(snippets)) {
    for (const line of s.body) {
      const ind = line.length - line.trimStart().length;
      assert.ok(ind % 2 === 0 && !line.includes('\t'), `${name}: ${JSON.stringify(line)}`);
    }
  }
});
