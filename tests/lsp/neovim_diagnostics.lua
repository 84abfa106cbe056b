-- Run by test_editors.cpp: headless Neovim opens $MCL_FILE, attaches mcl-lsp ($MCL_LSP) with the
-- built-in client, waits for diagnostics and writes them to $MCL_NVIM_OUT, one per line.
local file, server, out = os.getenv("MCL_FILE"), os.getenv("MCL_LSP"), os.getenv("MCL_NVIM_OUT")
vim.cmd("edit " .. vim.fn.fnameescape(file))
local client = vim.lsp.start_client({ name = "mcl-lsp", cmd = { server }, root_dir = vim.fn.fnamemodify(file, ":h") })
vim.lsp.buf_attach_client(0, client)
vim.wait(15000, function() return #vim.diagnostic.get(0) > 0 end, 50)
local lines = {}
for _, d in ipairs(vim.diagnostic.get(0)) do
  table.insert(lines, string.format("%d:%d %s %s", d.lnum, d.col, tostring(d.code or (d.user_data and d.user_data.lsp and d.user_data.lsp.code) or ""), d.message))
end
vim.fn.writefile(lines, out)
vim.lsp.stop_client(client)
vim.cmd("qa!")
