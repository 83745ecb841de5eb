survey bad/survey-truncated.csv
