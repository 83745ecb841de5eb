survey survey/many-errors.csv
