survey bad/survey-one-station.csv
