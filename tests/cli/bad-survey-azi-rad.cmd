survey bad/survey-azi-rad.csv
