survey survey/empty.csv
