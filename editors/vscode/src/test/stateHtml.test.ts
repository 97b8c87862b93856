// The State view's HTML: one table per relation, values escaped, no script.
import { strict as assert } from 'assert';
import { test } from 'node:test';
import { escapeHtml, renderStateHtml } from '../stateHtml';

test('escapeHtml escapes the five HTML specials', () => {
  assert.equal(escapeHtml(`<a href="x">'&'</a>`), '&lt;a href=&quot;x&quot;&gt;&#39;&amp;&#39;&lt;/a&gt;');
});

test('one table per relation, a row per tuple, a cell per value', () => {
  const html = renderStateHtml(
    {
      state: 'lastRun',
      relations: [
        { name: 'on', kind: 'fluent', arity: 1, tuples: [['2'], ['3']] },
        { name: 'edge', kind: 'fact', arity: 2, tuples: [['a', 'b']] },
        { name: 'door_open', kind: 'fluent', arity: 0, tuples: [[]] },
        { name: 'empty_one', kind: 'fluent', arity: 1, tuples: [] },
      ],
    },
    { title: 'elevator.y', cspSource: 'vscode-resource:' },
  );
  assert.equal(html.match(/<table>/g)?.length, 4);
  assert.match(html, /elevator\.y — after the last run/);
  // sorted by name
  const order = [...html.matchAll(/<section class="relation" id="rel-([^"]+)"/g)].map((m) => m[1]);
  assert.deepEqual(order, ['door_open', 'edge', 'empty_one', 'on']);
  assert.match(html, /<span class="kind">fact<\/span> edge <span class="count">\(1 tuple\)<\/span>/);
  assert.match(html, /<tr><td>a<\/td><td>b<\/td><\/tr>/);
  assert.match(html, /<thead><tr><th>1<\/th><th>2<\/th><\/tr><\/thead>/);
  assert.match(html, /<td class="unit">&lt;&gt;<\/td>/, 'the empty tuple of a 0-ary fluent');
  assert.match(html, /<td class="empty" colspan="1">empty<\/td>/);
  assert.match(html, /default-src 'none'; style-src 'unsafe-inline' vscode-resource:;/);
  assert.doesNotMatch(html, /<script/i);
});

test('values and names from the program cannot inject markup', () => {
  const evil = '<script>alert(1)</script>"onload="x';
  const html = renderStateHtml(
    { state: 'initial', relations: [{ name: 'r', kind: 'fluent', arity: 1, tuples: [[evil]] }] },
    { title: '<b>t</b>.y' },
  );
  assert.doesNotMatch(html, /<script/i);
  assert.ok(html.includes('&lt;script&gt;alert(1)&lt;/script&gt;&quot;onload=&quot;x'));
  assert.ok(html.includes('&lt;b&gt;t&lt;/b&gt;.y — initial state'));
  assert.match(renderStateHtml({ state: 'initial', relations: [] }, { title: 'x' }), /declares no relations/);
});
