#!/usr/bin/env bash
# Headless Neovim with the shipped configuration (editors/neovim/lua/yagi.lua): opens a YAGI
# file with an error, waits (at most 20 s) for yagi-lsp's diagnostics and a hover answer,
# writes them to a JSON file and checks them; also the filetype of a YAGI .y and a Bison .y.
# Usage: neovim_test.sh NVIM YAGI_LSP SOURCE_DIR
set -uo pipefail
. "$(dirname "$0")/../lib/harness.sh"
nvim="$1"
lsp="$2"
src="$3"
harness_setup

cp "$src/editors/vscode/test-fixtures/lsp/broken.yagi" "$tmp/broken.yagi"
cp "$src/samples/hello.y" "$tmp/hello.y"
cp "$(ls "$src"/editors/vscode/test-fixtures/bison/*.y | head -n 1)" "$tmp/bison.y"

# The parser and queries, installed the way editors/neovim/README.md says (when cc exists).
rtp="$tmp/rtp"
mkdir -p "$rtp/parser" "$rtp/queries"
have_parser=0
if command -v cc >/dev/null 2>&1; then
  if cc -shared -fPIC -O2 -I "$src/tree-sitter-yagi/src" "$src/tree-sitter-yagi/src/parser.c" \
      "$src/tree-sitter-yagi/src/scanner.c" -o "$rtp/parser/yagi.so" 2>"$tmp/cc.err"; then
    ln -s "$src/tree-sitter-yagi/queries" "$rtp/queries/yagi"
    have_parser=1
  else
    fail "cc could not build the parser: $(cat "$tmp/cc.err")"
  fi
fi

cat > "$tmp/test.lua" <<'LUA'
local env = function(k) local v = os.getenv(k); assert(v, k); return v end
vim.opt.runtimepath:prepend(env('YAGI_NVIM_RTP'))
vim.opt.runtimepath:prepend(env('YAGI_TS_RTP'))
require('yagi').setup({ cmd = { env('YAGI_LSP') }, format_on_save = false })
local result = { version = tostring(vim.version().major) .. '.' .. tostring(vim.version().minor) }

local function filetype_of(file)
  vim.cmd('edit ' .. vim.fn.fnameescape(file))
  return vim.bo.filetype
end
result.hello_y = filetype_of(env('YAGI_DIR') .. '/hello.y')
result.bison_y = filetype_of(env('YAGI_DIR') .. '/bison.y')
result.filetype = filetype_of(env('YAGI_DIR') .. '/broken.yagi')
local buf = vim.api.nvim_get_current_buf()

result.got_diagnostics = vim.wait(20000, function() return #vim.diagnostic.get(buf) > 0 end, 50)
result.diagnostics = {}
for _, d in ipairs(vim.diagnostic.get(buf)) do
  local lsp = (d.user_data or {}).lsp or {}
  table.insert(result.diagnostics, {
    lnum = d.lnum, col = d.col, severity = d.severity, message = d.message,
    code = d.code or lsp.code, source = d.source or lsp.source,
  })
end

-- hover on `visited` in its declaration, line 1
local params = { textDocument = { uri = vim.uri_from_bufnr(buf) }, position = { line = 0, character = 8 } }
local responses = vim.lsp.buf_request_sync(buf, 'textDocument/hover', params, 20000) or {}
for _, r in pairs(responses) do
  if r.result and r.result.contents then
    local c = r.result.contents
    result.hover = type(c) == 'string' and c or c.value
  end
  if r.err then result.hover_error = r.err.message end
end
result.clients = #vim.lsp.buf_get_clients(buf)

-- tree-sitter: the buffer is highlighted, and the highlight query captures its keywords
result.ts_highlighting = vim.treesitter.highlighter.active[buf] ~= nil
local okp, parser = pcall(vim.treesitter.get_parser, buf, 'yagi')
if okp and parser then
  local root = parser:parse()[1]:root()
  result.ts_root = root:type()
  local query = (vim.treesitter.query and vim.treesitter.query.get or vim.treesitter.get_query)('yagi', 'highlights')
  local captured = {}
  for id, node in query:iter_captures(root, buf, 0, -1) do
    captured[vim.treesitter.get_node_text and vim.treesitter.get_node_text(node, buf) or vim.treesitter.query.get_node_text(node, buf)] = query.captures[id]
  end
  result.ts_fluent = captured['fluent']
  result.ts_action = captured['action']
end

local f = assert(io.open(env('YAGI_NVIM_OUT'), 'w'))
f:write(vim.fn.json_encode(result))
f:close()
vim.cmd('qall!')
LUA

export YAGI_TS_RTP="$rtp" YAGI_NVIM_RTP="$src/editors/neovim" YAGI_LSP="$lsp" YAGI_DIR="$tmp" YAGI_NVIM_OUT="$tmp/result.json"
export XDG_CONFIG_HOME="$tmp/config" XDG_DATA_HOME="$tmp/data" XDG_STATE_HOME="$tmp/state" XDG_CACHE_HOME="$tmp/cache"
timeout 50 "$nvim" --headless --clean -S "$tmp/test.lua" >"$tmp/out" 2>"$tmp/err" </dev/null
check_status "nvim --headless" 0 $?
if [ ! -s "$tmp/result.json" ]; then
  fail "no result file; nvim said: $out $err"
else
  if python3 - "$tmp/result.json" "$have_parser" >"$tmp/check" 2>&1 <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
problems = []
def want(cond, what):
    if not cond:
        problems.append(what)
want(r.get('filetype') == 'yagi', f"broken.yagi has filetype yagi (got {r.get('filetype')!r})")
want(r.get('hello_y') == 'yagi', f"samples/hello.y is YAGI (got {r.get('hello_y')!r})")
want(r.get('bison_y') == 'yacc', f"a Bison .y stays yacc (got {r.get('bison_y')!r})")
want(r.get('clients') == 1, f"one yagi-lsp client attached (got {r.get('clients')!r})")
want(r.get('got_diagnostics') is True, 'diagnostics arrived within 20 s')
e020 = [d for d in r.get('diagnostics', []) if d.get('code') == 'E020']
want(len(e020) == 1, f"one E020 diagnostic (got {r.get('diagnostics')!r})")
if e020:
    d = e020[0]
    want(d['lnum'] == 7 and d['col'] == 0, f"E020 at line 8, column 1 (got {d['lnum']}:{d['col']})")
    want('visted' in d['message'], f"E020 names visted: {d['message']!r}")
    want(d['severity'] == 1, f"E020 is an error (got severity {d['severity']})")
want('fluent visited[String]' in (r.get('hover') or ''), f"hover shows the declaration (got {r.get('hover')!r}, error {r.get('hover_error')!r})")
if sys.argv[2] == '1':
    want(r.get('ts_highlighting') is True, 'tree-sitter highlighting is on for the buffer')
    want(r.get('ts_root') == 'program', f"the parser parses the buffer (root {r.get('ts_root')!r})")
    want((r.get('ts_fluent') or '').startswith('keyword'), f"highlights.scm captures `fluent` as a keyword (got {r.get('ts_fluent')!r})")
    want((r.get('ts_action') or '').startswith('keyword'), f"highlights.scm captures `action` as a keyword (got {r.get('ts_action')!r})")
print('\n'.join(problems) if problems else f"neovim {r.get('version')}: ok")
sys.exit(1 if problems else 0)
PY
  then ok; cat "$tmp/check"; else fail "$(cat "$tmp/check")"; fi
fi
harness_summary
