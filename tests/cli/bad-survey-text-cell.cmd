survey bad/survey-text-cell.csv
