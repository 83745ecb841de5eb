survey bad/survey-decreasing-md.csv
