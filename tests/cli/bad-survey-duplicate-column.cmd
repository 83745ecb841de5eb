survey bad/survey-duplicate-column.csv
