survey bad/survey-double-sign.csv
