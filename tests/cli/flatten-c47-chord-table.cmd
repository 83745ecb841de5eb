flatten ../../designs/c47-buildup-survey.csv --method chord --lab-length 10
