survey bad/survey-tvd-text.csv
