survey bad/survey-inf.csv
