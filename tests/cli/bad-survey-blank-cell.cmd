survey bad/survey-blank-cell.csv
