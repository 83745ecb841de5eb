survey bad/survey-missing-column.csv
