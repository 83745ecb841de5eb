survey bad/survey-comments-only.csv
