catalog a b
