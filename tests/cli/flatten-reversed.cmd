flatten ../../designs/c47-buildup-survey.csv --from 1000 --to 900
