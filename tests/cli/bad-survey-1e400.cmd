survey bad/survey-1e400.csv
