survey bad/survey-duplicate-md.csv
