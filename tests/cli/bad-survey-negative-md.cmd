survey bad/survey-negative-md.csv
