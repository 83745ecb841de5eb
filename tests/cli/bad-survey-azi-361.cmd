survey bad/survey-azi-361.csv
