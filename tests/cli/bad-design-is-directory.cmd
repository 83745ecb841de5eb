drag bad
