-- The picture of docs/editors.md: Neovim 0.7 as the client of `cauer lsp` on the flagship, with
-- a typo (`B1` written `B11`) underlined and its diagnostic beside it, and the hover of `Js` open.
-- Run by editors/nvim/screenshot.sh inside tmux; the colours of the text come from the few
-- `:syntax` rules below (Neovim has no `.bg` syntax of its own), the rest is Neovim's own
-- rendering of what the server sent.
local cauer = os.getenv("CAUER")
local model = os.getenv("MODEL")

vim.o.termguicolors = false
vim.o.number = true
vim.o.signcolumn = "yes"
vim.o.laststatus = 0
vim.o.ruler = false
vim.o.showmode = false
vim.o.wrap = false
vim.cmd("edit " .. vim.fn.fnameescape(model))
vim.cmd([[
  syntax match bgComment /#.*$/
  syntax keyword bgKeyword cauer model param plant bondgraph chain bond port domain as stiffness
  syntax keyword bgKeyword derive synthesize check passivity expand reduce realize plot simulate
  syntax keyword bgKind Se Sf R C I TF GY MTF MGY
  syntax match bgNumber /\<\d\+\(\.\d*\)\?\([eE][-+]\?\d\+\)\?\>/
  syntax region bgString start=/"/ end=/"/
  highlight link bgComment Comment
  highlight link bgKeyword Statement
  highlight link bgKind Type
  highlight link bgNumber Number
  highlight link bgString String
  highlight NormalFloat ctermbg=236 ctermfg=252
  highlight FloatBorder ctermbg=236 ctermfg=244
  highlight DiagnosticError ctermfg=203
  highlight DiagnosticUnderlineError cterm=underline ctermfg=203
  highlight LineNr ctermfg=242
  highlight SignColumn ctermbg=NONE
]])
vim.lsp.handlers["textDocument/hover"] = vim.lsp.with(vim.lsp.handlers.hover, { border = "rounded" })
local buf = vim.api.nvim_get_current_buf()
local client_id = vim.lsp.start_client({
  name = "cauer",
  cmd = { cauer, "lsp" },
  root_dir = vim.fn.fnamemodify(model, ":h"),
})
vim.lsp.buf_attach_client(buf, client_id)
vim.wait(3000, function() return false end, 50)

-- The typo.
local lines = vim.api.nvim_buf_get_lines(buf, 0, -1, false)
for k, line in ipairs(lines) do
  local c = line:find("R  Rm = B1", 1, true)
  if c then
    vim.api.nvim_buf_set_text(buf, k - 1, c - 1 + #"R  Rm = B1", k - 1, c - 1 + #"R  Rm = B1", { "1" })
    break
  end
end
vim.wait(10000, function() return #vim.diagnostic.get(buf) > 0 end, 20)

-- The hover of `Js` in `I  Is = Js`, the view scrolled to show the bond graph.
for k, line in ipairs(lines) do
  local c = line:find("I  Is = Js", 1, true)
  if c then
    vim.cmd("normal! 19Gzt")
    vim.api.nvim_win_set_cursor(0, { k, c - 1 + #"I  Is = " })
    break
  end
end
vim.lsp.buf.hover()
vim.wait(5000, function() return false end, 50)
vim.cmd("redraw!")
