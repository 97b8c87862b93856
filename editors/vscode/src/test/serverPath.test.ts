import { strict as assert } from 'assert';
import { test } from 'node:test';
import { expandVariables, resolveServerPath, ResolveEnv } from '../serverPath';

function env(over: Partial<ResolveEnv>, existing: string[] = []): ResolveEnv {
  return {
    configured: '',
    workspaceFolders: ['/ws'],
    pathEnv: '/usr/local/bin:/usr/bin',
    home: '/home/u',
    platform: 'linux',
    isExecutable: (p) => existing.includes(p),
    ...over,
  };
}

test('empty setting: first match on PATH', () => {
  const r = resolveServerPath(env({}, ['/usr/bin/yagi-lsp', '/usr/local/bin/yagi-lsp']));
  assert.deepEqual(r, { ok: true, command: '/usr/local/bin/yagi-lsp', source: 'PATH' });
});

test('empty setting, not on PATH: an error that names the setting', () => {
  const r = resolveServerPath(env({}));
  assert.equal(r.ok, false);
  if (!r.ok) {
    assert.match(r.message, /yagi\.server\.path/);
    assert.deepEqual(r.tried, ['/usr/local/bin/yagi-lsp', '/usr/bin/yagi-lsp']);
  }
});

test('absolute setting', () => {
  const r = resolveServerPath(env({ configured: '/opt/yagi/bin/yagi-lsp' }, ['/opt/yagi/bin/yagi-lsp']));
  assert.deepEqual(r, { ok: true, command: '/opt/yagi/bin/yagi-lsp', source: 'setting' });
  const missing = resolveServerPath(env({ configured: '/opt/none' }, ['/usr/bin/yagi-lsp']));
  assert.equal(missing.ok, false, 'a configured path that does not exist is an error, no PATH fallback');
});

test('relative setting: against the workspace folders, first that has it', () => {
  const r = resolveServerPath(
    env({ configured: 'build/lsp/yagi-lsp', workspaceFolders: ['/a', '/b'] }, ['/b/build/lsp/yagi-lsp']),
  );
  assert.deepEqual(r, { ok: true, command: '/b/build/lsp/yagi-lsp', source: 'setting' });
  const dot = resolveServerPath(env({ configured: './yagi-lsp' }, ['/ws/yagi-lsp']));
  assert.deepEqual(dot, { ok: true, command: '/ws/yagi-lsp', source: 'setting' });
});

test('relative setting without a workspace folder', () => {
  const r = resolveServerPath(env({ configured: 'build/yagi-lsp', workspaceFolders: [] }));
  assert.equal(r.ok, false);
  if (!r.ok) assert.match(r.message, /no workspace folder/);
});

test('bare command name in the setting is looked up on PATH', () => {
  const r = resolveServerPath(env({ configured: 'yagi-lsp-dev' }, ['/usr/bin/yagi-lsp-dev']));
  assert.deepEqual(r, { ok: true, command: '/usr/bin/yagi-lsp-dev', source: 'setting' });
});

test('~ and ${workspaceFolder} expansion', () => {
  assert.equal(expandVariables('~/bin/yagi-lsp', '/ws', '/home/u'), '/home/u/bin/yagi-lsp');
  assert.equal(expandVariables('${workspaceFolder}/build/yagi-lsp', '/ws', '/home/u'), '/ws/build/yagi-lsp');
  assert.equal(expandVariables('${userHome}/x', undefined, '/home/u'), '/home/u/x');
  assert.equal(expandVariables('${env:PREFIX}/bin', undefined, '/h', { PREFIX: '/opt' }), '/opt/bin');
  assert.equal(expandVariables('  /x  ', undefined, '/h'), '/x');
  const r = resolveServerPath(env({ configured: '~/bin/yagi-lsp' }, ['/home/u/bin/yagi-lsp']));
  assert.deepEqual(r, { ok: true, command: '/home/u/bin/yagi-lsp', source: 'setting' });
  const w = resolveServerPath(env({ configured: '${workspaceFolder}/b/yagi-lsp' }, ['/ws/b/yagi-lsp']));
  assert.deepEqual(w, { ok: true, command: '/ws/b/yagi-lsp', source: 'setting' });
});

test('Windows: PATHEXT and ; separated PATH', () => {
  const r = resolveServerPath(
    env(
      { platform: 'win32', pathEnv: 'C:\\tools;C:\\yagi\\bin', pathExt: '.COM;.EXE', workspaceFolders: ['C:\\ws'] },
      ['C:\\yagi\\bin\\yagi-lsp.exe'],
    ),
  );
  assert.deepEqual(r, { ok: true, command: 'C:\\yagi\\bin\\yagi-lsp.exe', source: 'PATH' });
  const rel = resolveServerPath(
    env({ platform: 'win32', configured: 'build\\yagi-lsp.exe', workspaceFolders: ['C:\\ws'] }, [
      'C:\\ws\\build\\yagi-lsp.exe',
    ]),
  );
  assert.deepEqual(rel, { ok: true, command: 'C:\\ws\\build\\yagi-lsp.exe', source: 'setting' });
});
