survey bad/survey-binary.csv
