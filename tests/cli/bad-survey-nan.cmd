survey bad/survey-nan.csv
