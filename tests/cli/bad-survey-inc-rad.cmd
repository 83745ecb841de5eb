survey bad/survey-inc-rad.csv
