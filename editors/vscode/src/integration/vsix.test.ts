// The packaged extension (yagi.vsix, written by `npm run package`) holds the grammar, the
// language configuration, the snippets, the manifest, the compiled client and its runtime
// dependency, and none of the sources or tests. The .vsix is a zip file; its central
// directory is read here directly.
import { strict as assert } from 'assert';
import * as fs from 'fs';
import * as path from 'path';
import * as zlib from 'zlib';
import { test } from 'node:test';

const packageRoot = path.resolve(__dirname, '..', '..');
const vsix = process.env.YAGI_VSIX ?? path.join(packageRoot, 'yagi.vsix');

interface Entry {
  name: string;
  method: number;
  compressedSize: number;
  localHeader: number;
}

/** The entries of a zip file, from its end-of-central-directory record. */
function zipEntries(buf: Buffer): Entry[] {
  let eocd = -1;
  for (let i = buf.length - 22; i >= Math.max(0, buf.length - 22 - 0xffff); i--) {
    if (buf.readUInt32LE(i) === 0x06054b50) {
      eocd = i;
      break;
    }
  }
  assert.ok(eocd >= 0, 'a zip end-of-central-directory record');
  const count = buf.readUInt16LE(eocd + 10);
  let at = buf.readUInt32LE(eocd + 16);
  const out: Entry[] = [];
  for (let i = 0; i < count; i++) {
    assert.equal(buf.readUInt32LE(at), 0x02014b50, 'a central directory header');
    const nameLen = buf.readUInt16LE(at + 28);
    const extraLen = buf.readUInt16LE(at + 30);
    const commentLen = buf.readUInt16LE(at + 32);
    out.push({
      method: buf.readUInt16LE(at + 10),
      compressedSize: buf.readUInt32LE(at + 20),
      localHeader: buf.readUInt32LE(at + 42),
      name: buf.toString('utf8', at + 46, at + 46 + nameLen),
    });
    at += 46 + nameLen + extraLen + commentLen;
  }
  return out;
}

function contents(buf: Buffer, e: Entry): Buffer {
  const h = e.localHeader;
  const start = h + 30 + buf.readUInt16LE(h + 26) + buf.readUInt16LE(h + 28);
  const data = buf.subarray(start, start + e.compressedSize);
  return e.method === 0 ? data : zlib.inflateRawSync(data);
}

test('the .vsix holds the grammar, the configuration and the compiled client', () => {
  assert.ok(fs.existsSync(vsix), `${vsix} exists (npm run package)`);
  const buf = fs.readFileSync(vsix);
  const entries = zipEntries(buf);
  const names = new Set(entries.map((e) => e.name));
  for (const f of [
    'extension.vsixmanifest',
    'extension/package.json',
    'extension/syntaxes/yagi.tmLanguage.json',
    'extension/language-configuration.json',
    'extension/snippets/yagi.json',
    'extension/readme.md',
    'extension/LICENSE.txt',
    'extension/out/extension.js',
    'extension/out/runUi.js',
    'extension/out/stateHtml.js',
    'extension/out/lenses.js',
    'extension/node_modules/vscode-languageclient/package.json',
  ]) {
    assert.ok(names.has(f), `${f} is packaged`);
  }
  for (const n of names) {
    assert.ok(!n.startsWith('extension/src/'), `${n}: no sources`);
    assert.ok(!n.startsWith('extension/out/test/') && !n.startsWith('extension/out/integration/'), `${n}: no tests`);
    assert.ok(!n.startsWith('extension/test-fixtures/'), `${n}: no fixtures`);
    assert.ok(!/^extension\/node_modules\/(typescript|@vscode\/vsce|vscode-tmgrammar-test)\//.test(n), `${n}: no dev dependency`);
  }
  const entry = (n: string) => entries.find((e) => e.name === n)!;
  const manifest = JSON.parse(contents(buf, entry('extension/package.json')).toString('utf8'));
  const source = JSON.parse(fs.readFileSync(path.join(packageRoot, 'package.json'), 'utf8'));
  assert.equal(manifest.name, source.name);
  assert.equal(manifest.main, './out/extension.js');
  assert.deepEqual(manifest.contributes, source.contributes);
  const grammar = JSON.parse(contents(buf, entry('extension/syntaxes/yagi.tmLanguage.json')).toString('utf8'));
  assert.equal(grammar.scopeName, 'source.yagi');
  assert.match(contents(buf, entry('extension/out/extension.js')).toString('utf8'), /provideCodeLenses/);
});
