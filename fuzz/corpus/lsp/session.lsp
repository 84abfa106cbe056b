Content-Length: 107

{"jsonrpc": "2.0", "id": 1, "method": "initialize", "params": {"capabilities": {}, "rootUri": "file:///w"}}Content-Length: 57

{"jsonrpc": "2.0", "method": "initialized", "params": {}}Content-Length: 388

{"jsonrpc": "2.0", "method": "textDocument/didOpen", "params": {"textDocument": {"uri": "file:///w/a.mcl", "languageId": "mcl", "version": 1, "text": "model body \"body.dae\";\nmodel wheel \"wheel.dae\";\nattr int n (1, 4, 2);\nattr bool sporty (true);\nstart Car;\nCar -> render(body), snap_container(body.front) ? Wheel * n;\nWheel -> sporty and n > 1 ? render(wheel) : mirror(x);\n"}}}Content-Length: 156

{"jsonrpc": "2.0", "id": 2, "method": "textDocument/hover", "params": {"textDocument": {"uri": "file:///w/a.mcl"}, "position": {"line": 5, "character": 2}}}Content-Length: 162

{"jsonrpc": "2.0", "id": 3, "method": "textDocument/completion", "params": {"textDocument": {"uri": "file:///w/a.mcl"}, "position": {"line": 5, "character": 10}}}Content-Length: 247

{"jsonrpc": "2.0", "method": "textDocument/didChange", "params": {"textDocument": {"uri": "file:///w/a.mcl", "version": 2}, "contentChanges": [{"range": {"start": {"line": 2, "character": 0}, "end": {"line": 2, "character": 4}}, "text": "attr"}]}}Content-Length: 162

{"jsonrpc": "2.0", "id": 4, "method": "textDocument/definition", "params": {"textDocument": {"uri": "file:///w/a.mcl"}, "position": {"line": 5, "character": 40}}}Content-Length: 176

{"jsonrpc": "2.0", "id": 5, "method": "textDocument/rename", "params": {"textDocument": {"uri": "file:///w/a.mcl"}, "position": {"line": 6, "character": 1}, "newName": "Tyre"}}Content-Length: 129

{"jsonrpc": "2.0", "id": 6, "method": "textDocument/semanticTokens/full", "params": {"textDocument": {"uri": "file:///w/a.mcl"}}}Content-Length: 169

{"jsonrpc": "2.0", "id": 7, "method": "textDocument/formatting", "params": {"textDocument": {"uri": "file:///w/a.mcl"}, "options": {"tabSize": 4, "insertSpaces": true}}}Content-Length: 237

{"jsonrpc": "2.0", "id": 8, "method": "textDocument/codeAction", "params": {"textDocument": {"uri": "file:///w/a.mcl"}, "range": {"start": {"line": 0, "character": 0}, "end": {"line": 9, "character": 0}}, "context": {"diagnostics": []}}}Content-Length: 122

{"jsonrpc": "2.0", "id": 9, "method": "textDocument/foldingRange", "params": {"textDocument": {"uri": "file:///w/a.mcl"}}}Content-Length: 125

{"jsonrpc": "2.0", "id": 10, "method": "textDocument/documentSymbol", "params": {"textDocument": {"uri": "file:///w/a.mcl"}}}Content-Length: 69

{"jsonrpc": "2.0", "method": "$/cancelRequest", "params": {"id": 11}}Content-Length: 50

{"jsonrpc": "2.0", "id": 12, "method": "shutdown"}Content-Length: 36

{"jsonrpc": "2.0", "method": "exit"}