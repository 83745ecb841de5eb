survey bad/survey-bom.csv
