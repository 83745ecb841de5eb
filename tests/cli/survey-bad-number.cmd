survey survey/bad-number.csv
