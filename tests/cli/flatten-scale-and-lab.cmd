flatten ../../designs/c47-buildup-survey.csv --scale 10 --lab-length 10
