drag
