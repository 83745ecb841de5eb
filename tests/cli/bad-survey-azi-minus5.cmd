survey bad/survey-azi-minus5.csv
