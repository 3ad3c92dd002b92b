# The parser's tests (filled in with the parser).
