survey --trajectory c47-m survey/turn.csv
