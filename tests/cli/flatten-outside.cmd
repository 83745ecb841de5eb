flatten ../../designs/c47-buildup-survey.csv --from 100
