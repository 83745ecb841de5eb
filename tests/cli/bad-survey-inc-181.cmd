survey bad/survey-inc-181.csv
