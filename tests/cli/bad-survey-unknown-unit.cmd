survey bad/survey-unknown-unit.csv
