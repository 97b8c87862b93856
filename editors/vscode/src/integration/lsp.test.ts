// The real yagi-lsp driven over stdio the way the extension drives it: initialize with the
// extension's initializationOptions, diagnostics of a broken file, hover, documentSymbol →
// the Run Procedure… quick-pick items, a settings change in the contract's shape.
import { strict as assert } from 'assert';
import { after, before, test } from 'node:test';
import { procedureItems, SymbolLike } from '../lenses';
import { configurationChange } from '../settings';
import { defaultSettings, positionOf, Server } from './server';

interface Diagnostic {
  code?: string;
  severity?: number;
  message: string;
  range: { start: { line: number; character: number } };
}
interface PublishDiagnostics {
  uri: string;
  diagnostics: Diagnostic[];
}

let server: Server;
before(async () => {
  server = new Server();
  const init = await server.initialize();
  assert.ok(init.capabilities.hoverProvider);
  assert.ok(init.capabilities.documentSymbolProvider);
});
after(async () => {
  assert.equal(await server.close(), 0, 'the server exits cleanly after shutdown/exit');
});

test('diagnostics of a file with an error', async () => {
  const { uri } = await server.open('broken.yagi');
  // syntax errors are published at once, semantic and lint findings after a short debounce
  const pub = await server.waitFor<PublishDiagnostics>(
    'textDocument/publishDiagnostics',
    (p) => p.uri === uri && p.diagnostics.some((d) => d.code === 'E020'),
  );
  const e020 = pub.diagnostics.find((d) => d.code === 'E020');
  assert.ok(e020, JSON.stringify(pub.diagnostics));
  assert.equal(e020.severity, 1);
  assert.match(e020.message, /visted/);
  assert.deepEqual(e020.range.start, { line: 7, character: 0 });
});

test('hover on a fluent shows its declaration', async () => {
  const { uri, text } = await server.open('tour.yagi');
  const pub = await server.waitFor<PublishDiagnostics>('textDocument/publishDiagnostics', (p) => p.uri === uri);
  assert.equal(pub.diagnostics.filter((d) => d.severity === 1).length, 0, JSON.stringify(pub.diagnostics));
  const hover = await server.conn.sendRequest<{ contents: { value: string } | string }>('textDocument/hover', {
    textDocument: { uri },
    position: positionOf(text, 'visited', 2),
  });
  const value = typeof hover.contents === 'string' ? hover.contents : hover.contents.value;
  assert.match(value, /fluent visited\[String\]/);
});

test('documentSymbol gives the Run Procedure… items', async () => {
  const { uri } = await server.open('tour.yagi');
  const symbols = await server.conn.sendRequest<SymbolLike[]>('textDocument/documentSymbol', { textDocument: { uri } });
  const items = procedureItems(symbols);
  assert.deepEqual(
    items.map(({ label, description, procedure, parameters }) => ({ label, description, procedure, parameters })),
    [{ label: 'tour', description: '($a, $b)', procedure: 'tour', parameters: ['$a', '$b'] }],
  );
  assert.equal(items[0].line, 11);
});

test('a settings change in the contract shape is accepted and the server keeps answering', async () => {
  await server.conn.sendNotification('workspace/didChangeConfiguration', configurationChange(defaultSettings, true));
  const { uri } = await server.open('tour.yagi');
  const symbols = await server.conn.sendRequest<SymbolLike[]>('textDocument/documentSymbol', { textDocument: { uri } });
  assert.ok(symbols.length >= 3);
});
