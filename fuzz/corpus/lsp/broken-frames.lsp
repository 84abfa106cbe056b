Content-Length: 5

{"a":Content-Length: x

Content-Length: 99999999999

Content-Length: 47

{"jsonrpc": "2.0", "id": "s", "method": "nope"}Content-Length: 6

[1, 2]