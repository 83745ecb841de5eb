survey bad/survey-angle-unit.csv
