survey survey/missing-columns.csv
