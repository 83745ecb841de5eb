survey bad/survey-hex.csv
