survey bad/survey-header-only.csv
