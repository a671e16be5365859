-- A headless Neovim (0.7 and later) as the client of `cauer lsp`: it opens a model, inserts a
-- typo, waits for the diagnostics, asks hover and definition, and writes the answers to $OUT
-- (one line each) for test.sh to check. Only the API of Neovim 0.7 is used
-- (vim.lsp.start_client, vim.lsp.buf_attach_client, vim.lsp.buf_request_sync).
local cauer = os.getenv("CAUER")
local model = os.getenv("MODEL")
local out_path = os.getenv("OUT")
local answers = {}

local function say(line)
  table.insert(answers, line)
end

local function finish(ok)
  local f = assert(io.open(out_path, "w"))
  f:write(table.concat(answers, "\n") .. "\n")
  f:close()
  vim.cmd(ok and "qall!" or "cquit!")
end

local ok, err = pcall(function()
  vim.cmd("edit " .. vim.fn.fnameescape(model))
  local buf = vim.api.nvim_get_current_buf()
  local initialized = false
  local client_id = vim.lsp.start_client({
    name = "cauer",
    cmd = { cauer, "lsp" },
    root_dir = vim.fn.fnamemodify(model, ":h"),
    on_init = function()
      initialized = true
    end,
  })
  assert(client_id, "the client did not start")
  vim.lsp.buf_attach_client(buf, client_id)
  assert(vim.wait(20000, function() return initialized end, 20), "no initialization")
  -- The example is clean: no diagnostics.
  vim.wait(500, function() return false end, 50)
  say("clean: " .. #vim.diagnostic.get(buf))

  -- The typo: `R  Rm = B1` becomes `R  Rm = B11`.
  local lines = vim.api.nvim_buf_get_lines(buf, 0, -1, false)
  local row, col
  for k, line in ipairs(lines) do
    local c = line:find("R  Rm = B1", 1, true)
    if c then
      row, col = k - 1, c - 1 + #"R  Rm = B1"
      break
    end
  end
  assert(row, "the line of Rm")
  vim.api.nvim_buf_set_text(buf, row, col, row, col, { "1" })
  assert(vim.wait(20000, function() return #vim.diagnostic.get(buf) > 0 end, 20), "no diagnostics")
  for _, d in ipairs(vim.diagnostic.get(buf)) do
    local lsp = (d.user_data or {}).lsp or {}
    local code = d.code or lsp.code or "?"
    local message = vim.split(d.message, "\n")[1]
    say(string.format("diagnostic %d:%d %s %s", d.lnum + 1, d.col + 1, code, message))
  end
  -- The text with the typo, for `cauer check`.
  vim.cmd("write! " .. vim.fn.fnameescape(os.getenv("TYPO")))

  -- Hover and definition on `Js` in `I  Is = Js`.
  lines = vim.api.nvim_buf_get_lines(buf, 0, -1, false)
  for k, line in ipairs(lines) do
    local c = line:find("I  Is = Js", 1, true)
    if c then
      row, col = k - 1, c - 1 + #"I  Is = "
      break
    end
  end
  local params = {
    textDocument = { uri = vim.uri_from_bufnr(buf) },
    position = { line = row, character = col },
  }
  local hover = vim.lsp.buf_request_sync(buf, "textDocument/hover", params, 10000)
  local result = hover and hover[client_id] and hover[client_id].result
  assert(result, "no hover")
  for _, line in ipairs(vim.split(result.contents.value, "\n")) do
    if line ~= "" then
      say("hover: " .. line)
    end
  end
  local def = vim.lsp.buf_request_sync(buf, "textDocument/definition", params, 10000)
  local loc = def and def[client_id] and def[client_id].result
  assert(loc and loc.range, "no definition")
  say(string.format("definition: %d:%d", loc.range.start.line + 1, loc.range.start.character + 1))
  vim.lsp.stop_client(client_id)
end)
if not ok then
  say("error: " .. tostring(err))
end
finish(ok)
