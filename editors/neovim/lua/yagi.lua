-- YAGI for Neovim (0.7 and later): filetype detection (`.yagi`, and `.y` only when the file
-- is YAGI rather than Yacc/Bison), buffer options, tree-sitter highlighting when the parser is
-- installed, and yagi-lsp through the built-in LSP client.
--
--   vim.opt.runtimepath:append('/path/to/yagi/editors/neovim')   -- or copy lua/yagi.lua
--   require('yagi').setup({ cmd = { 'yagi-lsp' } })                -- every option is optional
--
-- Only APIs that exist in Neovim 0.7 are required (vim.lsp.start_client,
-- vim.lsp.buf_attach_client, nvim_create_autocmd); vim.lsp.start is used when it exists.
local M = {}

M.defaults = {
  cmd = { 'yagi-lsp' },
  -- the initialization options the VS Code extension sends (docs/lsp.md, "Settings")
  init_options = {
    lint = { configPath = vim.NIL },
    inlayHints = { enabled = true },
    run = { backend = 'console', seed = vim.NIL, choice = 'random' },
    workspaceTrusted = true,
  },
  root_markers = { 'yagi-lint.toml', 'yagi.toml', '.git' },
  format_on_save = true,
  treesitter = true,
}

-- A line that starts a YAGI declaration or closes a YAGI construct.
local yagi_line = {
  '^%s*fluent%s+%a[%w_]*%s*[%[;]', '^%s*fact%s+%a[%w_]*%s*[%[;]',
  '^%s*action%s+%a[%w_]*%s*%(', '^%s*proc%s+%a[%w_]*%s*%(',
  '^%s*exogenous%-event%s+%a[%w_]*%s*%(', '^%s*@include%s+"',
}
for _, kw in ipairs({ 'action', 'proc', 'exogenous%-event', 'if', 'while', 'for', 'pick', 'choose', 'search' }) do
  table.insert(yagi_line, '^%s*end%s+' .. kw .. '%f[^%w_-]')
end

--- 'yagi' or 'yacc' for the lines of a `.y` file. A `%%`, `%{` or `%directive` line means
--- Yacc/Bison, whatever else the file holds; otherwise a YAGI declaration or closer outside
--- comments means YAGI; otherwise it stays Yacc (Neovim's default for `.y`).
function M.detect_y(lines)
  for _, line in ipairs(lines) do
    if line:match('^%s*%%') then return 'yacc' end
  end
  local in_comment = false
  for _, line in ipairs(lines) do
    if in_comment then
      if line:find('%*/') then in_comment = false end
    else
      local code = line:gsub('//.*$', '')
      for _, p in ipairs(yagi_line) do
        if code:match(p) then return 'yagi' end
      end
      local open = code:find('/%*')
      if open and not code:find('%*/', open + 2) then in_comment = true end
    end
  end
  return 'yacc'
end

local function root_dir(fname, markers)
  local dir = vim.fn.fnamemodify(fname, ':p:h')
  for _, m in ipairs(markers) do
    local found = vim.fn.findfile(m, dir .. ';')
    if found == '' then found = vim.fn.finddir(m, dir .. ';') end
    if found ~= '' then return vim.fn.fnamemodify(found, ':p:h'):gsub('/%.git/?$', '') end
  end
  return dir
end

local client_ids = {} -- root directory -> client id (Neovim < 0.8)

local function attach_lsp(bufnr, opts)
  local root = root_dir(vim.api.nvim_buf_get_name(bufnr), opts.root_markers)
  local config = {
    name = 'yagi',
    cmd = opts.cmd,
    root_dir = root,
    init_options = opts.init_options,
    on_attach = opts.on_attach,
    capabilities = opts.capabilities,
  }
  if vim.lsp.start then -- Neovim >= 0.8 reuses a client with the same name and root
    vim.lsp.start(config, { bufnr = bufnr })
    return
  end
  local id = client_ids[root]
  if id == nil or vim.lsp.get_client_by_id(id) == nil then
    id = vim.lsp.start_client(config)
    client_ids[root] = id
  end
  if id then vim.lsp.buf_attach_client(bufnr, id) end
end

--- Tree-sitter highlighting with parser/yagi.so and queries/yagi/ from 'runtimepath' (see
--- README.md). Returns false (and changes nothing) when the parser is not installed.
function M.start_treesitter(bufnr)
  if vim.treesitter.start then -- Neovim >= 0.8
    return (pcall(vim.treesitter.start, bufnr, 'yagi'))
  end
  local ok, parser = pcall(vim.treesitter.get_parser, bufnr, 'yagi')
  if not ok or not parser then return false end
  vim.treesitter.highlighter.new(parser)
  return true
end

local function on_filetype(bufnr, opts)
  vim.bo[bufnr].commentstring = '// %s'
  vim.bo[bufnr].shiftwidth = 2
  vim.bo[bufnr].softtabstop = 2
  vim.bo[bufnr].expandtab = true
  if opts.treesitter then M.start_treesitter(bufnr) end
  if type(opts.cmd) == 'table' and #opts.cmd > 0 then attach_lsp(bufnr, opts) end -- cmd = false: no client
  if opts.format_on_save then
    vim.api.nvim_create_autocmd('BufWritePre', {
      buffer = bufnr,
      callback = function()
        if vim.lsp.buf.format then
          vim.lsp.buf.format({ bufnr = bufnr, timeout_ms = 2000 })
        else
          vim.lsp.buf.formatting_sync(nil, 2000) -- Neovim 0.7
        end
      end,
    })
  end
end

function M.setup(user)
  local opts = vim.tbl_deep_extend('force', M.defaults, user or {})
  local group = vim.api.nvim_create_augroup('yagi', { clear = true })
  -- Runs after Neovim's own detection (which calls every .y file yacc) and overrides it.
  vim.api.nvim_create_autocmd({ 'BufRead', 'BufNewFile' }, {
    group = group,
    pattern = { '*.yagi', '*.y' },
    callback = function(args)
      local ft = 'yagi'
      if args.file:match('%.y$') then
        ft = M.detect_y(vim.api.nvim_buf_get_lines(args.buf, 0, 2000, false))
      end
      if vim.bo[args.buf].filetype ~= ft then vim.bo[args.buf].filetype = ft end
    end,
  })
  vim.api.nvim_create_autocmd('FileType', {
    group = group,
    pattern = 'yagi',
    callback = function(args) on_filetype(args.buf, opts) end,
  })
end

return M
