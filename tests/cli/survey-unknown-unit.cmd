survey survey/unknown-unit.csv
