flatten ../../designs/c47-buildup-survey.csv
