-- Neovim's own LSP client (0.7: vim.lsp.start_client) against `armlint lsp`, headless, on a copy
-- of the sample pack: open a broken armature, wait for its diagnostics, hover one, apply the
-- fix-all code action, write the buffer and compare with `armlint check` of the written file;
-- then edit its model without saving and see the armature's M602 go.
-- Environment: ARMLINT (the binary), ARMATURE, MODEL (the files), REPORT (where the diagnostics
-- are written, as `:redir` would show them). Exits 0 when every step holds, 1 otherwise.
local armlint, armature, model, report =
  os.getenv("ARMLINT"), os.getenv("ARMATURE"), os.getenv("MODEL"), os.getenv("REPORT")
local timeout = 60000 -- a guard, not a measurement: each wait ends as soon as it holds

local function fail(message)
  io.stderr:write("FAIL: " .. message .. "\n")
  vim.cmd("cquit 1")
end

local function codes(bufnr)
  local out = {}
  for _, d in ipairs(vim.diagnostic.get(bufnr)) do
    table.insert(out, d.code)
  end
  table.sort(out)
  return table.concat(out, ",")
end

local function has_code(bufnr, code)
  for _, d in ipairs(vim.diagnostic.get(bufnr)) do
    if d.code == code then return d end
  end
  return nil
end

-- The diagnostics as lines, `file:line:col: severity[code]: message` (the CLI's concise format).
local function describe(bufnr, name)
  local severities = { [1] = "error", [2] = "warning", [3] = "info", [4] = "hint" }
  local lines = {}
  for _, d in ipairs(vim.diagnostic.get(bufnr)) do
    local first = vim.split(d.message, "\n")[1]
    table.insert(lines, string.format("%s:%d:%d: %s[%s]: %s", name, d.lnum + 1, d.col + 1,
      severities[d.severity], d.code, first))
  end
  table.sort(lines)
  return lines
end

local function run()
  vim.cmd("edit " .. vim.fn.fnameescape(armature))
  local buf = vim.api.nvim_get_current_buf()
  local id = vim.lsp.start_client({
    name = "armlint",
    cmd = { armlint, "lsp" },
    root_dir = vim.fn.fnamemodify(armature, ":h"),
  })
  if not id then return fail("the client did not start") end
  vim.lsp.buf_attach_client(buf, id)
  local client = vim.lsp.get_client_by_id(id)
  if not vim.wait(timeout, function() return has_code(buf, "C301") and has_code(buf, "M602") end, 20) then
    return fail("no C301 and M602 diagnostics arrived; got: " .. codes(buf))
  end
  local before = describe(buf, vim.fn.fnamemodify(armature, ":t"))

  -- Hover on the M602: the rule's full text.
  local m602 = has_code(buf, "M602")
  local hover = client.request_sync("textDocument/hover", {
    textDocument = { uri = vim.uri_from_bufnr(buf) },
    position = { line = m602.lnum, character = m602.col },
  }, timeout, buf)
  local text = hover and hover.result and hover.result.contents and hover.result.contents.value or ""
  if not text:find("M602 element%-index%-past%-end") then return fail("hover: " .. text) end

  -- The fix-all code action, applied as the editor applies it.
  local actions = client.request_sync("textDocument/codeAction", {
    textDocument = { uri = vim.uri_from_bufnr(buf) },
    range = { start = { line = 0, character = 0 }, ["end"] = { line = 0, character = 0 } },
    context = { diagnostics = {}, only = { "source.fixAll" } },
  }, timeout, buf)
  local action = actions and actions.result and actions.result[1]
  if not action or action.kind ~= "source.fixAll.armlint" then return fail("no fix-all action") end
  vim.lsp.util.apply_workspace_edit(action.edit, client.offset_encoding or "utf-16")
  vim.cmd("write")
  if not vim.wait(timeout, function() return not has_code(buf, "C301") and has_code(buf, "M602") end, 20) then
    return fail("after the fix, C301 did not go (or M602 went): " .. codes(buf))
  end

  -- The same findings as `armlint check` of the written file.
  local json = report .. ".json" -- standard error (the exit reason) stays out of it
  vim.fn.system({ armlint, "check", "--format", "json=" .. json, armature })
  local cli = vim.fn.json_decode(table.concat(vim.fn.readfile(json), "\n"))
  local expected = {}
  for _, file in ipairs(cli.files) do
    for _, d in ipairs(file.diagnostics) do
      table.insert(expected, string.format("%d:%d:%s", d.line, d.column, d.code))
    end
  end
  local got = {}
  for _, d in ipairs(vim.diagnostic.get(buf)) do
    table.insert(got, string.format("%d:%d:%s", d.lnum + 1, d.col + 1, d.code))
  end
  table.sort(expected)
  table.sort(got)
  if table.concat(expected, " ") ~= table.concat(got, " ") then
    return fail("editor " .. table.concat(got, " ") .. " vs check " .. table.concat(expected, " "))
  end
  local after = describe(buf, vim.fn.fnamemodify(armature, ":t"))

  -- The model, edited without saving: one more element, and the armature's M602 goes.
  vim.cmd("split " .. vim.fn.fnameescape(model))
  local model_buf = vim.api.nvim_get_current_buf()
  vim.lsp.buf_attach_client(model_buf, id)
  local last = vim.api.nvim_buf_line_count(model_buf)
  local element = '    ,{"from": [8, 0, 0], "to": [12, 4, 4], "faces": {"up": {"texture": "#all"}}}'
  for i = last, 1, -1 do
    local line = vim.api.nvim_buf_get_lines(model_buf, i - 1, i, false)[1]
    if line:match("^%s*%]") then
      vim.api.nvim_buf_set_lines(model_buf, i - 1, i - 1, false, { element })
      break
    end
  end
  if not vim.wait(timeout, function() return not has_code(buf, "M602") end, 20) then
    return fail("the unsaved model did not clear the armature's M602: " .. codes(buf))
  end
  if vim.bo[model_buf].modified ~= true then return fail("the model buffer was written") end
  local unsaved = describe(buf, vim.fn.fnamemodify(armature, ":t"))

  local out = { ":lua vim.diagnostic.get(0) -- the broken armature, as opened" }
  vim.list_extend(out, before)
  table.insert(out, ":lua vim.diagnostic.get(0) -- after the fix-all code action and :write")
  vim.list_extend(out, after)
  table.insert(out, ":lua vim.diagnostic.get(0) -- with one more element in the unsaved model")
  vim.list_extend(out, #unsaved > 0 and unsaved or { "(none)" })
  vim.fn.writefile(out, report)
  vim.cmd("qall!")
end

local ok, err = pcall(run)
if not ok then fail(tostring(err)) end
