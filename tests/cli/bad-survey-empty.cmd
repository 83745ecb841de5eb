survey bad/survey-empty.csv
