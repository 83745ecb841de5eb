survey bad/no-such-survey.csv
