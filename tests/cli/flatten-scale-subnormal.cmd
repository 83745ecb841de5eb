flatten ../../designs/c47-buildup-survey.csv --scale 1e-320
