survey bad
