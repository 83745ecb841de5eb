survey bad/survey-unit-in-cell.csv
